// Boots the sample robots' memory-stick trees with aibo-robot and checks what
// they print: the lifecycle, the handshake through real objects, time events,
// design data and /MS files, determinism, a clean end on SIGINT, and a
// Sony-style Makefile build with only OPENRSDK_ROOT changed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>
#include <vector>

#include "robot_run.h"

namespace aibo_test {
namespace {

class BootTest : public ::testing::Test {
protected:
    void SetUp() override { scratch = ScratchDir("boot"); }
    void TearDown() override { std::filesystem::remove_all(scratch); }

    std::vector<std::string> Lines(const std::string& text) {
        std::vector<std::string> lines;
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);) lines.push_back(line);
        return lines;
    }

    std::filesystem::path scratch;
};

TEST_F(BootTest, HelloGreetsAtStartAndLogsAtStop) {
    RunResult r = RunRobot(BuiltTree("Hello"), "--duration 1", scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::vector<std::string> lines = Lines(r.out);
    ASSERT_EQ(lines.size(), 2u) << r.out;
    EXPECT_EQ(lines[0], "Hello from an emulated ERS-210!");
    EXPECT_TRUE(std::regex_match(
        lines[1], std::regex(R"(\[oid:80000040,prio:3\] Goodbye after 1\.0000\d\d s)")))
        << lines[1];
}

// OPENR::GetRobotDesign answers with the design the run boots as.
TEST_F(BootTest, HelloGreetsAsTheDesignGiven) {
    RunResult r = RunRobot(BuiltTree("Hello"), "--duration 1 --design ERS-220", scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("Hello from an emulated ERS-220!"), std::string::npos) << r.out;
}

TEST_F(BootTest, HelpNamesEveryOption) {
    RunResult r = RunRobot(BuiltTree("Hello"), "--help", scratch);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    for (const char* option : {"--pause-at SECONDS", "--trace outputs=FILE", "--trace joints=FILE",
                               "--trace body=FILE", "--trace messages=FILE", "--design NAME"}) {
        EXPECT_NE(r.out.find(option), std::string::npos) << option << "\n" << r.out;
    }
}

TEST_F(BootTest, PingPongRunsTheHandshakeThroughRealObjects) {
    RunResult r = RunRobot(BuiltTree("PingPong"), "--duration 1", scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::vector<std::string> lines = Lines(r.out);
    std::vector<std::string> rounds, checks, counts;
    for (const std::string& l : lines) {
        if (l.rfind("Pinger: round", 0) == 0) rounds.push_back(l);
        if (l.rfind("Checker:", 0) == 0) checks.push_back(l);
        if (l.rfind("Counter: ping", 0) == 0) counts.push_back(l);
    }
    // Checker holds the previous ping, so Pinger alternates its two regions.
    EXPECT_EQ(rounds, (std::vector<std::string>{
                          "Pinger: round 1 in region 0", "Pinger: round 2 in region 1",
                          "Pinger: round 3 in region 0", "Pinger: round 4 in region 1",
                          "Pinger: round 5 in region 0"}));
    ASSERT_EQ(checks.size(), 5u) << r.out;
    EXPECT_EQ(checks[0], "Checker: first round 1");
    for (size_t i = 1; i < checks.size(); ++i)
        EXPECT_NE(checks[i].find("in order"), std::string::npos);
    ASSERT_EQ(counts.size(), 5u);
    // The first ping was sent in DoStart, before any observer asserted; it
    // arrived when they did.
    EXPECT_TRUE(std::regex_search(counts[0], std::regex(R"(ping #1 \(1 data\) at 0\.\d{6} s)")))
        << counts[0];
    EXPECT_NE(r.out.find("Counter: 5 pings"), std::string::npos);
    EXPECT_NE(r.out.find("Pinger: sent 5 pings"), std::string::npos);
}

TEST_F(BootTest, TickerFollowsVirtualTimeAndReadsTheStick) {
    RunResult r = RunRobot(BuiltTree("Ticker"), "--duration 2", scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("Ticker: design data GREETING is 29 bytes: Hello from the memory stick."),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("Ticker: fopen read: Hello from the memory stick."), std::string::npos);
    // Ticks come every 250 ms of virtual time, counted from DoStart.
    std::regex tick(R"(Ticker: tick (\d) at (\d+)\.(\d{6}) s)");
    std::vector<long> at;
    for (auto it = std::sregex_iterator(r.out.begin(), r.out.end(), tick);
         it != std::sregex_iterator(); ++it) {
        at.push_back(std::stol((*it)[2]) * 1000000 + std::stol((*it)[3]));
    }
    ASSERT_EQ(at.size(), 4u) << r.out;
    EXPECT_GE(at[0], 250000);
    EXPECT_LT(at[0], 251000);
    for (size_t i = 1; i < at.size(); ++i) EXPECT_EQ(at[i] - at[i - 1], 250000);
    EXPECT_NE(r.out.find("Ticker: cancelled the time event"), std::string::npos);
    EXPECT_NE(r.out.find("Ticker: 4 ticks"), std::string::npos);
}

// Blink drives the face LEDs and ears through OVirtualRobotComm's effector:
// even and odd LEDs swap every 512 ms (period 64 frames), the ears with them.
TEST_F(BootTest, BlinkAlternatesTheFaceLedsEvery512ms) {
    auto csv = scratch / "outputs.csv";
    RunResult r = RunRobot(BuiltTree("Blink"),
                           "--duration 3 --trace outputs='" + csv.string() + "'", scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::vector<std::string> lines = Lines(Slurp(csv));
    ASSERT_FALSE(lines.empty());
    EXPECT_EQ(lines[0], "time_s,locator,kind,value");
    std::vector<long> l1_at, l2_at;
    std::vector<int> l1, l2, ear;
    std::regex row(R"((\d+)\.(\d{6}),([^,]+),(\w+),(-?\d+))");
    for (const std::string& line : lines) {
        std::smatch m;
        if (!std::regex_match(line, m, row)) continue;
        long at = std::stol(m[1]) * 1000000 + std::stol(m[2]);
        if (m[3] == "PRM:/r1/c1/c2/c3/l1-LED2:l1") {
            l1_at.push_back(at);
            l1.push_back(std::stoi(m[5]));
        } else if (m[3] == "PRM:/r1/c1/c2/c3/l2-LED2:l2") {
            l2_at.push_back(at);
            l2.push_back(std::stoi(m[5]));
        } else if (m[3] == "PRM:/r1/c1/c2/c3/e1-Joint3:j5") {
            ear.push_back(std::stoi(m[5]));
        }
    }
    ASSERT_GE(l1.size(), 5u) << Slurp(csv);
    ASSERT_EQ(l1.size(), l2.size());
    for (size_t i = 0; i < l1.size(); ++i) {
        EXPECT_NE(l1[i], l2[i]) << i;  // even against odd
        if (i > 0) {
            EXPECT_NE(l1[i], l1[i - 1]) << i;  // it toggles
            EXPECT_EQ(l1_at[i] - l1_at[i - 1], 512000) << i;
        }
    }
    ASSERT_EQ(ear.size(), l1.size());
    EXPECT_NE(ear[0], ear[1]);
}

// HeadPan gives its head joints gains and pans: the measured pan follows the
// command with a lag, reaches its +-60 degree peaks, and tilt, after gravity's
// first sag has been taken out by the I term, stays at zero.
TEST_F(BootTest, HeadPanTracksItsCommandWithALag) {
    auto csv = scratch / "joints.csv";
    RunResult r = RunRobot(BuiltTree("HeadPan"),
                           "--duration 8 --trace joints='" + csv.string() + "'", scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::regex row(R"((\d+)\.(\d{6}),([^,]+),(-?\d+),(-?\d+))");
    double max_pan = 0, max_lag = 0, max_tilt = 0, max_sag = 0;
    int pan_rows = 0;
    for (const std::string& line : Lines(Slurp(csv))) {
        std::smatch m;
        if (!std::regex_match(line, m, row)) continue;
        double command = std::stod(m[4]) * 180e-6 / M_PI,
               measured = std::stod(m[5]) * 180e-6 / M_PI;
        if (m[3] == "PRM:/r1/c1/c2-Joint2:j2") {
            ++pan_rows;
            max_pan = std::max(max_pan, measured);
            max_lag = std::max(max_lag, std::abs(command - measured));
        } else if (m[3] == "PRM:/r1/c1-Joint2:j1") {
            max_sag = std::max(max_sag, std::abs(measured));
            if (std::stoi(m[1]) >= 2) max_tilt = std::max(max_tilt, std::abs(measured));
        }
    }
    // Every 8 ms for 8 s, counted from the first frame just after start.
    EXPECT_EQ(pan_rows, 999);
    EXPECT_NEAR(max_pan, 60.0, 1.5);
    EXPECT_GT(max_lag, 0.5);  // it lags ...
    EXPECT_LT(max_lag, 5.0);  // ... but follows
    EXPECT_LT(max_sag, 3.0);  // the head's weight, before I holds it
    EXPECT_LT(max_tilt, 0.01);
}

// The pause switch reaches an observer of the power status, which turns the
// motors off and calls Shutdown: the run ends there, with DoStop.
TEST_F(BootTest, ThePauseSwitchShutsTheRobotDown) {
    RunResult r = RunRobot(BuiltTree("PowerWatch"), "--duration 60 --pause-at 2.5", scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("PowerWatch: battery 100 %, 7400 mV, motors on"), std::string::npos)
        << r.out;
    EXPECT_TRUE(
        std::regex_search(r.out, std::regex(R"(pause switch at 2\.5000\d\d s, shutting down)")))
        << r.out;
    EXPECT_NE(r.out.find("PowerWatch: stopped"), std::string::npos);
    EXPECT_NE(r.err.find("the robot shut down (OPENR::Shutdown)"), std::string::npos) << r.err;
}

TEST_F(BootTest, TheSameTreeGivesTheSameTraceHash) {
    auto hash = [&](const std::string& robot) {
        RunResult r = RunRobot(BuiltTree(robot), "--duration 1 --trace-hash", scratch);
        EXPECT_EQ(r.exit_code, 0) << r.err;
        std::smatch m;
        EXPECT_TRUE(std::regex_search(r.err, m, std::regex("trace hash ([0-9a-f]{16})"))) << r.err;
        return m.size() > 1 ? m[1].str() : std::string();
    };
    std::string first = hash("PingPong");
    EXPECT_EQ(hash("PingPong"), first);
    EXPECT_NE(hash("Ticker"), first);
}

TEST_F(BootTest, TraceFileListsEveryDispatch) {
    auto trace = scratch / "trace.txt";
    RunResult r =
        RunRobot(BuiltTree("Ticker"), "--duration 1 --trace '" + trace.string() + "'", scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::string text = Slurp(trace);
    EXPECT_NE(text.find("0.000000 ticker Init"), std::string::npos) << text;
    EXPECT_TRUE(std::regex_search(text, std::regex(R"(\n0\.2500\d\d ticker Tick 0\n)"))) << text;
}

TEST_F(BootTest, SigintEndsTheRunCleanly) {
    auto out = scratch / "out.txt";
    std::string cmd = std::string(AIBO_BIN_DIR) + "/aibo-robot '" + BuiltTree("Hello").string() +
                      "' --realtime >'" + out.string() +
                      "' 2>&1 & pid=$!; sleep 1; kill -INT $pid; wait $pid";
    int status = std::system(cmd.c_str());
    EXPECT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0);
    std::string text = Slurp(out);
    EXPECT_NE(text.find("Hello from an emulated ERS-210!"), std::string::npos) << text;
    EXPECT_NE(text.find("Goodbye after"), std::string::npos) << text;
}

TEST_F(BootTest, UncompressedObjectsBootToo) {
    auto ms = CopyTree(BuiltTree("Hello"), scratch);
    auto bin = ms / "OPEN-R/MW/OBJS/HELLO.BIN";
    RunResult g = RunCommand("gzip -dc '" + bin.string() + "' > '" + bin.string() +
                                 ".raw' && mv '" + bin.string() + ".raw' '" + bin.string() + "'",
                             scratch);
    ASSERT_EQ(g.exit_code, 0) << g.err;
    RunResult r = RunRobot(ms, "--duration 0.1", scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("Hello from an emulated ERS-210!"), std::string::npos);
}

TEST_F(BootTest, SonyStyleMakefileBuildsWithOnlyTheSdkRootChanged) {
    auto copy = scratch / "Hello";
    std::filesystem::copy(std::filesystem::path(AIBO_SOURCE_DIR) / "sample_robots/Hello", copy,
                          std::filesystem::copy_options::recursive);
    RunResult make = RunCommand("make -C '" + copy.string() + "' OPENRSDK_ROOT='" +
                                    std::string(AIBO_SDK_ROOT) + "' install",
                                scratch, 300);
    ASSERT_EQ(make.exit_code, 0) << make.out << make.err;
    RunResult r = RunRobot(copy / "MS", "--duration 0.5", scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("Hello from an emulated ERS-210!"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace aibo_test
