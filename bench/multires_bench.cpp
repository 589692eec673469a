// Speed of the image sensor's last two stages (camera_model): the
// multiresolution filter (352 x 288 -> layers H, M, L) and the colour
// detection engine (layer M -> layer C and the channel counts), alone and
// together, on a random frame. The whole camera pipeline has 1 ms per frame;
// these two should take well under 0.1 ms of it. Run on one core:
// taskset -c 0 build/bench/multires_bench
#include <camera/cdt.h>
#include <camera/multires.h>

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace {

camera::YCrCbImage RandomFrame() {
    std::mt19937 random(1);
    std::uniform_int_distribution<int> level(0, 255);
    camera::YCrCbImage image(camera::SENSOR_WIDTH, camera::SENSOR_HEIGHT);
    for (camera::Plane8* plane : {&image.y, &image.cr, &image.cb}) {
        for (auto& v : plane->data) v = static_cast<std::uint8_t>(level(random));
    }
    return image;
}

// Eight channels with boxes that differ per Y segment, as a team's table does.
camera::CdtTable EightChannelTable() {
    camera::CdtTable table;
    for (int k = 0; k < camera::CDT_CHANNELS; ++k) {
        for (int seg = 0; seg < camera::CDT_Y_SEGMENTS; ++seg) {
            const int lo = (k * 29 + seg * 3) % 200;
            table.entry[k][seg] = camera::CdtEntry(
                static_cast<std::uint8_t>(lo + 50), static_cast<std::uint8_t>(lo),
                static_cast<std::uint8_t>(lo + 40), static_cast<std::uint8_t>(lo / 2));
        }
    }
    return table;
}

struct Buffers {
    std::vector<std::uint8_t> h, m, l, c;
    Buffers()
        : h(camera::MultiresLayerBytes(camera::LAYER_H_WIDTH, camera::LAYER_H_HEIGHT)),
          m(camera::MultiresLayerBytes(camera::LAYER_M_WIDTH, camera::LAYER_M_HEIGHT)),
          l(camera::MultiresLayerBytes(camera::LAYER_L_WIDTH, camera::LAYER_L_HEIGHT)),
          c(static_cast<std::size_t>(camera::LAYER_M_WIDTH) * camera::LAYER_M_HEIGHT) {}
};

void BM_MultiresFilter(benchmark::State& state) {
    const camera::YCrCbImage frame = RandomFrame();
    Buffers buffers;
    for (auto _ : state) {
        camera::MultiresFilter(frame, buffers.h.data(), buffers.m.data(), buffers.l.data());
        benchmark::DoNotOptimize(buffers.l.data());
        benchmark::ClobberMemory();
    }
}
BENCHMARK(BM_MultiresFilter);

void BM_ColourDetection(benchmark::State& state) {
    const camera::YCrCbImage frame = RandomFrame();
    Buffers buffers;
    camera::MultiresFilter(frame, buffers.h.data(), buffers.m.data(), buffers.l.data());
    const camera::CdtEngine engine(EightChannelTable());
    std::uint32_t counts[camera::CDT_CHANNELS];
    for (auto _ : state) {
        engine.Detect(buffers.m.data(), camera::LAYER_M_WIDTH, camera::LAYER_M_HEIGHT,
                      camera::MULTIRES_BANDS, buffers.c.data(), counts);
        benchmark::DoNotOptimize(counts);
        benchmark::ClobberMemory();
    }
}
BENCHMARK(BM_ColourDetection);

// Both stages and the four tags: what the image sensor spends per frame.
void BM_MultiresAndColourDetection(benchmark::State& state) {
    const camera::YCrCbImage frame = RandomFrame();
    Buffers buffers;
    const camera::CdtEngine engine(EightChannelTable());
    std::uint32_t counts[camera::CDT_CHANNELS];
    for (auto _ : state) {
        camera::MultiresFilter(frame, buffers.h.data(), buffers.m.data(), buffers.l.data());
        engine.Detect(buffers.m.data(), camera::LAYER_M_WIDTH, camera::LAYER_M_HEIGHT,
                      camera::MULTIRES_BANDS, buffers.c.data(), counts);
        camera::FrameTag tag;
        for (int k = 0; k < camera::CDT_CHANNELS; ++k) {
            tag.color_frequency[k] = camera::ColorFrequencyOf(counts[k]);
        }
        camera::WriteLayerTag(buffers.h.data(), camera::LAYER_H_WIDTH, camera::LAYER_H_HEIGHT,
                              camera::MULTIRES_BANDS, tag);
        camera::WriteLayerTag(buffers.m.data(), camera::LAYER_M_WIDTH, camera::LAYER_M_HEIGHT,
                              camera::MULTIRES_BANDS, tag);
        camera::WriteLayerTag(buffers.l.data(), camera::LAYER_L_WIDTH, camera::LAYER_L_HEIGHT,
                              camera::MULTIRES_BANDS, tag);
        camera::WriteLayerTag(buffers.c.data(), camera::LAYER_M_WIDTH, camera::LAYER_M_HEIGHT, 1,
                              tag);
        benchmark::DoNotOptimize(buffers.c.data());
        benchmark::ClobberMemory();
    }
}
BENCHMARK(BM_MultiresAndColourDetection);

// Compiling the tables, done once per SetCdtVectorData, not per frame.
void BM_CdtEngineBuild(benchmark::State& state) {
    const camera::CdtTable table = EightChannelTable();
    for (auto _ : state) {
        camera::CdtEngine engine(table);
        benchmark::DoNotOptimize(&engine);
    }
}
BENCHMARK(BM_CdtEngineBuild);

}  // namespace

BENCHMARK_MAIN();
