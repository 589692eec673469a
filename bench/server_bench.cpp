// The world server alone in lock-step: one process, the server and its stand-in host on one
// thread, N scripted robots over loopback on another, each tick every robot sends its input
// and waits for its WorldTick. Reports lock-step ticks per second.
#include <benchmark/benchmark.h>

#include <memory>
#include <thread>

#include <boost/asio/post.hpp>

#include "world/client.h"
#include "world/lockstep_host.h"
#include "world/server.h"

namespace {

void BM_LockstepTicks(benchmark::State& state) {
    const int robots = static_cast<int>(state.range(0));
    boost::asio::io_context io;
    world::LockstepHost host;
    world::ServerOptions options;
    options.port = 0;
    options.log = [](const std::string&) {};
    world::Server server(io, options, host);
    std::thread thread([&io] { io.run(); });

    std::vector<std::unique_ptr<world::Client>> clients;
    uint32_t tick = 0;
    for (int i = 0; i < robots; ++i) {
        auto client = std::make_unique<world::Client>();
        world::Hello hello;
        hello.robot_name = "bench-" + std::to_string(i);
        hello.team = i % 2 ? world::Team::Blue : world::Team::Red;
        auto welcome = client->Connect("127.0.0.1", server.Port(), hello, std::chrono::seconds(10));
        if (!welcome) {
            state.SkipWithError(client->Error().c_str());
            break;
        }
        tick = welcome->first_tick;
        clients.push_back(std::move(client));
    }
    // A realistic input: the ERS-210's 15 leg, head and tail joints and two contact points.
    world::RobotTick input;
    input.dx = 1.0;
    for (uint8_t j = 0; j < 15; ++j) input.joints.push_back({j, 1000 * j});
    input.contacts = {{100, 20, 10, 0, 0}, {100, -20, 10, 0, 0}};
    bool ok = static_cast<int>(clients.size()) == robots;
    for (auto _ : state) {
        if (!ok) break;
        input.tick = tick++;
        for (auto& client : clients) client->Send(input);
        for (auto& client : clients) {
            if (!client->ReceiveTick(std::chrono::seconds(10))) {
                state.SkipWithError(client->Error().c_str());
                ok = false;
                break;
            }
        }
    }
    state.counters["ticks_per_s"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    for (auto& client : clients) client->Close();
    boost::asio::post(io, [&server] { server.Stop(); });
    thread.join();
}

}  // namespace

BENCHMARK(BM_LockstepTicks)->Arg(1)->Arg(8)->Arg(32)->UseRealTime()->MinTime(2.0);
BENCHMARK_MAIN();
