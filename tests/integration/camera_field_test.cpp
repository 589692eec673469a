// Tests the camera on the embedded field through aibo-robot: the BallTrack
// sample finds the pink ball a scenario puts in front of it, turns its head
// to it, and follows it when the ball is moved; frames are dumped as PNG;
// a bad scenario or camera profile stops the run before it starts, naming
// the file and line.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "robot_run.h"

namespace {

namespace fs = std::filesystem;
using aibo_test::BuiltTree;
using aibo_test::RunRobot;
using aibo_test::ScratchDir;

const double DEG = 180.0 / 3.14159265358979;
const char* const PAN = "PRM:/r1/c1/c2-Joint2:j2";

class CameraFieldTest : public ::testing::Test {
protected:
    void SetUp() override { scratch = ScratchDir("camera"); }
    void TearDown() override { fs::remove_all(scratch); }

    // The measured pan (degrees) at each whole 0.5 s, from --trace joints.
    std::map<int, double> PanEveryHalfSecond(const fs::path& csv) {
        std::map<int, double> pan;
        std::ifstream in(csv);
        std::string line;
        while (std::getline(in, line)) {
            std::istringstream s(line);
            std::string t, locator, command, measured;
            std::getline(s, t, ',');
            std::getline(s, locator, ',');
            std::getline(s, command, ',');
            std::getline(s, measured, ',');
            if (locator != PAN) continue;
            double time = std::atof(t.c_str());
            int half = static_cast<int>(std::lround(time * 2));
            if (std::fabs(time * 2 - half) < 0.01)
                pan[half] = std::atof(measured.c_str()) / 1e6 * DEG;
        }
        return pan;
    }

    fs::path scratch;
};

TEST_F(CameraFieldTest, BallTrackTurnsItsHeadToTheBallAndFollowsIt) {
    const std::string scenario =
        std::string(AIBO_SOURCE_DIR) + "/data/scenarios/ball_track.scenario";
    auto r = RunRobot(BuiltTree("BallTrack"),
                      "--duration 7 --scenario '" + scenario + "' --ball-at 3.5,500,200 " +
                          "--trace joints=" + (scratch / "joints.csv").string() +
                          " --dump-frames " + (scratch / "frames").string() + " --dump-every 50",
                      scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("BallTrack: ball found"), std::string::npos) << r.out;
    std::map<int, double> pan = PanEveryHalfSecond(scratch / "joints.csv");
    // The ball 500 mm ahead and 150 mm to the right: atan2(-150, 500) is
    // -16.7 degrees from the body's centre; the neck sits ahead of it, so
    // the head turns a little further.
    // Within 5 degrees short of that and 10 beyond it: the head stops where
    // the ball is near the image centre, past the body's bearing.
    const double right = std::atan2(-150.0, 500.0) * DEG;
    ASSERT_TRUE(pan.count(6));
    EXPECT_LT(pan[6], right + 5.0);
    EXPECT_GT(pan[6], right - 10.0);
    // Moved to 200 mm on the left, the head follows.
    const double left = std::atan2(200.0, 500.0) * DEG;
    ASSERT_TRUE(pan.count(13));
    EXPECT_GT(pan[13], left - 5.0);
    EXPECT_LT(pan[13], left + 10.0);
    // Every 50th image dumped: 175 images, so frames at images 0, 50, 100, 150.
    int pngs = 0;
    for (const auto& entry : fs::directory_iterator(scratch / "frames")) {
        std::string bytes = aibo_test::Slurp(entry.path()).substr(0, 8);
        EXPECT_EQ(bytes, std::string("\x89PNG\r\n\x1a\n", 8)) << entry.path();
        ++pngs;
    }
    EXPECT_EQ(pngs, 4);
}

// No ball on the field: the head sweeps (until a pink beacon, the colour of
// the toy ball, catches its eye, as it would the real robot's).
TEST_F(CameraFieldTest, WithoutABallInViewTheHeadSweeps) {
    auto r = RunRobot(BuiltTree("BallTrack"),
                      "--duration 4 --trace joints=" + (scratch / "joints.csv").string(), scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::map<int, double> pan = PanEveryHalfSecond(scratch / "joints.csv");
    double lo = 1e9, hi = -1e9;
    for (const auto& p : pan) {
        lo = std::fmin(lo, p.second);
        hi = std::fmax(hi, p.second);
    }
    EXPECT_GT(hi - lo, 30.0);
}

TEST_F(CameraFieldTest, ABadScenarioOrProfileStopsTheRunNamingTheFile) {
    std::ofstream(scratch / "bad.scenario") << "ball pink 100 0\nrobot green 0 0 0\n";
    auto r = RunRobot(BuiltTree("BallTrack"),
                      "--duration 1 --scenario " + (scratch / "bad.scenario").string(), scratch);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("bad.scenario:2:"), std::string::npos) << r.err;
    std::ofstream(scratch / "bad.profile") << "preset = full\ndistortion_k = 0.5\n";
    r = RunRobot(BuiltTree("BallTrack"),
                 "--duration 1 --camera-profile " + (scratch / "bad.profile").string(), scratch);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("bad.profile:2"), std::string::npos) << r.err;
}

}  // namespace
