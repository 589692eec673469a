// What the monitor's JSON costs: SnapshotJson, the message every watching browser gets each
// time the world moves, for 8 robots (a full match) and 32, and ParseJson reading it back
// (the path a recording's lines take when it is replayed). One iteration is one snapshot.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "world/monitor.h"
#include "world/state.h"

namespace {

// A match's world: `robots` robots spread over the field, each with its ports and radio counts.
void Match(int robots, world::WorldState* state, std::vector<world::MonitorRobotInfo>* info) {
    state->tick = 1234;
    state->ball.x = 321.5;
    state->ball.y = -87.25;
    for (int i = 0; i < robots; ++i) {
        world::Robot r;
        r.id = i + 1;
        r.name = (i % 2 == 0 ? "red" : "blue") + std::to_string(i / 2 + 1);
        r.team = i % 2 == 0 ? world::Team::Red : world::Team::Blue;
        r.x = -1800.0 + 450.0 * i;
        r.y = (i % 3 - 1) * 600.0;
        r.heading = 0.1 * i;
        r.ball_touches = static_cast<std::uint32_t>(i);
        r.distance_walked = 100.0 * i;
        state->robots.push_back(r);
        world::MonitorRobotInfo m;
        m.id = r.id;
        m.name = r.name;
        m.head_pan_rad = 0.2;
        m.radio_sent = 100u + static_cast<unsigned>(i);
        m.radio_received = 90;
        m.radio_lost = 3;
        m.ports.push_back({"tcp", 59000, 60000 + i});
        m.ports.push_back({"udp", 7040, 61000 + i});
        info->push_back(m);
    }
}

void BM_SnapshotJson(benchmark::State& bench) {
    world::WorldState state;
    std::vector<world::MonitorRobotInfo> info;
    Match(static_cast<int>(bench.range(0)), &state, &info);
    std::size_t bytes = 0;
    for (auto _ : bench) {
        const std::string json = world::SnapshotJson(state, info, false, 1.0, 9872);
        bytes += json.size();
        benchmark::DoNotOptimize(json.data());
    }
    bench.SetBytesProcessed(static_cast<int64_t>(bytes));
}
BENCHMARK(BM_SnapshotJson)->Arg(8)->Arg(32);

void BM_ParseSnapshot(benchmark::State& bench) {
    world::WorldState state;
    std::vector<world::MonitorRobotInfo> info;
    Match(static_cast<int>(bench.range(0)), &state, &info);
    const std::string json = world::SnapshotJson(state, info, false, 1.0, 9872);
    for (auto _ : bench) {
        std::string error;
        auto value = world::ParseJson(json, &error);
        if (!value) bench.SkipWithError(error.c_str());
        benchmark::DoNotOptimize(value);
    }
    bench.SetBytesProcessed(static_cast<int64_t>(bench.iterations() * json.size()));
}
BENCHMARK(BM_ParseSnapshot)->Arg(8)->Arg(32);

}  // namespace

BENCHMARK_MAIN();
