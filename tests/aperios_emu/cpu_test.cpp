// Tests the robot's CPU in the kernel through an injected cost source (no clock is read):
// a busy object's messages wait, what a handler sends leaves when it ends, other objects go
// on meanwhile; the schedule seed's orders (seed 0 today's, the same seed the same order, a
// sender's messages to one service never reordered); the outcome hash that ignores the order
// of different objects' output; and the costs file written and read back, the report.
#include "aperios/cpu.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <unistd.h>
#include <vector>

#include "aperios/kernel.h"

namespace aperios {
namespace {

struct Record {
    std::string who;
    std::string what;
    Micros at;
};

std::vector<Record>* g_log = nullptr;

void LogEntry(void* msg) {
    const ObjectInfo* self = ActiveKernel()->CurrentObject();
    g_log->push_back({self->name, static_cast<const char*>(msg), ActiveKernel()->Now()});
}

// Object b's entry 5: logs, then sends "from b" to object a.
void ForwardEntry(void* msg) {
    LogEntry(msg);
    Send(ActiveKernel()->Objects()[0], 4, const_cast<char*>("from b"), 7);
}

void PrintEntry(void* msg) { ActiveKernel()->ConsoleWrite(static_cast<const char*>(msg)); }

class CpuKernelTest : public ::testing::Test {
protected:
    void SetUp() override {
        g_log = &log;
        SetActiveKernel(&kernel);
        a = kernel.AddObject("a", "<test>");
        b = kernel.AddObject("b", "<test>");
        c = kernel.AddObject("c", "<test>");
        kernel.SetEntry(a, 4, LogEntry, "Log");
        kernel.SetEntry(b, 4, LogEntry, "Log");
        kernel.SetEntry(c, 4, LogEntry, "Log");
        kernel.SetEntry(b, 5, ForwardEntry, "Forward");
        kernel.SetEntry(a, 6, PrintEntry, "Print");
        kernel.SetEntry(b, 6, PrintEntry, "Print");
    }
    void TearDown() override { SetActiveKernel(nullptr); }

    // Every handler of a costs 100 us, of b 50 us, of c 1 us, whatever the host took.
    void FixedCosts() {
        kernel.SetCostSource([](const ObjectInfo& o, Selector, std::int64_t) -> Micros {
            return o.name == "a" ? 100 : o.name == "b" ? 50 : 1;
        });
    }

    Kernel kernel{KernelOptions{10}};
    std::vector<Record> log;
    OID a, b, c;
};

TEST_F(CpuKernelTest, ABusyObjectsMessagesWaitOthersGoOn) {
    FixedCosts();
    kernel.Send(a, 4, const_cast<char*>("one"), 4);
    kernel.Send(a, 4, const_cast<char*>("two"), 4);
    kernel.Send(c, 4, const_cast<char*>("three"), 6);
    kernel.RunUntil(1000);
    ASSERT_EQ(log.size(), 3u);
    EXPECT_EQ(log[0].what, "one");
    EXPECT_EQ(log[0].at, 0);
    // c is not busy: it runs at once, while a works on "one".
    EXPECT_EQ(log[1].what, "three");
    EXPECT_EQ(log[1].at, 0);
    // "two" waited for a's first handler to end.
    EXPECT_EQ(log[2].what, "two");
    EXPECT_EQ(log[2].at, 100);
    EXPECT_EQ(kernel.Object(a)->cpu.handled, 2u);
    EXPECT_EQ(kernel.Object(a)->cpu.busy_us, 200);
}

TEST_F(CpuKernelTest, WhatAHandlerSendsLeavesWhenItEnds) {
    FixedCosts();
    kernel.Send(b, 5, const_cast<char*>("go"), 3);
    kernel.RunUntil(1000);
    ASSERT_EQ(log.size(), 2u);
    EXPECT_EQ(log[0].who, "b");
    EXPECT_EQ(log[1].who, "a");
    EXPECT_EQ(log[1].at, 50);  // b's handler cost 50 us
}

TEST_F(CpuKernelTest, TheHostsTimeIsWhatTheSourceIsGiven) {
    std::vector<std::int64_t> seen;
    kernel.SetCostSource([&seen](const ObjectInfo&, Selector, std::int64_t host_ns) -> Micros {
        seen.push_back(host_ns);
        return 1;
    });
    kernel.Send(a, 4, const_cast<char*>("x"), 2);
    kernel.RunUntil(10);
    ASSERT_EQ(seen.size(), 1u);
    EXPECT_GE(seen[0], 0);
}

TEST_F(CpuKernelTest, WithoutACostSourceEveryMessageCostsTheFixedCost) {
    kernel.Send(a, 4, const_cast<char*>("one"), 4);
    kernel.Send(a, 4, const_cast<char*>("two"), 4);
    kernel.RunUntil(1000);
    ASSERT_EQ(log.size(), 2u);
    EXPECT_EQ(log[1].at, 10);
    EXPECT_EQ(kernel.Object(a)->cpu.handled, 0u);
}

// Sends one message to each of a, b and c (three services of three objects, all due at 0)
// and two to a's other entry... returns the order they ran in.
std::string OrderWithSeed(std::uint64_t seed) {
    Kernel kernel{KernelOptions{10, seed}};
    std::vector<Record> log;
    g_log = &log;
    SetActiveKernel(&kernel);
    std::vector<OID> oids;
    for (const char* name : {"a", "b", "c", "d"}) {
        oids.push_back(kernel.AddObject(name, "<test>"));
        kernel.SetEntry(oids.back(), 4, LogEntry, "Log");
    }
    kernel.Send(oids[0], 4, const_cast<char*>("1"), 2);
    kernel.Send(oids[0], 4, const_cast<char*>("2"), 2);
    kernel.Send(oids[1], 4, const_cast<char*>("3"), 2);
    kernel.Send(oids[2], 4, const_cast<char*>("4"), 2);
    kernel.Send(oids[3], 4, const_cast<char*>("5"), 2);
    kernel.RunUntil(1000);
    SetActiveKernel(nullptr);
    std::string order;
    for (const Record& r : log) order += r.what;
    return order;
}

TEST(ScheduleSeed, ZeroIsTheOrderSent) { EXPECT_EQ(OrderWithSeed(0), "12345"); }

TEST(ScheduleSeed, MessagesDueTogetherAreDeliveredTogether) {
    Kernel kernel{KernelOptions{10, 7}};
    std::vector<Record> log;
    g_log = &log;
    SetActiveKernel(&kernel);
    OID x = kernel.AddObject("x", "<test>");
    OID y = kernel.AddObject("y", "<test>");
    kernel.SetEntry(x, 4, LogEntry, "Log");
    kernel.SetEntry(y, 4, LogEntry, "Log");
    kernel.Send(x, 4, const_cast<char*>("1"), 2);
    kernel.Send(y, 4, const_cast<char*>("2"), 2);
    kernel.Send(y, 4, const_cast<char*>("3"), 2);
    while (kernel.DispatchOne(1000)) {
    }
    SetActiveKernel(nullptr);
    ASSERT_EQ(log.size(), 3u);
    // Whatever the order, every one of them read the time they were due at...
    for (const Record& r : log) EXPECT_EQ(r.at, 0) << r.what;
    // ...and the clock moved on by their three costs after them.
    EXPECT_EQ(kernel.Now(), 30);
}

TEST(ScheduleSeed, OtherSeedsPickOtherOrdersTheSameEachTime) {
    std::map<std::string, int> orders;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        const std::string order = OrderWithSeed(seed);
        EXPECT_EQ(order, OrderWithSeed(seed)) << "seed " << seed;
        // One sender's two messages to one service keep their order.
        EXPECT_LT(order.find('1'), order.find('2')) << order;
        ++orders[order];
    }
    EXPECT_GE(orders.size(), 3u);
}

TEST_F(CpuKernelTest, TheOutcomeIgnoresTheOrderOfDifferentObjectsOutput) {
    auto run = [](bool a_first, std::uint64_t* trace, std::uint64_t* outcome) {
        Kernel k{KernelOptions{10}};
        SetActiveKernel(&k);
        k.SetConsole([](std::string_view) {});
        OID x = k.AddObject("x", "<test>");
        OID y = k.AddObject("y", "<test>");
        k.SetEntry(x, 6, PrintEntry, "Print");
        k.SetEntry(y, 6, PrintEntry, "Print");
        k.Send(a_first ? x : y, 6, const_cast<char*>(a_first ? "x\n" : "y\n"), 3);
        k.Send(a_first ? y : x, 6, const_cast<char*>(a_first ? "y\n" : "x\n"), 3);
        k.RunUntil(1000);
        *trace = k.TraceHash();
        *outcome = k.OutcomeHash();
    };
    std::uint64_t trace1, outcome1, trace2, outcome2;
    run(true, &trace1, &outcome1);
    run(false, &trace2, &outcome2);
    SetActiveKernel(&kernel);
    EXPECT_NE(trace1, trace2);
    EXPECT_EQ(outcome1, outcome2);
    // What one object prints, in another order, is another outcome.
    kernel.SetConsole([](std::string_view) {});
    kernel.Send(a, 6, const_cast<char*>("p\n"), 3);
    kernel.Send(a, 6, const_cast<char*>("q\n"), 3);
    kernel.RunUntil(1000);
    const std::uint64_t pq = kernel.OutcomeHash();
    Kernel other{KernelOptions{10}};
    SetActiveKernel(&other);
    other.SetConsole([](std::string_view) {});
    OID a2 = other.AddObject("a", "<test>");
    other.SetEntry(a2, 6, PrintEntry, "Print");
    other.Send(a2, 6, const_cast<char*>("q\n"), 3);
    other.Send(a2, 6, const_cast<char*>("p\n"), 3);
    other.RunUntil(1000);
    EXPECT_NE(pq, other.OutcomeHash());
    SetActiveKernel(&kernel);
}

TEST(CpuModels, NamesAndFactors) {
    EXPECT_EQ(ParseCpuModel("ers210"), CpuModel::Ers210);
    EXPECT_EQ(ParseCpuModel("ers210a"), CpuModel::Ers210A);
    EXPECT_EQ(ParseCpuModel("host"), CpuModel::Host);
    EXPECT_FALSE(ParseCpuModel("ers7").has_value());
    EXPECT_EQ(CpuFactor(CpuModel::Host), 1.0);
    // Both are slower than the host; the ERS-210A's core runs at twice the clock and did the
    // calibration's work in less than half the ERS-210's time (docs/cpu.md, "The factors").
    EXPECT_GT(CpuFactor(CpuModel::Ers210A), 1.0);
    EXPECT_GT(CpuFactor(CpuModel::Ers210), 2 * CpuFactor(CpuModel::Ers210A));
}

TEST(CpuCosts, MeasuredScalesAndRecordsReplayGivesThemBack) {
    const std::filesystem::path file =
        std::filesystem::temp_directory_path() / ("cpu_test_costs_" + std::to_string(getpid()));
    ObjectInfo object;
    object.name = "Eye";
    {
        MeasuredCosts measured(150.0);
        ASSERT_TRUE(measured.RecordTo(file.string()));
        EXPECT_EQ(measured(object, 5, 400000), 60000);  // 0.4 ms of host time: 60 ms
        EXPECT_EQ(measured(object, 6, 0), 1);           // never nothing
        measured.Flush();
    }
    ReplayedCosts replayed(1.0);
    std::string error;
    ASSERT_TRUE(replayed.Open(file.string(), &error)) << error;
    EXPECT_EQ(replayed(object, 5, 999999999), 60000);
    EXPECT_EQ(replayed(object, 6, 999999999), 1);
    EXPECT_FALSE(replayed.Diverged());
    // Past the file's end it measures again, and says so once.
    EXPECT_EQ(replayed(object, 5, 3000), 3);
    EXPECT_TRUE(replayed.Diverged());
    std::filesystem::remove(file);
}

TEST_F(CpuKernelTest, TheReportHasEachObjectsShareAndCounts) {
    FixedCosts();
    kernel.Send(a, 4, const_cast<char*>("one"), 4);
    kernel.Send(a, 4, const_cast<char*>("two"), 4);
    kernel.Count(a, "images skipped", 3);
    kernel.Count(b, "effector underruns");
    kernel.RunUntil(1000);
    const std::string report = CpuReport(kernel, 1000, CpuModel::Ers210, 150.0);
    // a: 2 handlers, 200 us of 1000: 20 %; p50 100 us; 3 images skipped.
    EXPECT_NE(report.find("a                              2   20.0%       100"), std::string::npos)
        << report;
    EXPECT_NE(report.find("       3          0\n"), std::string::npos) << report;
    EXPECT_NE(report.find("       0          1\n"), std::string::npos) << report;
}

}  // namespace
}  // namespace aperios
