// Notify-to-ready round trips between two real objects (built through the
// SDK root, loaded by the runner) on one core: RtSubject answers every
// ASSERT-READY with a notify, RtObserver every notify with ASSERT-READY.
// One iteration is one round trip: two dispatched messages, each through its
// GEN_ENTRY trampoline, stub, OSubject/OObserver and the kernel queue.
// The ...Cpu variants run as aibo-robot --cpu ers210 does: every handler's
// thread CPU time read twice and scaled, its object busy for that long.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "aperios/cpu.h"
#include "aperios/runner.h"

namespace {

std::filesystem::path Tree(bool copy) {
    std::filesystem::path base = std::filesystem::path(AIBO_BENCH_DIR) / "roundtrip";
    std::filesystem::path tree = base / (copy ? "copy" : "region") / "MS";
    std::filesystem::remove_all(tree);
    std::filesystem::create_directories(tree.parent_path());
    std::filesystem::copy(base / "MS", tree, std::filesystem::copy_options::recursive);
    if (copy) {
        std::ofstream(tree / "OPEN-R/MW/CONF/DESIGNDB.CFG")
            << "RT_COPY /MS/OPEN-R/MW/CONF/OBJECT.CFG\n";
    }
    return tree;
}

void RoundTrips(benchmark::State& state, bool copy, bool cpu = false) {
    aperios::RunnerOptions options;
    options.ms_dir = Tree(copy);
    aperios::Runner runner(options);
    if (runner.Boot() != 0) {
        state.SkipWithError("boot failed");
        return;
    }
    aperios::Kernel& kernel = runner.kernel();
    kernel.SetConsole([](std::string_view) {});
    if (cpu) {
        auto costs = std::make_shared<aperios::MeasuredCosts>(
            aperios::CpuFactor(aperios::CpuModel::Ers210));
        kernel.SetCostSource([costs](const aperios::ObjectInfo& o, Selector s, std::int64_t ns) {
            return (*costs)(o, s, ns);
        });
    }
    // DoStart: RtSubject's first notify and RtObserver's first assert.
    runner.Start();
    const aperios::Micros forever = 1LL << 62;
    std::uint64_t before = kernel.DispatchCount();
    for (auto _ : state) {
        kernel.DispatchOne(forever);
        kernel.DispatchOne(forever);
    }
    std::uint64_t dispatched = kernel.DispatchCount() - before;
    state.SetItemsProcessed(static_cast<int64_t>(dispatched / 2));
    state.counters["messages"] = static_cast<double>(dispatched);
}

void BM_RoundTripReusedRegion(benchmark::State& state) { RoundTrips(state, false); }
void BM_RoundTripCopiedData(benchmark::State& state) { RoundTrips(state, true); }

void BM_RoundTripReusedRegionCpu(benchmark::State& state) { RoundTrips(state, false, true); }
void BM_RoundTripCopiedDataCpu(benchmark::State& state) { RoundTrips(state, true, true); }

BENCHMARK(BM_RoundTripReusedRegion)->MinTime(1.0);
BENCHMARK(BM_RoundTripReusedRegionCpu)->MinTime(1.0);
BENCHMARK(BM_RoundTripCopiedData)->MinTime(1.0);
BENCHMARK(BM_RoundTripCopiedDataCpu)->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
