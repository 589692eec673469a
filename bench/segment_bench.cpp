// The calibration of `aibo-robot --cpu ers210` and `ers210a` (docs/cpu.md,
// "The factors"): the host's CPU time for the colour segmentation of one
// 176 x 144 layer-H image (bench/colour_segment.h), against the time
// Tekkotsu's profiler measured for the same work on a real ERS-210 and
// ERS-210A (SegmentedColorGenerator::calcImage in Tekkotsu 2.0's
// docs/benchmarks/profilerun_ERS210_2.0.txt and profilerun_ERS210A_2.0.txt:
// 6.884777 ms and 2.721932 ms a call, averages over the calls of 5 minutes of
// images with a pink ball in view). The counters ers210_factor and
// ers210a_factor are those times over the host's time per image, which is
// what `--cpu-factor` takes. The images are made the way the emulator makes
// them (the multiresolution filter of camera_model), 16 of them in turn so
// that each call reads an image that is not already in the nearest caches,
// as on the robot, where each image is new. Run on one core:
// taskset -c 0 build/bench/segment_bench
#include "colour_segment.h"

#include <camera/multires.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <ctime>
#include <random>
#include <vector>

namespace {

constexpr double ERS210_MS = 6.884777;
constexpr double ERS210A_MS = 2.721932;
constexpr int IMAGES = 16;

double ThreadCpuSeconds() {
    timespec now{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
}

// A scene like the profile's: a pale wall above a darker floor, a pink ball
// in the middle, the sensor's noise drawn from seed.
camera::YCrCbImage Scene(unsigned seed) {
    std::mt19937 random(seed);
    std::normal_distribution<double> noise(0.0, 2.0);
    camera::YCrCbImage image(camera::SENSOR_WIDTH, camera::SENSOR_HEIGHT);
    const int w = image.Width();
    const int h = image.Height();
    for (int row = 0; row < h; ++row) {
        for (int col = 0; col < w; ++col) {
            const double dx = col - w / 2.0;
            const double dy = row - h / 2.0;
            const bool ball = dx * dx + dy * dy < 60.0 * 60.0;
            const double y = ball ? 150.0 : (row < h / 2 ? 180.0 - row * 0.2 : 90.0 + row * 0.1);
            const double cr = ball ? 190.0 : 130.0;
            const double cb = ball ? 140.0 : 120.0;
            const auto level = [&](double v) {
                return static_cast<std::uint8_t>(
                    std::lround(std::fmin(255.0, std::fmax(0.0, v + noise(random)))));
            };
            const std::size_t i = static_cast<std::size_t>(row) * w + col;
            image.y.data[i] = level(y);
            image.cr.data[i] = level(cr);
            image.cb.data[i] = level(cb);
        }
    }
    return image;
}

void BM_SegmentLayerH(benchmark::State& state) {
    const int width = camera::LAYER_H_WIDTH;
    const int height = camera::LAYER_H_HEIGHT;
    std::vector<std::vector<std::uint8_t>> layers;
    std::vector<std::uint8_t> m(
        camera::MultiresLayerBytes(camera::LAYER_M_WIDTH, camera::LAYER_M_HEIGHT));
    std::vector<std::uint8_t> l(
        camera::MultiresLayerBytes(camera::LAYER_L_WIDTH, camera::LAYER_L_HEIGHT));
    for (int k = 0; k < IMAGES; ++k) {
        layers.emplace_back(camera::MultiresLayerBytes(width, height));
        camera::MultiresFilter(Scene(static_cast<unsigned>(k + 1)), layers.back().data(), m.data(),
                               l.data());
    }
    // Eight colour classes in boxes of the chroma plane, as a threshold file holds.
    std::vector<std::uint8_t> table(bench::SEGMENT_TABLE_SIZE);
    for (std::size_t i = 0; i < table.size(); ++i) {
        const int cr = static_cast<int>(i >> bench::SEGMENT_C_BITS) & 63;
        const int cb = static_cast<int>(i) & 63;
        table[i] = static_cast<std::uint8_t>((cr / 8 + cb / 16) % 9);
    }
    std::vector<std::uint8_t> classes(static_cast<std::size_t>(width) * height);
    int next = 0;
    // The thread's CPU clock, the one `--cpu` reads around each handler.
    const double start_s = ThreadCpuSeconds();
    for (auto _ : state) {
        bench::SegmentLayer(layers[static_cast<std::size_t>(next)].data(), width, height,
                            width * camera::MULTIRES_BANDS, table.data(), classes.data());
        benchmark::DoNotOptimize(classes.data());
        benchmark::ClobberMemory();
        next = (next + 1) % IMAGES;
    }
    const double host_ms =
        (ThreadCpuSeconds() - start_s) * 1e3 / static_cast<double>(state.iterations());
    state.counters["host_us"] = host_ms * 1e3;
    state.counters["ers210_factor"] = ERS210_MS / host_ms;
    state.counters["ers210a_factor"] = ERS210A_MS / host_ms;
}
BENCHMARK(BM_SegmentLayerH)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
