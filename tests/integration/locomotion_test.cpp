// Boots the gait samples with aibo-robot and checks where their legs carry
// the body, through the whole stack (effector, servos, leg kinematics,
// stance, body pose): Crawl walks as far as its stride geometry predicts,
// Turn turns on the spot by the angle its geometry predicts, legs that
// wave with the body held up (--lifted) move nothing, and Poses' lying down
// lowers the camera (sitting lowers the rear), and a fall is told to the
// user once, with its time. The predictions come
// from the gaits' own key poses (CrawlGait.h, TurnGait.h) through the leg
// forward kinematics, not from typed-in figures.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <regex>
#include <sstream>
#include <vector>

#include "CrawlGait.h"
#include "PosesScript.h"
#include "TurnGait.h"
#include "body/ers210_geometry.h"
#include "body/stance.h"
#include "robot_run.h"

namespace aibo_test {
namespace {

using openr::body::Ers210;
using openr::body::Leg;
using openr::body::LegForward;
using openr::body::Vec3;

constexpr double PI = 3.14159265358979323846;

Vec3 Paw(int leg, const double* joints) {
    return LegForward(Ers210(), static_cast<Leg>(leg), joints[leg * 3], joints[leg * 3 + 1],
                      joints[leg * 3 + 2]);
}

// A leg stands in a frame when its knee is at the gait's stance angle.
bool Stands(const FourBeatGait& gait, int leg, const double* joints) {
    return std::fabs(joints[leg * 3 + 2] - gait.stanceKneeDeg * PI / 180.0) < 1e-9;
}

// What one cycle's stance phases predict, frame by frame over the gait's
// own targets: each leg's paw travel in the body frame while it stands
// (backward, in mm, and clockwise about the body origin, in radians: the
// body moves by the opposite), averaged over the four legs.
struct Prediction {
    double stride_mm = 0.0;
    double turn_rad = 0.0;
};

Prediction Predict(const FourBeatGait& gait) {
    Prediction p;
    double before[GAIT_JOINTS];
    double after[GAIT_JOINTS];
    GaitTargets(gait, gait.startFrames, before);
    for (int f = 1; f <= GaitCycleFrames(gait); ++f) {
        GaitTargets(gait, gait.startFrames + f, after);
        for (int leg = 0; leg < GAIT_LEGS; ++leg) {
            if (!Stands(gait, leg, before) || !Stands(gait, leg, after)) continue;
            const Vec3 a = Paw(leg, before);
            const Vec3 b = Paw(leg, after);
            p.stride_mm += (a.x - b.x) / GAIT_LEGS;
            double swept = std::atan2(b.y, b.x) - std::atan2(a.y, a.x);
            p.turn_rad -= std::remainder(swept, 2 * PI) / GAIT_LEGS;
        }
        std::copy(after, after + GAIT_JOINTS, before);
    }
    return p;
}

struct Sample {
    double x = 0.0;
    double y = 0.0;
    double heading_deg = 0.0;
    double height_mm = 0.0;
    double pitch_deg = 0.0;
    double roll_deg = 0.0;
    bool falls = false;
    double camera_z = 0.0;
};

// The rows of a body trace (--trace body=FILE): time, x, y, heading, height, pitch, roll,
// contacts, falls, camera z; one per 8 ms frame.
std::vector<Sample> ReadBodyTrace(const std::filesystem::path& csv) {
    std::vector<Sample> rows;
    std::istringstream in(Slurp(csv));
    std::regex row(
        R"([\d.]+,(-?[\d.]+),(-?[\d.]+),(-?[\d.]+),(-?[\d.]+),(-?[\d.]+),(-?[\d.]+),\d{4},(\d),(-?[\d.]+))");
    for (std::string line; std::getline(in, line);) {
        std::smatch m;
        if (!std::regex_match(line, m, row)) continue;
        rows.push_back({std::stod(m[1]), std::stod(m[2]), std::stod(m[3]), std::stod(m[4]),
                        std::stod(m[5]), std::stod(m[6]), m[7] == "1", std::stod(m[8])});
    }
    return rows;
}

class LocomotionTest : public ::testing::Test {
protected:
    void SetUp() override { scratch = ScratchDir("locomotion"); }
    void TearDown() override { std::filesystem::remove_all(scratch); }

    // Runs a sample with the body traced; one row per 8 ms frame.
    std::vector<Sample> Run(const std::string& robot, double seconds,
                            const std::string& extra = "") {
        auto csv = scratch / "body.csv";
        RunResult r = RunRobot(BuiltTree(robot),
                               "--duration " + std::to_string(seconds) + " --trace body='" +
                                   csv.string() + "' " + extra,
                               scratch);
        EXPECT_EQ(r.exit_code, 0) << r.err;
        return ReadBodyTrace(csv);
    }

    std::filesystem::path scratch;
};

constexpr int CYCLES = 6;

TEST_F(LocomotionTest, CrawlWalksAsFarAsItsStridePredicts) {
    const Prediction p = Predict(CRAWL_GAIT);
    ASSERT_GT(p.stride_mm, 50.0);  // a J1 sweep of 32 deg on 135 mm legs
    const int cycle = GaitCycleFrames(CRAWL_GAIT);
    // Measured from the end of the first cycle, when the servos have
    // caught up with the ease-in.
    const int from = CRAWL_GAIT.startFrames + cycle;
    const int to = from + CYCLES * cycle;
    std::vector<Sample> rows = Run("Crawl", (to + 16) * 0.008);
    ASSERT_GT(static_cast<int>(rows.size()), to);
    const double walked = rows[to].x - rows[from].x;
    EXPECT_NEAR(walked, CYCLES * p.stride_mm, 0.1 * CYCLES * p.stride_mm);
    EXPECT_LT(std::fabs(rows[to].y - rows[from].y), 0.1 * walked);
    EXPECT_LT(std::fabs(rows[to].heading_deg - rows[from].heading_deg), 5.0);
    for (size_t i = 0; i < rows.size(); ++i) ASSERT_FALSE(rows[i].falls) << "frame " << i;
    // No jumps where the paws that carry it change: the body rocks onto the
    // next paws over frames (at most MAX_SNAP_RAD each), and moves by no
    // more than a few mm in any frame (the paws' own rest alone tilted it by
    // up to 8 deg and moved it 20 mm in single frames).
    for (size_t i = 1; i < rows.size(); ++i) {
        const double tilt = std::hypot(rows[i].pitch_deg - rows[i - 1].pitch_deg,
                                       rows[i].roll_deg - rows[i - 1].roll_deg);
        EXPECT_LT(tilt, openr::body::MAX_SNAP_RAD * 180.0 / PI + 0.05) << "frame " << i;
        EXPECT_LT(std::hypot(rows[i].x - rows[i - 1].x, rows[i].y - rows[i - 1].y), 8.0)
            << "frame " << i;
    }
}

TEST_F(LocomotionTest, TurnTurnsOnTheSpotByWhatItsGeometryPredicts) {
    const Prediction p = Predict(TURN_GAIT);
    ASSERT_GT(p.turn_rad, 0.1);  // counter-clockwise, some 15-20 deg a cycle
    const int cycle = GaitCycleFrames(TURN_GAIT);
    const int from = TURN_GAIT.startFrames + cycle;
    const int to = from + CYCLES * cycle;
    std::vector<Sample> rows = Run("Turn", (to + 16) * 0.008);
    ASSERT_GT(static_cast<int>(rows.size()), to);
    const double turned = (rows[to].heading_deg - rows[from].heading_deg) * PI / 180.0;
    // Within 15 %: the paws push along their circles only as straight lines
    // of J1 and J2 allow, and they do not all sit on one circle.
    EXPECT_NEAR(turned, CYCLES * p.turn_rad, 0.15 * CYCLES * p.turn_rad);
    // On the spot: the body origin stays within a paw's stance travel of
    // where it stood while it turns by more than a right angle.
    double farthest = 0.0;
    for (int i = from; i <= to; ++i)
        farthest =
            std::max(farthest, std::hypot(rows[i].x - rows[from].x, rows[i].y - rows[from].y));
    EXPECT_LT(farthest, 60.0);
    for (size_t i = 0; i < rows.size(); ++i) ASSERT_FALSE(rows[i].falls) << "frame " << i;
}

TEST_F(LocomotionTest, LegsWavingWithTheBodyHeldUpMoveNothing) {
    // Crawl's legs go through their whole walk, but no paw is on the ground.
    std::vector<Sample> rows = Run("Crawl", 5.0, "--lifted");
    ASSERT_GT(rows.size(), 500u);
    for (const Sample& s : rows) {
        EXPECT_EQ(s.x, 0.0);
        EXPECT_EQ(s.y, 0.0);
        EXPECT_EQ(s.heading_deg, 0.0);
    }
}

TEST_F(LocomotionTest, TheBodyStartsWhereToldAndWalksFromThere) {
    std::vector<Sample> rows = Run("Crawl", 4.0, "--start -500,200,90");
    ASSERT_GT(rows.size(), 400u);
    EXPECT_EQ(rows[0].x, -500.0);
    EXPECT_EQ(rows[0].y, 200.0);
    EXPECT_EQ(rows[0].heading_deg, 90.0);
    // Facing +y, the walk goes up the field.
    EXPECT_GT(rows.back().y, rows[0].y + 50.0);
    EXPECT_LT(std::fabs(rows.back().x - rows[0].x), 30.0);
}

TEST_F(LocomotionTest, SlipIsSeeded) {
    // --slip perturbs every frame's move: one seed gives one walk, bit for
    // bit, another seed another, and no slip walks as the contacts say.
    auto last = [&](const std::string& extra) {
        std::vector<Sample> rows = Run("Crawl", 3.0, extra);
        EXPECT_GT(rows.size(), 300u);
        return rows.empty() ? Sample{} : rows.back();
    };
    const Sample exact = last("");
    const Sample a = last("--slip 0.1 --slip-seed 1");
    const Sample b = last("--slip 0.1 --slip-seed 1");
    const Sample c = last("--slip 0.1 --slip-seed 2");
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
    EXPECT_EQ(a.heading_deg, b.heading_deg);
    EXPECT_NE(a.x, c.x);
    EXPECT_NE(a.x, exact.x);
    EXPECT_NEAR(a.x, exact.x, 0.3 * std::fabs(exact.x) + 5.0);
    RunResult r = RunRobot(BuiltTree("Crawl"), "--duration 1 --slip 2", scratch);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("--slip: expected a fraction from 0 to 1: 2"), std::string::npos) << r.err;
}

TEST_F(LocomotionTest, AStartOffTheFieldOrMisspeltIsRefused) {
    RunResult r = RunRobot(BuiltTree("Crawl"), "--duration 1 --start 3000,0,0", scratch);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("--start: 3000,0,0 is outside the field's walls"), std::string::npos)
        << r.err;
    // On the goal post at the corner of the +x goal's mouth: the world's
    // referee would not put it there either.
    r = RunRobot(BuiltTree("Crawl"), "--duration 1 --start 2000,300,0", scratch);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(
        r.err.find("--start 2000,300,0: at 2000, 300 mm the body overlaps a wall or a goal post"),
        std::string::npos)
        << r.err;
    r = RunRobot(BuiltTree("Crawl"), "--duration 1 --start 10,20", scratch);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("--start: expected X,Y,DEG (mm, mm, degrees): 10,20"), std::string::npos)
        << r.err;
}

TEST_F(LocomotionTest, EachFallIsToldOnceWithItsTime) {
    // Tumble swings its right legs up over its side (the body falls over to
    // the right), down again (the right paws push it back up) and up again.
    auto csv = scratch / "body.csv";
    RunResult r = RunRobot(std::filesystem::path(AIBO_BINARY_DIR) / "tests/integration/Tumble/MS",
                           "--duration 7 --trace body='" + csv.string() + "'", scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::regex told(
        R"(aibo-robot: the robot falls over at (\d+\.\d+) s: its centre of mass left its support)");
    std::vector<double> times;
    for (std::sregex_iterator i(r.err.begin(), r.err.end(), told), end; i != end; ++i)
        times.push_back(std::stod((*i)[1]));
    // Down once on the way to 2 s and once on the way to 6 s.
    ASSERT_EQ(times.size(), 2u) << r.err;
    EXPECT_GT(times[0], 1.0);
    EXPECT_LT(times[0], 2.5);
    EXPECT_GT(times[1], 5.0);
    EXPECT_LT(times[1], 6.5);
    // SensorPrint rides along: the accelerometers read the floor's push along
    // the body's left (right side down) while it lies, and straight up when
    // it stands. Its lines: "t N s" then "accel [m/s^2] front F right R up U".
    std::regex accel(
        R"(SensorPrint: t (\d+) s\n(?:.*\n)*?SensorPrint: accel \[m/s\^2\] front (-?[\d.]+) right (-?[\d.]+) up (-?[\d.]+))");
    std::map<int, std::array<double, 3>> read;
    for (std::sregex_iterator i(r.out.begin(), r.out.end(), accel), end; i != end; ++i)
        read[std::stoi((*i)[1])] = {std::stod((*i)[2]), std::stod((*i)[3]), std::stod((*i)[4])};
    ASSERT_TRUE(read.count(3) && read.count(5)) << r.out;
    const double g = 9.80665;
    EXPECT_LT(read[3][1], -g * std::sin(40 * PI / 180));  // lying on the right side
    EXPECT_LT(read[3][2], g * std::cos(40 * PI / 180));
    EXPECT_NEAR(read[5][2], g, 0.2);  // back on four paws
    EXPECT_NEAR(read[5][1], 0.0, 0.5);
    // The body trace agrees: rolled right side down while it lies, and the
    // roll takes a while (it tips over as a pendulum, not in one frame).
    const std::vector<Sample> rows = ReadBodyTrace(csv);
    ASSERT_GT(rows.size(), 700u);
    EXPECT_GT(rows[375].roll_deg, 40.0);
    EXPECT_TRUE(rows[375].falls);
    EXPECT_NEAR(rows[600].roll_deg, 0.0, 3.0);
    EXPECT_FALSE(rows[600].falls);
    int rolling = 0;  // frames between level and lying
    for (int i = 125; i < 375; ++i)
        rolling += rows[i].roll_deg > 5.0 && rows[i].roll_deg < 40.0 ? 1 : 0;
    EXPECT_GE(rolling, 5);
}

TEST_F(LocomotionTest, LyingFlatRestsOnTheChest) {
    // Poses lies down with Sony's MovingLegs sleeping angles (the folded
    // hind legs hold the belly just clear of the floor), then stretches its
    // legs out level: the legs rise above the belly and the trunk comes down
    // on the floor at the belly's depth below the body origin (the trunk box
    // of ers210_geometry.cpp, from the Model Information's side view). It
    // never falls, and folding its legs from sitting does not slide it.
    std::vector<Sample> rows = Run("Poses", (POSES_FLAT_FRAME + 16) * 0.008);
    ASSERT_GT(static_cast<int>(rows.size()), POSES_FLAT_FRAME);
    const double belly = -Ers210().shape.trunk_bottom;
    const Sample& lying = rows[POSES_LYING_FRAME];
    EXPECT_GE(lying.height_mm, belly);
    EXPECT_LT(lying.height_mm, belly + 10.0);
    const Sample& flat = rows[POSES_FLAT_FRAME];
    EXPECT_NEAR(flat.height_mm, belly, 0.5);
    EXPECT_NEAR(flat.pitch_deg, 0.0, 0.5);
    EXPECT_NEAR(flat.roll_deg, 0.0, 0.5);
    const Sample& sitting = rows[POSES_SITTING_FRAME];
    EXPECT_LT(std::hypot(lying.x - sitting.x, lying.y - sitting.y), 30.0);
    EXPECT_LT(std::fabs(lying.heading_deg - sitting.heading_deg), 2.0);
    for (size_t i = 0; i < rows.size(); ++i) ASSERT_FALSE(rows[i].falls) << "frame " << i;
}

TEST_F(LocomotionTest, CrawlStopsAtTheEmbeddedFieldsWall) {
    // Started 450 mm from the +x end wall (the field file's walls stand
    // wall_margin outside the 2100 mm line), beside the goal and facing the
    // wall, Crawl walks up to it and no further: the world's rule stops its
    // 289 mm rectangle there.
    const double wall = 2100.0 + 200.0;
    std::vector<Sample> rows = Run("Crawl", 14.0, "--start 1850,800,0");
    ASSERT_GT(rows.size(), 1000u);
    double farthest = 0.0;
    for (const Sample& s : rows) farthest = std::max(farthest, s.x);
    EXPECT_LE(farthest, wall - 289.0 / 2.0);
    EXPECT_GT(farthest, wall - 289.0 / 2.0 - 40.0);
    EXPECT_GT(rows.back().x, wall - 289.0 / 2.0 - 40.0);
    // Straight in front of the goal it walks on into the goal box, to the
    // goal's back 300 mm behind the line.
    rows = Run("Crawl", 14.0, "--start 1850,0,0");
    ASSERT_GT(rows.size(), 1000u);
    farthest = 0.0;
    for (const Sample& s : rows) farthest = std::max(farthest, s.x);
    EXPECT_LE(farthest, 2100.0 + 300.0 - 289.0 / 2.0);
    EXPECT_GT(farthest, wall - 289.0 / 2.0 + 40.0);
}

TEST_F(LocomotionTest, LyingDownLowersTheCameraAndSittingTheRear) {
    std::vector<Sample> rows = Run("Poses", (POSES_LYING_FRAME + 16) * 0.008);
    ASSERT_GT(static_cast<int>(rows.size()), POSES_LYING_FRAME);
    const Sample& standing = rows[POSES_STANDING_FRAME];
    const Sample& sitting = rows[POSES_SITTING_FRAME];
    const Sample& lying = rows[POSES_LYING_FRAME];
    // Standing: the camera at the body's 148 mm plus the head's 98.
    EXPECT_NEAR(standing.camera_z, 148.0 + 98.0, 10.0);
    EXPECT_NEAR(standing.pitch_deg, 0.0, 3.0);
    // Sitting: the rear down, the nose up.
    EXPECT_GT(sitting.pitch_deg, 5.0);
    // Lying: the camera well down.
    EXPECT_LT(lying.camera_z, standing.camera_z - 50.0);
    for (const Sample& s : {standing, sitting, lying}) EXPECT_FALSE(s.falls);
}

}  // namespace
}  // namespace aibo_test
