// Tests the robot's CPU on whole runs: SlowEye's image handler, too slow for the ERS-210,
// gets every image by default and with --cpu host, and only every second or third with
// --cpu ers210 (its frame numbers step by 10 or 15, not 5); SlowMove's late vectors let the
// joints hold and the report counts the underruns; a measured run written with --cpu-costs
// and replayed with --cpu-replay is the same run. Then the schedule seeds: --find-races finds
// Relay's deliberate order-dependent bug and prints the two orders, and finds no race in
// PingPong or the sample team's Chaser.
//
// The --cpu ers210 runs measure the host's CPU time: SlowEye burns about 60 ms of ERS-210
// time per image where 40 ms would already skip, and SlowMove about 20 ms per 8 ms vector, so
// the results hold on a host up to half again as fast as the one they were tuned on.
#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

#include "robot_run.h"

namespace aibo_test {
namespace {

class CpuRunTest : public ::testing::Test {
protected:
    void SetUp() override { scratch = ScratchDir("cpu"); }
    void TearDown() override { std::filesystem::remove_all(scratch); }
    std::filesystem::path scratch;
};

std::vector<int> FrameSteps(const std::string& out) {
    std::vector<int> steps;
    std::regex line("SlowEye: image at frame [0-9]+, step ([0-9]+)");
    for (std::sregex_iterator it(out.begin(), out.end(), line), end; it != end; ++it) {
        steps.push_back(std::stoi((*it)[1]));
    }
    return steps;
}

// The report's row for an object: handlers, cpu%, p50, p90, p99, max, skipped, underruns.
std::vector<double> ReportRow(const std::string& err, const std::string& object) {
    std::regex row("\n" + object +
                   " +([0-9]+) +([0-9.]+)% +([0-9]+) +([0-9]+) +([0-9]+) +([0-9]+)"
                   " +([0-9]+) +([0-9]+)\n");
    std::smatch m;
    std::vector<double> values;
    if (!std::regex_search(err, m, row)) return values;
    for (std::size_t i = 1; i < m.size(); ++i) values.push_back(std::stod(m[i]));
    return values;
}

TEST_F(CpuRunTest, SlowEyeGetsEveryImageByDefault) {
    RunResult r = RunRobot(BuiltTree("SlowEye"), "--duration 3", scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::vector<int> steps = FrameSteps(r.out);
    ASSERT_GE(steps.size(), 60u) << r.out;
    for (int step : steps) EXPECT_EQ(step, 5);
    EXPECT_NE(r.out.find("SlowEye: "), std::string::npos);
    EXPECT_NE(r.out.find(" 0 missed, frame steps 5 to 5"), std::string::npos) << r.out;
    EXPECT_EQ(r.err.find("cpu report"), std::string::npos) << "no report without --cpu";
}

TEST_F(CpuRunTest, OnTheHostsOwnCpuNothingIsLate) {
    RunResult r = RunRobot(BuiltTree("SlowEye"), "--duration 3 --cpu host", scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (int step : FrameSteps(r.out)) EXPECT_EQ(step, 5);
    std::vector<double> eye = ReportRow(r.err, "slowEye");
    std::vector<double> move = ReportRow(r.err, "slowMove");
    ASSERT_EQ(eye.size(), 8u) << r.err;
    ASSERT_EQ(move.size(), 8u) << r.err;
    EXPECT_EQ(eye[6], 0) << "images skipped";
    EXPECT_EQ(move[7], 0) << "underruns";
}

TEST_F(CpuRunTest, OnTheErs210SlowEyeGetsEverySecondOrThirdImage) {
    RunResult r = RunRobot(
        BuiltTree("SlowEye"),
        "--duration 3 --cpu ers210 --trace outputs=" + (scratch / "outputs.csv").string(), scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::vector<int> steps = FrameSteps(r.out);
    ASSERT_GE(steps.size(), 15u) << r.out;
    // Every image it gets comes after at least one it missed; nearly all after one or two
    // (a host hiccup may stretch a handler past a third image).
    std::size_t second_or_third = 0;
    for (int step : steps) {
        EXPECT_GE(step, 10);
        EXPECT_EQ(step % 5, 0) << "frame step " << step;
        if (step == 10 || step == 15) ++second_or_third;
    }
    EXPECT_GE(second_or_third * 10, steps.size() * 9);
    EXPECT_NE(r.out.find("image(s) missed"), std::string::npos) << r.out;
    std::vector<double> eye = ReportRow(r.err, "slowEye");
    ASSERT_EQ(eye.size(), 8u) << r.err;
    EXPECT_GE(eye[2], 40000) << "p50 of SlowEye's handlers, us: longer than an image's 40 ms";
    EXPECT_GE(eye[6], static_cast<double>(steps.size())) << "images skipped";
    // SlowMove's 8 ms vectors take it about 20 ms each: the buffers run dry.
    std::vector<double> move = ReportRow(r.err, "slowMove");
    ASSERT_EQ(move.size(), 8u) << r.err;
    EXPECT_GT(move[7], 100) << "effector underruns";
    // The head held: far fewer pan frames were played than the 375 of 3 s.
    std::string outputs = Slurp(scratch / "outputs.csv");
    std::size_t pan_frames = 0;
    for (std::size_t at = 0; (at = outputs.find("/c2-Joint2:j2,joint", at)) != std::string::npos;
         ++at) {
        ++pan_frames;
    }
    EXPECT_GT(pan_frames, 20u);
    EXPECT_LT(pan_frames, 250u);
}

TEST_F(CpuRunTest, AMeasuredRunReplaysExactly) {
    const std::string costs = (scratch / "costs.txt").string();
    RunResult measured =
        RunRobot(BuiltTree("SlowEye"),
                 "--duration 2 --cpu ers210 --trace-hash --cpu-costs " + costs, scratch);
    ASSERT_EQ(measured.exit_code, 0) << measured.err;
    RunResult replayed =
        RunRobot(BuiltTree("SlowEye"), "--duration 2 --trace-hash --cpu-replay " + costs, scratch);
    ASSERT_EQ(replayed.exit_code, 0) << replayed.err;
    std::smatch a, b;
    std::regex hash("trace hash [0-9a-f]+ after [0-9]+ messages");
    ASSERT_TRUE(std::regex_search(measured.err, a, hash)) << measured.err;
    ASSERT_TRUE(std::regex_search(replayed.err, b, hash)) << replayed.err;
    EXPECT_EQ(a.str(), b.str());
    EXPECT_EQ(measured.out, replayed.out);
    EXPECT_EQ(replayed.err.find("does not match"), std::string::npos) << replayed.err;
}

TEST_F(CpuRunTest, FindRacesFindsRelaysOrderDependentBug) {
    RunResult r = RunRobot(BuiltTree("Relay"), "--duration 1 --find-races 20", scratch);
    EXPECT_EQ(r.exit_code, 4) << r.out << r.err;
    EXPECT_NE(r.out.find("differs from seed 0's: a race"), std::string::npos) << r.out;
    // Judge's two reports of one vector, in the two orders.
    EXPECT_NE(r.out.find("judge says something else; its messages came in another order"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("judge Notify[0] 344\n    0.064190 judge Notify[1]"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("judge Notify[1] 344\n    0.064190 judge Notify[0]"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("Judge: Keeper reports frame"), std::string::npos) << r.out;
    // Seed 0 alone never shows it.
    RunResult plain = RunRobot(BuiltTree("Relay"), "--duration 1", scratch);
    ASSERT_EQ(plain.exit_code, 0) << plain.err;
    EXPECT_EQ(plain.out.find("Judge: Keeper reports frame"), std::string::npos) << plain.out;
    EXPECT_NE(plain.out.find(" 0 disagreed"), std::string::npos) << plain.out;
}

TEST_F(CpuRunTest, PingPongAndChaserHaveNoRace) {
    RunResult pingpong = RunRobot(BuiltTree("PingPong"), "--duration 1 --find-races 5", scratch);
    EXPECT_EQ(pingpong.exit_code, 0) << pingpong.out << pingpong.err;
    EXPECT_NE(pingpong.out.find("no race: 5 seeds"), std::string::npos) << pingpong.out;
    RunResult chaser = RunRobot(BuiltTree("Chaser"), "--duration 2 --find-races 3", scratch);
    EXPECT_EQ(chaser.exit_code, 0) << chaser.out << chaser.err;
    EXPECT_NE(chaser.out.find("no race: 3 seeds"), std::string::npos) << chaser.out;
}

}  // namespace
}  // namespace aibo_test
