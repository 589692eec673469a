// The CMOS model on one core: every stage alone, whole frames at each preset
// (head still, and panning at 0.1 and 0.3 deg/ms), and beside them a
// straightforward OpenCV chain of the same effects (remap, multiply,
// GaussianBlur, cvtColor, randn) for the ratio in BENCHMARKS.md. Run it
// under `taskset -c 0`.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstring>

#include "camera/cmos.h"
#include "camera_scene.h"

#ifdef AIBO_BENCH_OPENCV
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#endif

namespace {

using namespace camera;

constexpr double PI = 3.14159265358979323846;

// A still frame of the synthetic scene, rendered once.
const RgbImage& Scene() {
    static const RgbImage image = [] {
        CmosModel model(Preset("ideal"));
        camera_bench::SyntheticScene scene(SENSOR_WIDTH, SENSOR_HEIGHT, model.FocalPx());
        RgbImage img(SENSOR_WIDTH, SENSOR_HEIGHT);
        scene(0.0, 0, SENSOR_HEIGHT, img);
        return img;
    }();
    return image;
}

// A renderer that costs what a row copy costs: rows come from a panorama
// shifted by the pan, so that the line-exposure figures are the bands'
// overhead, not a synthetic scene's shading.
class Panorama {
public:
    explicit Panorama(double px_per_deg) : m_px_per_deg(px_per_deg), m_wide(WIDE, SENSOR_HEIGHT) {
        CmosModel model(Preset("ideal"), WIDE, SENSOR_HEIGHT);
        camera_bench::SyntheticScene scene(WIDE, SENSOR_HEIGHT, model.FocalPx() * 4.0);
        scene(0.0, 0, SENSOR_HEIGHT, m_wide);
    }
    double rate = 0.0;
    void operator()(double t_ms, int r0, int r1, RgbImage& out) const {
        long shift = std::lround(rate * t_ms * m_px_per_deg) % (WIDE - SENSOR_WIDTH);
        long x0 = (WIDE - SENSOR_WIDTH) / 2 - shift / 2;
        for (int y = r0; y < r1; ++y) {
            std::memcpy(out.Row(y), m_wide.Row(y) + x0 * 3, SENSOR_WIDTH * 3);
        }
    }

private:
    static constexpr int WIDE = SENSOR_WIDTH * 4;
    double m_px_per_deg;
    RgbImage m_wide;
};

void LineExposure(benchmark::State& state, double rate) {
    CmosModel model(Preset("full"));
    Panorama pano(model.FocalPx() * PI / 180.0);
    pano.rate = rate;
    FrameMotion motion;
    motion.pan_deg_per_ms = rate;
    RgbImage out(SENSOR_WIDTH, SENSOR_HEIGHT);
    for (auto _ : state) {
        model.ExposeLines(pano, motion, out);
        benchmark::DoNotOptimize(out.rgb.data());
    }
    state.counters["bands"] = static_cast<double>(model.PlanBands(motion).bands.size());
}
BENCHMARK_CAPTURE(LineExposure, still, 0.0)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(LineExposure, pan_0_1, 0.1)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(LineExposure, pan_0_3, 0.3)->Unit(benchmark::kMicrosecond);

void Distortion(benchmark::State& state, bool bilinear) {
    CmosProfile p = Preset("full");
    p.distortion_bilinear = bilinear;
    CmosModel model(p);
    RgbImage out;
    for (auto _ : state) {
        model.Distort(Scene(), out);
        benchmark::DoNotOptimize(out.rgb.data());
    }
}
BENCHMARK_CAPTURE(Distortion, bilinear, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Distortion, nearest, false)->Unit(benchmark::kMicrosecond);

void Vignetting(benchmark::State& state) {
    CmosModel model(Preset("full"));
    RgbImage img = Scene();
    for (auto _ : state) {
        model.Vignette(img);
        benchmark::DoNotOptimize(img.rgb.data());
    }
}
BENCHMARK(Vignetting)->Unit(benchmark::kMicrosecond);

void Blur(benchmark::State& state) {
    CmosModel model(Preset("full"));
    RgbImage img = Scene();
    CmosBuffers buffers;
    for (auto _ : state) {
        model.Blur(img, buffers);
        benchmark::DoNotOptimize(img.rgb.data());
    }
}
BENCHMARK(Blur)->Unit(benchmark::kMicrosecond);

void MotionBlur(benchmark::State& state) {
    CmosModel model(Preset("full"));
    RgbImage img = Scene();
    FrameMotion motion;
    motion.pan_deg_per_ms = 0.3;
    for (auto _ : state) {
        model.MotionBlur(motion, CameraSettings{}, img);
        benchmark::DoNotOptimize(img.rgb.data());
    }
}
BENCHMARK(MotionBlur)->Unit(benchmark::kMicrosecond);

void ExposureGainWhiteBalance(benchmark::State& state) {
    CmosModel model(Preset("full"));
    RgbImage img = Scene();
    CameraSettings s;
    s.white_balance = WhiteBalance::OUTDOOR;
    for (auto _ : state) {
        model.ApplyExposure(s, img);
        benchmark::DoNotOptimize(img.rgb.data());
    }
}
BENCHMARK(ExposureGainWhiteBalance)->Unit(benchmark::kMicrosecond);

void NoiseAndColourConversion(benchmark::State& state, const char* preset) {
    CmosModel model(Preset(preset));
    YCrCbImage out;
    std::uint64_t frame = 0;
    for (auto _ : state) {
        model.ToYCrCbWithNoise(Scene(), CameraSettings{}, frame++, out);
        benchmark::DoNotOptimize(out.y.data.data());
    }
}
BENCHMARK_CAPTURE(NoiseAndColourConversion, noise, "full")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(NoiseAndColourConversion, conversion_only, "ideal")
    ->Unit(benchmark::kMicrosecond);

// Whole frames: line exposure from the panorama, then every stage.
void WholeFrame(benchmark::State& state, const char* preset, double rate) {
    CmosModel model(Preset(preset));
    Panorama pano(model.FocalPx() * PI / 180.0);
    pano.rate = rate;
    FrameMotion motion;
    motion.pan_deg_per_ms = rate;
    CmosBuffers buffers;
    YCrCbImage out;
    for (auto _ : state) {
        model.Frame(pano, CameraSettings{}, motion, out, buffers);
        ++motion.frame_index;
        benchmark::DoNotOptimize(out.y.data.data());
    }
    state.counters["bands"] = static_cast<double>(model.PlanBands(motion).bands.size());
}
BENCHMARK_CAPTURE(WholeFrame, ideal_still, "ideal", 0.0)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(WholeFrame, paper_still, "paper", 0.0)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(WholeFrame, full_still, "full", 0.0)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(WholeFrame, paper_pan_0_1, "paper", 0.1)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(WholeFrame, full_pan_0_1, "full", 0.1)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(WholeFrame, paper_pan_0_3, "paper", 0.3)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(WholeFrame, full_pan_0_3, "full", 0.3)->Unit(benchmark::kMicrosecond);

// The stages after exposure alone (what Process() costs on a rendered frame).
void Process(benchmark::State& state, const char* preset) {
    CmosModel model(Preset(preset));
    CmosBuffers buffers;
    YCrCbImage out;
    FrameMotion motion;
    for (auto _ : state) {
        model.Process(Scene(), CameraSettings{}, motion, out, buffers);
        ++motion.frame_index;
        benchmark::DoNotOptimize(out.y.data.data());
    }
}
BENCHMARK_CAPTURE(Process, ideal, "ideal")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Process, paper, "paper")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Process, full, "full")->Unit(benchmark::kMicrosecond);

#ifdef AIBO_BENCH_OPENCV
// The same effects as a straightforward OpenCV chain: remap with the same
// source positions, vignetting as a float multiply, GaussianBlur 9 x 9 with
// sigma 2, YCrCb, then randn scaled by the sigma map plus the fixed pattern
// on Y.
void OpenCvChain(benchmark::State& state) {
    cv::setNumThreads(1);
    CmosModel model(Preset("full"));
    const int w = SENSOR_WIDTH, h = SENSOR_HEIGHT;
    cv::Mat map_x(h, w, CV_32F), map_y(h, w, CV_32F), vig(h, w, CV_32FC3), sigma(h, w, CV_32F),
        fpn(h, w, CV_32F);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            double sx, sy;
            model.SourcePosition(x, y, sx, sy);
            map_x.at<float>(y, x) = static_cast<float>(sx - 0.5);
            map_y.at<float>(y, x) = static_cast<float>(sy - 0.5);
            float g = static_cast<float>(model.VignettingGain(x, y));
            vig.at<cv::Vec3f>(y, x) = cv::Vec3f(g, g, g);
            sigma.at<float>(y, x) = static_cast<float>(model.NoiseSigma(x, y));
            fpn.at<float>(y, x) = static_cast<float>(model.FixedPattern(x, y));
        }
    }
    cv::Mat map1, map2;
    cv::convertMaps(map_x, map_y, map1, map2, CV_16SC2);
    cv::Mat src(h, w, CV_8UC3, const_cast<std::uint8_t*>(Scene().rgb.data()));
    cv::Mat remapped, shaded, blurred, ycrcb, noise, y32;
    cv::Mat planes[3];
    cv::RNG rng(1);
    for (auto _ : state) {
        cv::remap(src, remapped, map1, map2, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
        cv::multiply(remapped, vig, shaded, 1.0, CV_8UC3);
        cv::GaussianBlur(shaded, blurred, cv::Size(9, 9), 2.0, 2.0, cv::BORDER_REPLICATE);
        cv::cvtColor(blurred, ycrcb, cv::COLOR_RGB2YCrCb);
        cv::split(ycrcb, planes);
        noise.create(h, w, CV_32F);
        rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
        planes[0].convertTo(y32, CV_32F);
        y32 += noise.mul(sigma) + fpn;
        y32.convertTo(planes[0], CV_8U);
        benchmark::DoNotOptimize(planes[0].data);
    }
}
BENCHMARK(OpenCvChain)->Unit(benchmark::kMicrosecond);
#endif

}  // namespace

BENCHMARK_MAIN();
