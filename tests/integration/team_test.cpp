// Tests the sample team on the embedded field (no world server) through
// aibo-robot: the Chaser walks to an orange ball 1000 mm ahead, and turns to
// a ball off to either side and walks to it, and takes nothing else on the
// field for the ball; the Goalie, in front of its goal, turns its head and
// body to a ball off to its side and stays where it is, and walks out to
// kick a close ball but no further than a few steps. The body's track comes
// from --trace body, the head's pan from --trace joints. (Kicks move the
// ball only in the world server.)
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "robot_run.h"

namespace {

namespace fs = std::filesystem;
using aibo_test::BuiltTree;
using aibo_test::RunRobot;
using aibo_test::ScratchDir;
using aibo_test::Slurp;
using aibo_test::WriteFile;

struct Pose {
    double t = 0.0;
    double x = 0.0;
    double y = 0.0;
    double heading_deg = 0.0;
};

class TeamTest : public ::testing::Test {
protected:
    void SetUp() override { scratch = ScratchDir("team"); }
    void TearDown() override { fs::remove_all(scratch); }

    // Runs a robot on a scenario of the ball and this robot; the body's
    // track, one row per 8 ms frame.
    std::vector<Pose> Run(const std::string& robot, const std::string& scenario, double seconds) {
        WriteFile(scratch / "test.scenario", scenario);
        auto csv = scratch / "body.csv";
        auto r =
            RunRobot(BuiltTree(robot),
                     "--duration " + std::to_string(seconds) + " --scenario '" +
                         (scratch / "test.scenario").string() + "' --trace body='" + csv.string() +
                         "' --trace joints='" + (scratch / "joints.csv").string() + "'",
                     scratch);
        EXPECT_EQ(r.exit_code, 0) << r.err;
        out = r.out;
        std::vector<Pose> rows;
        std::istringstream in(Slurp(csv));
        std::regex row(R"(([\d.]+),(-?[\d.]+),(-?[\d.]+),(-?[\d.]+),.*)");
        for (std::string line; std::getline(in, line);) {
            std::smatch m;
            if (!std::regex_match(line, m, row)) continue;
            rows.push_back({std::stod(m[1]), std::stod(m[2]), std::stod(m[3]), std::stod(m[4])});
        }
        return rows;
    }

    // The fastest forward swing of a fore leg's J1 (measured, degrees per
    // second) and how far forward either got, degrees.
    void ForeLegSwing(double* fastest, double* farthest) {
        *fastest = 0.0;
        *farthest = -1e9;
        for (const char* locator : {"PRM:/r2/c1-Joint2:j1", "PRM:/r4/c1-Joint2:j1"}) {
            std::istringstream in(Slurp(scratch / "joints.csv"));
            double last_t = -1.0, last = 0.0;
            for (std::string line; std::getline(in, line);) {
                std::istringstream s(line);
                std::string t, loc, command, measured;
                std::getline(s, t, ',');
                std::getline(s, loc, ',');
                std::getline(s, command, ',');
                std::getline(s, measured, ',');
                if (loc != locator) continue;
                double time = std::atof(t.c_str());
                double deg = std::atof(measured.c_str()) / 1e6 * 180.0 / M_PI;
                if (last_t >= 0.0 && time > last_t)
                    *fastest = std::fmax(*fastest, (deg - last) / (time - last_t));
                *farthest = std::fmax(*farthest, deg);
                last_t = time;
                last = deg;
            }
        }
    }

    // The head's measured pan at the end of the run, degrees.
    double FinalPan() {
        std::istringstream in(Slurp(scratch / "joints.csv"));
        double pan = NAN;
        for (std::string line; std::getline(in, line);) {
            std::istringstream s(line);
            std::string t, locator, command, measured;
            std::getline(s, t, ',');
            std::getline(s, locator, ',');
            std::getline(s, command, ',');
            std::getline(s, measured, ',');
            if (locator == "PRM:/r1/c1/c2-Joint2:j2")
                pan = std::atof(measured.c_str()) / 1e6 * 180.0 / M_PI;
        }
        return pan;
    }

    // The first time the body comes within mm of (bx, by); -1 if never.
    static double TimeWithin(const std::vector<Pose>& rows, double bx, double by, double mm) {
        for (const Pose& p : rows)
            if (std::hypot(p.x - bx, p.y - by) < mm) return p.t;
        return -1.0;
    }

    fs::path scratch;
    std::string out;
};

TEST_F(TeamTest, ChaserWalksToTheBallAhead) {
    std::vector<Pose> rows = Run("Chaser", "ball orange 1000 0\nrobot red 0 0 0\n", 30.0);
    ASSERT_GT(rows.size(), 3000u);
    EXPECT_NE(out.find("Chaser: ball found"), std::string::npos) << out;
    // About 50 mm/s: 750 mm in some 16 s.
    double reached = TimeWithin(rows, 1000, 0, 250);
    EXPECT_GT(reached, 0.0);
    EXPECT_LT(reached, 25.0);
    // Straight at it, not round about.
    for (const Pose& p : rows) {
        if (p.t < reached) {
            ASSERT_LT(std::fabs(p.y), 120.0) << "at " << p.t << " s";
        }
    }
    EXPECT_NE(out.find("kicks"), std::string::npos);
    EXPECT_EQ(out.find(" 0 kicks"), std::string::npos) << "close to the ball it kicks: " << out;
    // A kick: a fore leg swings far forward, several times faster than a
    // step of the walk (8 degrees in 64 ms, some 125 degrees a second).
    double fastest = 0.0, farthest = 0.0;
    ForeLegSwing(&fastest, &farthest);
    EXPECT_GT(farthest, 45.0);
    EXPECT_GT(fastest, 600.0);
}

TEST_F(TeamTest, ChaserTurnsToABallOnEitherSideAndWalksToIt) {
    for (double side : {1.0, -1.0}) {
        std::vector<Pose> rows =
            Run("Chaser", "ball orange 300 " + std::to_string(600 * side) + "\nrobot red 0 0 0\n",
                30.0);
        ASSERT_GT(rows.size(), 3000u);
        // It faces the ball (atan2(600, 300) is 63 degrees) within 9 s...
        const Pose* at9 = nullptr;
        for (const Pose& p : rows)
            if (p.t <= 9.0) at9 = &p;
        ASSERT_NE(at9, nullptr);
        EXPECT_GT(at9->heading_deg * side, 35.0) << "side " << side;
        // ...and gets there.
        double reached = TimeWithin(rows, 300, 600 * side, 250);
        EXPECT_GT(reached, 0.0) << "side " << side;
        EXPECT_LT(reached, 25.0) << "side " << side;
    }
}

// No ball, but red robots in front of the yellow goal (their blurred seam
// with it is orange), a blue robot and the beacons as it turns: the colour
// table and the blob's shape take none of them for the ball, and the Chaser
// keeps turning to search.
TEST_F(TeamTest, ChaserTakesNothingElseForTheBall) {
    std::vector<Pose> rows = Run("Chaser",
                                 "robot red 1500 0 0\nrobot red 1800 250 180\n"
                                 "robot red 1850 -300 150\nrobot blue 1200 -500 90\n",
                                 20.0);
    ASSERT_GT(rows.size(), 2000u);
    EXPECT_EQ(out.find("Chaser: ball found"), std::string::npos) << out;
    double lo = 1e9, hi = -1e9;
    for (const Pose& p : rows) {
        lo = std::fmin(lo, p.heading_deg);
        hi = std::fmax(hi, p.heading_deg);
    }
    EXPECT_GT(hi - lo, 90.0);
}

TEST_F(TeamTest, GoalieFacesABallAtItsSideAndStaysInItsGoal) {
    for (double side : {1.0, -1.0}) {
        std::vector<Pose> rows = Run(
            "Goalie", "ball orange -1300 " + std::to_string(400 * side) + "\nrobot red -1900 0 0\n",
            15.0);
        ASSERT_GT(rows.size(), 1500u);
        EXPECT_NE(out.find("Goalie: ball found"), std::string::npos) << out;
        // The ball at atan2(400, 600), 34 degrees: body and head together face it.
        const Pose& end = rows.back();
        double looks = end.heading_deg + FinalPan();
        EXPECT_GT(looks * side, 20.0) << "side " << side;
        EXPECT_LT(looks * side, 50.0) << "side " << side;
        EXPECT_GT(end.heading_deg * side, 10.0) << "side " << side;
        for (const Pose& p : rows)
            ASSERT_LT(std::hypot(p.x + 1900, p.y), 100.0) << "at " << p.t << " s";
    }
}

// A ball 250 mm in front of the Goalie: it walks out, kicks, and goes no
// further than its few steps out of the goal (the ball stays put on the
// embedded field, so it goes on kicking at it).
TEST_F(TeamTest, GoalieKicksAtACloseBallAndKeepsNearItsGoal) {
    std::vector<Pose> rows = Run("Goalie", "ball orange -1650 0\nrobot red -1900 0 0\n", 20.0);
    ASSERT_GT(rows.size(), 2000u);
    EXPECT_EQ(out.find(" 0 kicks"), std::string::npos) << out;
    double farthest = 0.0;
    for (const Pose& p : rows) farthest = std::fmax(farthest, std::hypot(p.x + 1900, p.y));
    EXPECT_GT(farthest, 100.0);
    EXPECT_LT(farthest, 320.0);
}

}  // namespace
