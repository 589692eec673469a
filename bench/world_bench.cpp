// Ticks per second of the world's Step (world/step.h) with 1, 4, 8 and 32
// robots, each walking a circle with two paws and the head as contact
// points, the ball rolling among them. One iteration is one 8 ms tick.
// CheckedTicks adds the world host's check of every robot's RobotTick
// (world/input_check.h) to each tick.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "world/field.h"
#include "world/input_check.h"
#include "world/rng.h"
#include "world/state.h"
#include "world/step.h"

namespace {

world::RobotInput CircleWalk(int index) {
    world::RobotInput in;
    in.dx = 2.0;
    in.dtheta = index % 2 == 0 ? 0.01 : -0.01;
    for (const double side : {-1.0, 1.0}) {
        world::ContactPoint paw;
        paw.x = 150.0;
        paw.y = side * 50.0;
        paw.vx = 200.0;
        in.contacts.push_back(paw);
    }
    world::ContactPoint head;
    head.x = 170.0;
    head.radius = 30.0;
    in.contacts.push_back(head);
    return in;
}

// The robots in a grid of 8 columns over the field, 500 mm apart, rows 600 mm apart, and a
// rolling ball.
world::WorldState Grid(int robots) {
    world::WorldState state;
    for (int i = 0; i < robots; ++i) {
        world::Robot r;
        r.id = i + 1;
        r.name = "robot" + std::to_string(i + 1);
        r.team = i % 2 == 0 ? world::Team::Red : world::Team::Blue;
        r.x = -1750.0 + 500.0 * (i % 8);
        r.y = -900.0 + 600.0 * (i / 8);
        r.heading = 0.7 * i;
        state.robots.push_back(r);
    }
    state.ball = {100.0, 50.0, 1500.0, 900.0};
    return state;
}

void StepTicks(benchmark::State& bench) {
    const int robots = static_cast<int>(bench.range(0));
    const world::FieldSpec spec = world::DefaultField2004();
    const world::FieldGeometry geometry = world::BuildGeometry(spec);
    world::WorldState state = Grid(robots);
    std::vector<world::RobotInput> inputs;
    for (int i = 0; i < robots; ++i) inputs.push_back(CircleWalk(i));
    world::Rng rng(1);
    for (auto _ : bench) {
        world::Step(spec, geometry, state, inputs, rng);
        benchmark::DoNotOptimize(state.ball.x);
    }
    bench.SetItemsProcessed(bench.iterations());
    bench.counters["ticks/s"] =
        benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(StepTicks)->Arg(1)->Arg(4)->Arg(8)->Arg(32)->MinTime(1.0);

// The same ticks as the world host runs them: each robot's RobotTick as it comes off the
// wire (15 joints, four paws) checked against the ERS-210 (CheckRobotTick) before the step.
void CheckedTicks(benchmark::State& bench) {
    const int robots = static_cast<int>(bench.range(0));
    const world::FieldSpec spec = world::DefaultField2004();
    const world::FieldGeometry geometry = world::BuildGeometry(spec);
    world::WorldState state = Grid(robots);
    std::vector<world::RobotInput> inputs;
    std::vector<world::RobotTick> wire(robots);
    for (int i = 0; i < robots; ++i) {
        inputs.push_back(CircleWalk(i));
        wire[i].dx = inputs[i].dx;
        wire[i].dtheta = inputs[i].dtheta;
        wire[i].attitude = {100.0, 0.1, 0.0};
        for (uint8_t id = 0; id < 15; ++id) wire[i].joints.push_back({id, 100000 * (id % 5)});
        for (int paw = 0; paw < 4; ++paw) {
            wire[i].contacts.push_back({state.robots[i].x + 60.0, state.robots[i].y, 0.0, 200.0, 0.0});
        }
    }
    world::Rng rng(1);
    for (auto _ : bench) {
        for (int i = 0; i < robots; ++i) {
            const world::Robot& r = state.robots[i];
            wire[i].contacts[0].x = r.x + 60.0;
            wire[i].contacts[0].y = r.y;
            benchmark::DoNotOptimize(world::CheckRobotTick(wire[i], r.x, r.y));
        }
        world::Step(spec, geometry, state, inputs, rng);
        benchmark::DoNotOptimize(state.ball.x);
    }
    bench.SetItemsProcessed(bench.iterations());
    bench.counters["ticks/s"] =
        benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(CheckedTicks)->Arg(1)->Arg(4)->Arg(8)->Arg(32)->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
