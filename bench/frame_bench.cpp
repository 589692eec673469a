// What one captured camera frame costs, everything included: the real OSMesa
// renderer drawing the shipped field (data/scenes/field_2004.scene) from the
// red robot's head camera in data/scenarios/pink_ball.scenario (the pink ball
// in view, its own body drawn), band by band as the CMOS model's line
// exposure asks, then the model's Process, the multiresolution filter and the
// colour detection engine with the field's colour table
// (data/camera/field_colours.cdt). Per preset (ideal, paper, full), head
// still and panning at 0.1 and 0.3 deg/ms; the render alone; the render of a
// 4 v 4's kick-off with the other robots in view (RenderMatch, against the
// reference that draws every face); and, in the same run, the same frame with
// a straightforward OpenCV chain of the CMOS effects in place of Process, for
// the ratio.
//
// Run on one core: taskset -c 0 build/bench/frame_bench. The "still" cases
// render a new frame every iteration (the pose is nudged by 1e-9 rad so that
// the renderer's identical-frame cache cannot skip the draw); "still_cached"
// repeats the identical pose and world, which the renderer draws once.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>
#include <vector>

#include "camera/cdt.h"
#include "camera/cdt_file.h"
#include "camera/cmos.h"
#include "camera/multires.h"
#include "camera/renderer.h"
#include "camera/robot.h"
#include "camera/scene.h"

#ifdef AIBO_BENCH_OPENCV
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#endif

namespace {

using namespace camera;

constexpr double PI = 3.14159265358979323846;
constexpr double DEG = PI / 180.0;

const FieldScene& Field() {
    static const FieldScene scene =
        LoadScene(std::string(AIBO_SOURCE_DIR) + "/data/scenes/field_2004.scene");
    return scene;
}

const WorldState& World() {
    static const WorldState state =
        LoadScenario(std::string(AIBO_SOURCE_DIR) + "/data/scenarios/pink_ball.scenario");
    return state;
}

const CdtEngine& Cdt() {
    static const CdtEngine engine(
        LoadCdtTable(std::string(AIBO_SOURCE_DIR) + "/data/camera/field_colours.cdt").table);
    return engine;
}

// The renderer is shared: building an OSMesa context per case would time
// Mesa's start-up, not a frame.
Renderer& SharedRenderer() {
    static Renderer renderer(Field());
    return renderer;
}

// The reference: every face drawn, back faces too.
Renderer& AllFacesRenderer() {
    static Renderer renderer(Field(), SENSOR_WIDTH, SENSOR_HEIGHT, [] {
        RenderOptions all;
        all.cull_back_faces = false;
        return all;
    }());
    return renderer;
}

// The head camera with the neck's pan `pan_offset` radians from the
// scenario's: the pose a panning head has at one band's time.
CameraPose HeadPose(double pan_offset) {
    RobotState robot = World().robots[0];
    robot.joints.pan += pan_offset;
    return RobotCameraPose(robot);
}

// The layers a frame fills, as the image sensor's vector holds them.
struct Layers {
    std::vector<std::uint8_t> h =
        std::vector<std::uint8_t>(MultiresLayerBytes(LAYER_H_WIDTH, LAYER_H_HEIGHT));
    std::vector<std::uint8_t> m =
        std::vector<std::uint8_t>(MultiresLayerBytes(LAYER_M_WIDTH, LAYER_M_HEIGHT));
    std::vector<std::uint8_t> l =
        std::vector<std::uint8_t>(MultiresLayerBytes(LAYER_L_WIDTH, LAYER_L_HEIGHT));
    std::vector<std::uint8_t> c =
        std::vector<std::uint8_t>(static_cast<std::size_t>(LAYER_M_WIDTH) * LAYER_M_HEIGHT);
    std::uint32_t counts[CDT_CHANNELS] = {};
};

void Filters(const YCrCbImage& sensor, Layers& layers) {
    MultiresFilter(sensor, layers.h.data(), layers.m.data(), layers.l.data());
    Cdt().Detect(layers.m.data(), LAYER_M_WIDTH, LAYER_M_HEIGHT, MULTIRES_BANDS, layers.c.data(),
                 layers.counts);
}

// A frame's row renderer: the head at the scenario's pose in mid-frame,
// turning at `rate` deg/ms; `nudge` is added to the pan so that successive
// frames differ (or not, when it is 0).
struct FrameRender {
    double rate = 0.0;
    double period_ms = 40.0;
    double nudge = 0.0;
    void operator()(double t_ms, int r0, int r1, RgbImage& out) const {
        const double pan = rate * (t_ms - period_ms / 2) * DEG + nudge;
        SharedRenderer().RenderRows(HeadPose(pan), World(), r0, r1, out, 0);
    }
};

void WholeFrame(benchmark::State& state, const char* preset, double rate, bool cached) {
    CmosModel model(Preset(preset));
    FrameMotion motion;
    motion.pan_deg_per_ms = rate;
    FrameRender render;
    render.rate = rate;
    render.period_ms = model.Profile().frame_period_ms;
    CmosBuffers buffers;
    YCrCbImage sensor;
    Layers layers;
    for (auto _ : state) {
        if (!cached) render.nudge = (motion.frame_index & 1) ? 1e-9 : 0.0;
        model.Frame(render, CameraSettings{}, motion, sensor, buffers);
        Filters(sensor, layers);
        ++motion.frame_index;
        benchmark::DoNotOptimize(layers.c.data());
    }
    state.counters["bands"] = static_cast<double>(model.PlanBands(motion).bands.size());
    state.counters["ball_px"] = layers.counts[0];
}
BENCHMARK_CAPTURE(WholeFrame, ideal_still, "ideal", 0.0, false)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(WholeFrame, paper_still, "paper", 0.0, false)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(WholeFrame, full_still, "full", 0.0, false)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(WholeFrame, full_still_cached, "full", 0.0, true)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(WholeFrame, ideal_pan_0_1, "ideal", 0.1, false)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(WholeFrame, paper_pan_0_1, "paper", 0.1, false)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(WholeFrame, full_pan_0_1, "full", 0.1, false)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(WholeFrame, ideal_pan_0_3, "ideal", 0.3, false)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(WholeFrame, paper_pan_0_3, "paper", 0.3, false)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(WholeFrame, full_pan_0_3, "full", 0.3, false)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMicrosecond);

// The render alone: a whole frame in one call, and a frame in n equal bands.
void Render(benchmark::State& state) {
    const int bands = static_cast<int>(state.range(0));
    RgbImage image(SENSOR_WIDTH, SENSOR_HEIGHT);
    std::uint64_t frame = 0;
    for (auto _ : state) {
        const double nudge = (frame++ & 1) ? 1e-9 : 0.0;
        for (int b = 0; b < bands; ++b) {
            SharedRenderer().RenderRows(HeadPose(nudge), World(), b * SENSOR_HEIGHT / bands,
                                        (b + 1) * SENSOR_HEIGHT / bands, image, 0);
        }
        benchmark::DoNotOptimize(image.rgb.data());
    }
    state.counters["drawn"] = SharedRenderer().LastStats().objects_drawn;
}
BENCHMARK(Render)->Arg(1)->Arg(8)->Arg(15)->Arg(42)->MeasureProcessCPUTime()->Unit(
    benchmark::kMicrosecond);

// The 4 v 4's kick-off (data/matches/full_4v4.match) from red1's camera, level head looking
// down the field at the blue half: the render alone in 1 or 4 bands (a moving head's usual
// plan in that match), with the seven other robots or with its own body only, by the
// emulator's renderer or by the reference that draws every face (third argument 0).
const WorldState& KickOff() {
    static const WorldState state = [] {
        WorldState w;
        w.has_ball = true;
        w.ball.colour = BallColour::ORANGE;
        w.ball.position[0] = 0;
        w.ball.position[1] = 0;
        w.ball.position[2] = 42;
        const double at[8][3] = {{-1000, 0, 0},     {-1900, 0, 0},    {-1200, 700, 0},
                                 {-1200, -700, 0},  {1000, 0, 180},   {1900, 0, 180},
                                 {1200, 700, 180},  {1200, -700, 180}};
        for (int i = 0; i < 8; ++i) {
            RobotState r;
            r.team = i < 4 ? Team::RED : Team::BLUE;
            r.x = at[i][0];
            r.y = at[i][1];
            r.heading = at[i][2] * DEG;
            r.joints.tilt = -10 * DEG;
            w.robots.push_back(r);
        }
        return w;
    }();
    return state;
}

void RenderMatch(benchmark::State& state) {
    const int bands = static_cast<int>(state.range(0));
    WorldState world = KickOff();
    if (state.range(1) == 0) world.robots.resize(1);
    Renderer& renderer = state.range(2) == 0 ? AllFacesRenderer() : SharedRenderer();
    RgbImage image(SENSOR_WIDTH, SENSOR_HEIGHT);
    std::uint64_t frame = 0;
    int robots = 0;
    for (auto _ : state) {
        RobotState self = world.robots[0];
        self.joints.pan = (frame++ & 1) ? 1e-9 : 0.0;
        const CameraPose pose = RobotCameraPose(self);
        robots = 0;
        for (int b = 0; b < bands; ++b) {
            renderer.RenderRows(pose, world, b * SENSOR_HEIGHT / bands,
                                (b + 1) * SENSOR_HEIGHT / bands, image, 0);
            robots += renderer.LastStats().robots_drawn;
        }
        benchmark::DoNotOptimize(image.rgb.data());
    }
    state.counters["robots_drawn"] = robots;
}
BENCHMARK(RenderMatch)
    ->Args({1, 0, 1})
    ->Args({1, 1, 1})
    ->Args({4, 0, 1})
    ->Args({4, 1, 1})
    ->Args({1, 1, 0})
    ->Args({4, 1, 0})
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMicrosecond);

// The stages after the render, on one rendered frame: Process (full) and the
// filters, each alone.
const RgbImage& RenderedFrame() {
    static const RgbImage image = [] {
        RgbImage out(SENSOR_WIDTH, SENSOR_HEIGHT);
        SharedRenderer().Render(HeadPose(0.0), World(), out, 0);
        return out;
    }();
    return image;
}

void ProcessFull(benchmark::State& state) {
    CmosModel model(Preset("full"));
    CmosBuffers buffers;
    YCrCbImage sensor;
    FrameMotion motion;
    for (auto _ : state) {
        model.Process(RenderedFrame(), CameraSettings{}, motion, sensor, buffers);
        ++motion.frame_index;
        benchmark::DoNotOptimize(sensor.y.data.data());
    }
}
BENCHMARK(ProcessFull)->MeasureProcessCPUTime()->Unit(benchmark::kMicrosecond);

void MultiresAndCdt(benchmark::State& state) {
    CmosModel model(Preset("full"));
    CmosBuffers buffers;
    YCrCbImage sensor;
    model.Process(RenderedFrame(), CameraSettings{}, FrameMotion{}, sensor, buffers);
    Layers layers;
    for (auto _ : state) {
        Filters(sensor, layers);
        benchmark::DoNotOptimize(layers.c.data());
    }
    state.counters["ball_px"] = layers.counts[0];
}
BENCHMARK(MultiresAndCdt)->MeasureProcessCPUTime()->Unit(benchmark::kMicrosecond);

#ifdef AIBO_BENCH_OPENCV
// The whole still frame with a straightforward OpenCV chain in place of
// Process: the same render, remap with the model's source positions,
// vignetting as a float multiply, GaussianBlur 9 x 9 sigma 2, YCrCb, randn
// times the sigma map plus the fixed pattern on Y, then the same filters.
void WholeFrameOpenCv(benchmark::State& state) {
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
            const float g = static_cast<float>(model.VignettingGain(x, y));
            vig.at<cv::Vec3f>(y, x) = cv::Vec3f(g, g, g);
            sigma.at<float>(y, x) = static_cast<float>(model.NoiseSigma(x, y));
            fpn.at<float>(y, x) = static_cast<float>(model.FixedPattern(x, y));
        }
    }
    cv::Mat map1, map2;
    cv::convertMaps(map_x, map_y, map1, map2, CV_16SC2);
    RgbImage image(w, h);
    cv::Mat src(h, w, CV_8UC3, image.rgb.data());
    cv::Mat remapped, shaded, blurred, ycrcb, noise, y32;
    cv::Mat planes[3];
    cv::RNG rng(1);
    YCrCbImage sensor(w, h);
    Layers layers;
    std::uint64_t frame = 0;
    for (auto _ : state) {
        SharedRenderer().Render(HeadPose((frame++ & 1) ? 1e-9 : 0.0), World(), image, 0);
        cv::remap(src, remapped, map1, map2, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
        cv::multiply(remapped, vig, shaded, 1.0, CV_8UC3);
        cv::GaussianBlur(shaded, blurred, cv::Size(9, 9), 2.0, 2.0, cv::BORDER_REPLICATE);
        cv::cvtColor(blurred, ycrcb, cv::COLOR_RGB2YCrCb);
        cv::split(ycrcb, planes);
        noise.create(h, w, CV_32F);
        rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
        planes[0].convertTo(y32, CV_32F);
        y32 += noise.mul(sigma) + fpn;
        // Into the sensor image the filters read (the copy is a small part).
        cv::Mat y8(h, w, CV_8U, sensor.y.data.data()), cr8(h, w, CV_8U, sensor.cr.data.data()),
            cb8(h, w, CV_8U, sensor.cb.data.data());
        y32.convertTo(y8, CV_8U);
        planes[1].copyTo(cr8);
        planes[2].copyTo(cb8);
        Filters(sensor, layers);
        benchmark::DoNotOptimize(layers.c.data());
    }
}
BENCHMARK(WholeFrameOpenCv)->MeasureProcessCPUTime()->Unit(benchmark::kMicrosecond);
#endif

}  // namespace

BENCHMARK_MAIN();
