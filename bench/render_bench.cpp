// Rendering speed of the field through OSMesa: a full 352 x 288 frame, a
// band of 36 rows (one eighth, as the CMOS line-exposure model renders
// them) and a 176 x 144 frame (the figure anchors.md quotes). Run on one
// core: taskset -c 0 build/bench/render_bench. LP_NUM_THREADS=0 (set by the
// renderer unless the environment sets it) keeps llvmpipe in one thread.
#include <benchmark/benchmark.h>

#include <string>

#include "camera/pose.h"
#include "camera/renderer.h"
#include "camera/scene.h"

namespace {

constexpr double DEG = 3.14159265358979323846 / 180.0;

const camera::FieldScene& Field() {
    static const camera::FieldScene scene =
        camera::LoadScene(std::string(AIBO_SOURCE_DIR) + "/data/scenes/field_2004.scene");
    return scene;
}

const camera::WorldState& Match() {
    static const camera::WorldState state =
        camera::LoadScenario(std::string(AIBO_SOURCE_DIR) + "/data/scenarios/match_2v2.scenario");
    return state;
}

// A robot's view down the field towards the yellow goal: carpet, lines, the
// goal, two beacons, the ball and robots.
camera::CameraPose View() { return camera::MakeCameraPose(-300, -150, 160, 0.1, -8 * DEG, 0); }

void BM_FullFrame(benchmark::State& st) {
    const int w = static_cast<int>(st.range(0)), h = static_cast<int>(st.range(1));
    camera::Renderer renderer(Field(), w, h);
    camera::RgbImage image;
    for (auto _ : st) {
        renderer.Render(View(), Match(), image);
        benchmark::DoNotOptimize(image.rgb.data());
    }
    st.SetLabel(renderer.DriverName());
    st.counters["drawn"] = renderer.LastStats().objects_drawn;
}
BENCHMARK(BM_FullFrame)->Args({352, 288})->Args({176, 144})->Unit(benchmark::kMicrosecond);

void BM_Band36(benchmark::State& st) {
    camera::Renderer renderer(Field());
    camera::RgbImage image;
    renderer.Render(View(), Match(), image);
    for (auto _ : st) {
        renderer.RenderRows(View(), Match(), 144, 180, image);
        benchmark::DoNotOptimize(image.rgb.data());
    }
    st.counters["drawn"] = renderer.LastStats().objects_drawn;
}
BENCHMARK(BM_Band36)->Unit(benchmark::kMicrosecond);

// A whole frame as eight bands of 36 rows: the cost of line exposure.
void BM_FrameInEightBands(benchmark::State& st) {
    camera::Renderer renderer(Field());
    camera::RgbImage image;
    renderer.Render(View(), Match(), image);
    for (auto _ : st) {
        for (int b = 0; b < 8; ++b)
            renderer.RenderRows(View(), Match(), b * 36, b * 36 + 36, image);
        benchmark::DoNotOptimize(image.rgb.data());
    }
}
BENCHMARK(BM_FrameInEightBands)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
