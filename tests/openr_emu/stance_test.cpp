// Tests how the legs carry the body (body/stance): the rest pose on flat
// ground for standing, one leg lifted and Sony's sleeping pose, the falling
// case, the paws' load shares, the body motion implied by planted paws
// (a lightly loaded paw slides, a symmetric spread cancels), seeded slip
// noise, and scripted crawl gaits that walk straight and turn.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "body/ers210_geometry.h"
#include "body/stance.h"

namespace {

using openr::body::ContactDisplacement;
using openr::body::Ers210;
using openr::body::Leg;
using openr::body::LegForward;
using openr::body::Stance;
using openr::body::StanceOnFlatGround;
using openr::body::Step2D;
using openr::body::Vec3;

constexpr double PI = 3.14159265358979323846;
constexpr double DEG = PI / 180.0;
constexpr Leg LEGS[4] = {Leg::LEFT_FORE, Leg::LEFT_HIND, Leg::RIGHT_FORE, Leg::RIGHT_HIND};
constexpr int LF = 0;
constexpr int LH = 1;
constexpr int RF = 2;
constexpr int RH = 3;

struct Pose {
    double joints[4][3] = {};  // J1, J2, J3 per leg, radians, in Leg order
};

struct Paws {
    Vec3 at[4];
};

Paws PawsOf(const Pose& pose) {
    Paws paws;
    for (int i = 0; i < 4; ++i)
        paws.at[i] =
            LegForward(Ers210(), LEGS[i], pose.joints[i][0], pose.joints[i][1], pose.joints[i][2]);
    return paws;
}

Stance StanceOf(const Pose& pose) { return StanceOnFlatGround(Ers210(), PawsOf(pose).at); }

int Contacts(const Stance& stance) {
    int count = 0;
    for (bool c : stance.contact) count += c ? 1 : 0;
    return count;
}

TEST(StanceTest, AllJointsZeroStandsOnFourPaws) {
    const Stance stance = StanceOf(Pose{});
    EXPECT_EQ(Contacts(stance), 4);
    EXPECT_FALSE(stance.falls);
    // Fore paws at (68.970, -134.740), hind at (-60.470, -135.780) in x-z:
    // the hind legs are 1.04 mm longer, so the ground rises towards the nose
    // over 129.44 mm and the body is pitched nose-down by atan(1.04/129.44).
    // The height is the origin's distance to that line plus the paw radius:
    // (68.970 * 1.04 + 134.740 * 129.44) / hypot(129.44, 1.04) + 13.
    EXPECT_NEAR(stance.pitch_rad, -std::atan2(1.04, 129.44), 1e-5);
    EXPECT_NEAR(stance.roll_rad, 0.0, 1e-9);
    EXPECT_NEAR(stance.height_mm, 148.2898, 1e-3);
    // Between the fore legs' 147.74 and the hind legs' 148.78 mm.
    EXPECT_GT(stance.height_mm, 147.74);
    EXPECT_LT(stance.height_mm, 148.78);
}

TEST(StanceTest, OneLegLiftedStandsOnThree) {
    Pose pose;
    pose.joints[LF][0] = 60 * DEG;
    const Stance stance = StanceOf(pose);
    EXPECT_EQ(Contacts(stance), 3);
    EXPECT_FALSE(stance.contact[LF]);
    // The centre of mass (the body origin) lies about 3 mm inside the
    // diagonal from the right fore to the left hind paw, so it stands.
    EXPECT_FALSE(stance.falls);
    // The other three paws did not move: the same plane as standing.
    const Stance standing = StanceOf(Pose{});
    EXPECT_NEAR(stance.height_mm, standing.height_mm, 1e-9);
    EXPECT_NEAR(stance.pitch_rad, standing.pitch_rad, 1e-9);
}

// Sony's MovingLegs SLEEPING_ANGLE: fore J1 60, J2 0, J3 30; hind J1 -117, J2 0, J3 147
// (degrees).
Pose Sleeping() {
    Pose pose;
    for (int i : {LF, RF}) {
        pose.joints[i][0] = 60 * DEG;
        pose.joints[i][2] = 30 * DEG;
    }
    for (int i : {LH, RH}) {
        pose.joints[i][0] = -117 * DEG;
        pose.joints[i][2] = 147 * DEG;
    }
    return pose;
}

TEST(StanceTest, SleepingPoseIsLowerThanStanding) {
    Pose pose = Sleeping();
    const Stance sleeping = StanceOf(pose);
    const Stance standing = StanceOf(Pose{});
    EXPECT_LT(sleeping.height_mm, standing.height_mm - 30.0);
    EXPECT_GT(sleeping.height_mm, 0.0);
    // Left-right symmetric legs give a symmetric pose.
    EXPECT_NEAR(sleeping.roll_rad, 0.0, 1e-9);
    EXPECT_EQ(sleeping.contact[LF], sleeping.contact[RF]);
    EXPECT_EQ(sleeping.contact[LH], sleeping.contact[RH]);
}

TEST(StanceTest, TiltedLegsTiltTheBody) {
    // Right legs bent at the knee: the right side sinks and roll goes
    // positive (left side up). The knees bend fore and hind paws by
    // different amounts, so one paw may hang clear.
    Pose pose;
    pose.joints[RF][2] = 40 * DEG;
    pose.joints[RH][2] = 40 * DEG;
    const Stance stance = StanceOf(pose);
    EXPECT_GT(stance.roll_rad, 0.02);
    EXPECT_GE(Contacts(stance), 3);
    // Forward legs lower the nose: fore knees bent, pitch goes negative.
    Pose nose_down;
    nose_down.joints[LF][2] = 40 * DEG;
    nose_down.joints[RF][2] = 40 * DEG;
    EXPECT_LT(StanceOf(nose_down).pitch_rad, StanceOf(Pose{}).pitch_rad - 0.02);
}

TEST(StanceTest, CentreOfMassOutsideThePawsFalls) {
    // All four legs swung far backward: every paw is behind the body origin.
    Pose pose;
    for (int i : {LF, RF}) pose.joints[i][0] = -80 * DEG;
    for (int i : {LH, RH}) pose.joints[i][0] = 60 * DEG;
    const Paws paws = PawsOf(pose);
    for (const Vec3& p : paws.at) ASSERT_LT(p.x, 0.0);
    const Stance stance = StanceOnFlatGround(Ers210(), paws.at);
    EXPECT_TRUE(stance.falls);
    EXPECT_GE(Contacts(stance), 3);
    // A centre of mass moved back over the paws holds it up.
    const Stance held = StanceOnFlatGround(Ers210(), paws.at, Vec3{-80.0, 0.0, 0.0});
    EXPECT_FALSE(held.falls);
}

TEST(StanceTest, CollinearPawsBalanceOnAnEdge) {
    // Paws in one line under the body origin, along x: no three span a
    // plane, so the body balances on the line with the origin straight above.
    const Vec3 paws[4] = {{60, 0, -100}, {-60, 0, -100}, {20, 0, -100}, {-20, 0, -100}};
    const Stance stance = StanceOnFlatGround(Ers210(), paws);
    EXPECT_FALSE(stance.falls);
    EXPECT_EQ(Contacts(stance), 4);
    EXPECT_NEAR(stance.height_mm, 100.0 + Ers210().paw_radius, 1e-9);
    EXPECT_NEAR(stance.roll_rad, 0.0, 1e-9);
}

// --- Contact displacement ----------------------------------------------

constexpr bool ALL[4] = {true, true, true, true};
constexpr bool NONE[4] = {false, false, false, false};

TEST(ContactDisplacementTest, PawsMovingBackMoveTheBodyForward) {
    const Paws before = PawsOf(Pose{});
    Paws after = before;
    for (Vec3& p : after.at) p.x -= 10.0;
    const Step2D step = ContactDisplacement(before.at, after.at, ALL, ALL);
    EXPECT_NEAR(step.dx_mm, 10.0, 1e-9);
    EXPECT_NEAR(step.dy_mm, 0.0, 1e-9);
    EXPECT_NEAR(step.dtheta_rad, 0.0, 1e-12);
}

TEST(ContactDisplacementTest, RecoversAKnownBodyMotion) {
    // The body turns by 0.1 rad and moves (12, -5) in its own frame; a fixed
    // world point w appears at R(-0.1) (w - t) afterwards.
    const Paws before = PawsOf(Pose{});
    const double a = 0.1;
    const double tx = 12.0;
    const double ty = -5.0;
    Paws after = before;
    for (Vec3& p : after.at) {
        const double x = p.x - tx;
        const double y = p.y - ty;
        p.x = std::cos(a) * x + std::sin(a) * y;
        p.y = -std::sin(a) * x + std::cos(a) * y;
    }
    const Step2D step = ContactDisplacement(before.at, after.at, ALL, ALL);
    EXPECT_NEAR(step.dx_mm, tx, 1e-9);
    EXPECT_NEAR(step.dy_mm, ty, 1e-9);
    EXPECT_NEAR(step.dtheta_rad, a, 1e-12);
}

TEST(ContactDisplacementTest, OnePawGivesTranslationOnly) {
    const Paws before = PawsOf(Pose{});
    Paws after = before;
    after.at[LH].x += 3.0;
    after.at[LH].y -= 4.0;
    const bool only[4] = {false, true, false, false};
    const Step2D step = ContactDisplacement(before.at, after.at, only, only);
    EXPECT_NEAR(step.dx_mm, -3.0, 1e-12);
    EXPECT_NEAR(step.dy_mm, 4.0, 1e-12);
    EXPECT_EQ(step.dtheta_rad, 0.0);
}

TEST(ContactDisplacementTest, WavingLegsInTheAirDoNotMoveTheBody) {
    // The legs wave, but no paw touches the ground in both frames.
    Pose waving;
    for (auto& leg : waving.joints) leg[0] = 30 * DEG;
    const Paws before = PawsOf(Pose{});
    const Paws after = PawsOf(waving);
    Step2D step = ContactDisplacement(before.at, after.at, NONE, NONE);
    EXPECT_EQ(step.dx_mm, 0.0);
    EXPECT_EQ(step.dy_mm, 0.0);
    EXPECT_EQ(step.dtheta_rad, 0.0);
    // A paw touching in only one of the frames does not count either.
    const bool first_only[4] = {true, false, true, false};
    const bool second_only[4] = {false, true, false, true};
    step = ContactDisplacement(before.at, after.at, first_only, second_only);
    EXPECT_EQ(step.dx_mm, 0.0);
    EXPECT_EQ(step.dtheta_rad, 0.0);
}

TEST(LoadTest, SharesSumToOneAndBalanceTheCentreOfMass) {
    // Four paws, three paws (one lifted): the shares sum to 1, a paw out of
    // contact bears none, and the centre of pressure is the centre of mass.
    Pose lifted;
    lifted.joints[LF][2] = 70 * DEG;
    for (const Pose& pose : {Pose{}, lifted}) {
        const Paws paws = PawsOf(pose);
        const Stance stance = StanceOnFlatGround(Ers210(), paws.at);
        double total = 0.0;
        Vec3 moment;  // the loaded paws' sum: it points along the ground's normal
        for (int i = 0; i < 4; ++i) {
            if (!stance.contact[i]) {
                EXPECT_EQ(stance.load[i], 0.0) << i;
            }
            EXPECT_GE(stance.load[i], 0.0) << i;
            total += stance.load[i];
            moment.x += stance.load[i] * paws.at[i].x;
            moment.y += stance.load[i] * paws.at[i].y;
            moment.z += stance.load[i] * paws.at[i].z;
        }
        EXPECT_NEAR(total, 1.0, 1e-9);
        // The centre of pressure lies on the normal through the centre of
        // mass: the loaded sum has no part across the normal.
        const Vec3& n = stance.up;
        EXPECT_NEAR(moment.y * n.z - moment.z * n.y, 0.0, 1e-6);
        EXPECT_NEAR(moment.z * n.x - moment.x * n.z, 0.0, 1e-6);
    }
    // Three paws: the lone paw on its side bears half (the centre of mass
    // lies midway between the sides).
    const Stance three = StanceOf(lifted);
    EXPECT_EQ(three.load[LF], 0.0);
    EXPECT_NEAR(three.load[LH], 0.5, 1e-6);
}

TEST(LoadTest, APawJustTouchingBearsLittle) {
    // Within the contact tolerance but 0.9 mm above the others, a paw bears
    // not much more than half of what it bears flush with them.
    Paws paws = PawsOf(Pose{});
    const double flush = StanceOnFlatGround(Ers210(), paws.at).load[LF];
    paws.at[LF].z += 0.9;
    const Stance stance = StanceOnFlatGround(Ers210(), paws.at);
    ASSERT_TRUE(stance.contact[LF]);
    EXPECT_GT(stance.load[LF], 0.0);
    EXPECT_LT(stance.load[LF], 0.6 * flush);
}

TEST(ContactDisplacementTest, ABrushingPawSlidesUnderTheLoadedOnes) {
    // A paw being lifted still touches (0.9 mm up) while its knee moves it
    // 10 mm forward; the three loaded paws hold the body.
    Paws before = PawsOf(Pose{});
    before.at[LF].z += 0.9;
    Paws after = before;
    after.at[LF].x += 10.0;
    const Stance sb = StanceOnFlatGround(Ers210(), before.at);
    const Stance sa = StanceOnFlatGround(Ers210(), after.at);
    const Step2D step = ContactDisplacement(before.at, after.at, sb, sa);
    // Counting it as an equal partner drags the body back by a quarter of
    // the paw's motion; weighed by its load, by well under that.
    const Step2D equal = ContactDisplacement(before.at, after.at, ALL, ALL);
    EXPECT_NEAR(equal.dx_mm, -2.5, 0.01);
    EXPECT_LT(step.dx_mm, 0.0);
    EXPECT_LT(std::fabs(step.dx_mm), 0.6 * std::fabs(equal.dx_mm));
}

TEST(ContactDisplacementTest, FourPawsSpreadingSymmetricallyLeaveTheBodyPut) {
    // Sony's "broadbase" move: all four paws slide apart. Spread about the
    // centre of mass (here the body origin), the load-weighted paws'
    // centroid is the centre of pressure, which the weight keeps over the
    // centre of mass: no net motion, no turn.
    Paws before = PawsOf(Pose{});
    for (Vec3& p : before.at) p.z = -135.0;  // level, so the spread is about it
    Paws after = before;
    for (Vec3& p : after.at) {
        p.x *= 1.2;
        p.y *= 1.2;
    }
    const Stance sb = StanceOnFlatGround(Ers210(), before.at);
    const Stance sa = StanceOnFlatGround(Ers210(), after.at);
    const Step2D step = ContactDisplacement(before.at, after.at, sb, sa);
    EXPECT_LT(std::fabs(step.dx_mm), 0.1);
    EXPECT_LT(std::fabs(step.dy_mm), 0.1);
    EXPECT_LT(std::fabs(step.dtheta_rad), 1e-6);
    // The equal-weight fit moves the body by the spread of the paws' plain
    // centroid, which lies ahead of the centre of mass (fore paws 69 mm
    // forward, hind 60.5 mm back).
    const Step2D equal = ContactDisplacement(before.at, after.at, ALL, ALL);
    EXPECT_GT(std::fabs(equal.dx_mm), 0.5);
}

TEST(ContactDisplacementTest, TiltingOverPlantedPawsMovesTheBodyOverThem) {
    // The paws hold still in the body frame, but the ground under them
    // tilts (the body pitches nose-down by 5 deg about its origin): the
    // paws' places along the ground change, and the body moves over them.
    Paws paws = PawsOf(Pose{});
    for (Vec3& p : paws.at) p.z = -135.0;
    Stance level = StanceOnFlatGround(Ers210(), paws.at);
    Stance pitched = level;
    const double p = -5 * DEG;
    pitched.up = Vec3{std::sin(p), 0.0, std::cos(p)};
    const Step2D step = ContactDisplacement(paws.at, paws.at, level, pitched);
    // Each paw's along-ground coordinate is x cos p - z sin p after the
    // tilt; the body moves by minus the loaded mean of that change.
    double expected = 0.0;
    for (int i = 0; i < 4; ++i)
        expected -= level.load[i] *
                    (paws.at[i].x * std::cos(p) - paws.at[i].z * std::sin(p) - paws.at[i].x);
    EXPECT_NEAR(step.dx_mm, expected, 1e-6);
    EXPECT_GT(std::fabs(step.dx_mm), 5.0);  // ~ 148 mm x sin 5 deg
}

TEST(SlipNoiseTest, SeededAndProportionalToTheStep) {
    const Step2D step{10.0, 2.0, 0.05};
    std::mt19937 a(42);
    std::mt19937 b(42);
    const Step2D na = openr::body::AddSlipNoise(step, 0.1, a);
    const Step2D nb = openr::body::AddSlipNoise(step, 0.1, b);
    EXPECT_EQ(na.dx_mm, nb.dx_mm);
    EXPECT_EQ(na.dy_mm, nb.dy_mm);
    EXPECT_EQ(na.dtheta_rad, nb.dtheta_rad);
    EXPECT_NE(na.dx_mm, step.dx_mm);
    // Standing still does not drift, and sigma 0 is no noise.
    const Step2D still = openr::body::AddSlipNoise(Step2D{}, 0.1, a);
    EXPECT_EQ(still.dx_mm, 0.0);
    EXPECT_EQ(still.dtheta_rad, 0.0);
    const Step2D exact = openr::body::AddSlipNoise(step, 0.0, a);
    EXPECT_EQ(exact.dx_mm, step.dx_mm);
    // Unbiased: the mean of many noisy steps is the step.
    double sum_x = 0.0;
    constexpr int N = 4000;
    for (int i = 0; i < N; ++i) sum_x += openr::body::AddSlipNoise(step, 0.1, a).dx_mm;
    EXPECT_NEAR(sum_x / N, step.dx_mm, 0.1);
}

// --- Scripted crawl gaits ----------------------------------------------

// A four-beat crawl in the lateral sequence LH, LF, RH, RF. In each beat
// one leg lifts (knee bent 70 deg: less leaves a hind paw swung forward on
// the ground), swings forward by 4 delta in the air and
// is put down, then all four push back by delta. A leg is thus at +2, +1,
// 0, -1 delta after the beats that follow its swing, and -2 before it swings
// again. The swing order keeps the body origin inside the three planted
// paws: a hind leg lifts when its diagonal neighbours stand back, a fore leg
// when they stand forward. "Forward" J1 is +J1 on a fore leg and -J1 on a
// hind leg.
struct Gait {
    double delta_left = 0.0;  // J1 push per beat, radians
    double delta_right = 0.0;
    int push_frames = 4;  // a push in this many frames
};

struct Walked {
    double x = 0.0;
    double y = 0.0;
    double theta = 0.0;
    int falls = 0;
    int lifted_in_contact = 0;
};

bool IsLeft(int leg) { return leg == LF || leg == LH; }
bool IsFore(int leg) { return leg == LF || leg == RF; }

Walked Walk(const Gait& gait, int cycles) {
    const int order[4] = {LH, LF, RH, RF};
    double phase[4];  // in units of the leg's delta
    phase[LH] = -2;
    phase[RF] = 1;
    phase[RH] = 0;
    phase[LF] = -1;
    auto pose_of = [&](int lifted) {
        Pose pose;
        for (int i = 0; i < 4; ++i) {
            const double delta = IsLeft(i) ? gait.delta_left : gait.delta_right;
            const double forward = phase[i] * delta;
            pose.joints[i][0] = IsFore(i) ? forward : -forward;
            pose.joints[i][2] = i == lifted ? 70 * DEG : 0.0;
        }
        return pose;
    };
    Walked walked;
    Paws last_paws = PawsOf(pose_of(-1));
    Stance last = StanceOnFlatGround(Ers210(), last_paws.at);
    auto advance = [&](const Pose& pose, int lifted) {
        const Paws paws = PawsOf(pose);
        const Stance stance = StanceOnFlatGround(Ers210(), paws.at);
        walked.falls += stance.falls ? 1 : 0;
        if (lifted >= 0 && stance.contact[lifted]) ++walked.lifted_in_contact;
        const Step2D step = ContactDisplacement(last_paws.at, paws.at, last, stance);
        walked.x += std::cos(walked.theta) * step.dx_mm - std::sin(walked.theta) * step.dy_mm;
        walked.y += std::sin(walked.theta) * step.dx_mm + std::cos(walked.theta) * step.dy_mm;
        walked.theta += step.dtheta_rad;
        last_paws = paws;
        last = stance;
    };
    for (int cycle = 0; cycle < cycles; ++cycle) {
        for (int leg : order) {
            advance(pose_of(leg), leg);  // lift
            phase[leg] = 0;
            advance(pose_of(leg), leg);  // halfway, in the air
            phase[leg] = 2;
            advance(pose_of(leg), leg);
            advance(pose_of(-1), -1);  // put down
            for (int f = 0; f < gait.push_frames; ++f) {
                for (double& p : phase) p -= 1.0 / gait.push_frames;
                advance(pose_of(-1), -1);
            }
        }
    }
    return walked;
}

// What one cycle's stance sweep, J1 from +2 to -2 delta, moves a paw in x,
// averaged over fore and hind legs.
double Stride(Leg fore, Leg hind, double delta) {
    const double fore_sweep = LegForward(Ers210(), fore, 2 * delta, 0, 0).x -
                              LegForward(Ers210(), fore, -2 * delta, 0, 0).x;
    const double hind_sweep = LegForward(Ers210(), hind, -2 * delta, 0, 0).x -
                              LegForward(Ers210(), hind, 2 * delta, 0, 0).x;
    return (fore_sweep + hind_sweep) / 2;
}

TEST(GaitTest, CrawlWalksForwardByTheStride) {
    constexpr int CYCLES = 5;
    const Gait gait{8 * DEG, 8 * DEG, 4};
    const Walked walked = Walk(gait, CYCLES);
    EXPECT_EQ(walked.falls, 0);
    EXPECT_EQ(walked.lifted_in_contact, 0);
    const double stride = Stride(Leg::LEFT_FORE, Leg::LEFT_HIND, gait.delta_left);
    EXPECT_GT(stride, 60.0);  // J1 over 32 deg of a 135 mm leg
    EXPECT_NEAR(walked.x, CYCLES * stride, 0.1 * CYCLES * stride);
    EXPECT_LT(std::fabs(walked.y), 0.1 * CYCLES * stride);
    EXPECT_LT(std::fabs(walked.theta), 5 * DEG);
}

TEST(GaitTest, LeftLegsPushingHarderTurnRight) {
    constexpr int CYCLES = 5;
    const Gait gait{10 * DEG, 5 * DEG, 4};
    const Walked walked = Walk(gait, CYCLES);
    EXPECT_EQ(walked.falls, 0);
    EXPECT_EQ(walked.lifted_in_contact, 0);
    // The left side advances further, so the heading turns clockwise. A
    // differential drive would turn by the stride difference over the track.
    // Paws that push unequally cannot all hold still on a rigid body, and
    // the least-squares fit spreads the mismatch over the paws' fore-hind
    // spread as well: half y^2 / (x^2 + y^2) of that, with x and y the paws'
    // offsets from their centroid (64.72 and 67.2 mm at zero joints).
    const double left = Stride(Leg::LEFT_FORE, Leg::LEFT_HIND, gait.delta_left);
    const double right = Stride(Leg::RIGHT_FORE, Leg::RIGHT_HIND, gait.delta_right);
    const Vec3 fore = LegForward(Ers210(), Leg::LEFT_FORE, 0, 0, 0);
    const Vec3 hind = LegForward(Ers210(), Leg::LEFT_HIND, 0, 0, 0);
    const double half_x = (fore.x - hind.x) / 2;
    const double half_y = fore.y;
    const double expected = -CYCLES * (left - right) / (2 * half_y) * half_y * half_y /
                            (half_x * half_x + half_y * half_y);
    EXPECT_LT(walked.theta, 0.0);
    EXPECT_NEAR(walked.theta, expected, 0.15 * std::fabs(expected));
    EXPECT_GT(walked.x, 0.0);
}

// --- The whole body on the floor -----------------------------------------

using openr::body::BodyPoints;
using openr::body::BodyPointsOf;
using openr::body::FloorDisplacement;
using openr::body::FloorRest;
using openr::body::RestOnFloor;

constexpr double FRAME_S = 0.008;

BodyPoints PointsOf(const Pose& pose) { return BodyPointsOf(Ers210(), pose.joints, 0.0, 0.0, 0.0); }

// Frames of one pose held from a start rest, until the body is at rest.
FloorRest Settle(const Pose& pose, FloorRest rest, int frames, int* tipping_frames = nullptr) {
    const BodyPoints points = PointsOf(pose);
    for (int f = 0; f < frames; ++f) {
        rest = RestOnFloor(Ers210(), points, Vec3{}, &rest, FRAME_S);
        if (tipping_frames && rest.stance.tipping) ++*tipping_frames;
    }
    return rest;
}

TEST(FloorRestTest, StandingOnThePawsIsThePawsOwnStance) {
    const FloorRest rest = RestOnFloor(Ers210(), PointsOf(Pose{}), Vec3{}, nullptr, FRAME_S);
    const Stance paws = StanceOf(Pose{});
    EXPECT_EQ(rest.stance.height_mm, paws.height_mm);
    EXPECT_EQ(rest.stance.pitch_rad, paws.pitch_rad);
    EXPECT_FALSE(rest.stance.on_body);
    EXPECT_FALSE(rest.stance.falls);
}

Pose Flat() {
    // Every leg stretched out level: fore legs forward, hind legs backward.
    Pose pose;
    for (auto& leg : pose.joints) leg[0] = 90 * DEG;
    return pose;
}

TEST(FloorRestTest, LyingFlatRestsOnTheChestAtTheBellysDepth) {
    // The legs rise above the belly: on the paws alone the body would sink
    // through the floor to balance on them; on the whole body the trunk's
    // four belly corners carry it.
    const Stance paws_only = StanceOf(Flat());
    ASSERT_LT(paws_only.height_mm, 20.0);
    const FloorRest start = RestOnFloor(Ers210(), PointsOf(Pose{}), Vec3{}, nullptr, FRAME_S);
    const FloorRest rest = Settle(Flat(), start, 100);
    EXPECT_FALSE(rest.stance.falls);
    EXPECT_FALSE(rest.stance.tipping);
    EXPECT_TRUE(rest.stance.on_body);
    EXPECT_NEAR(rest.stance.height_mm, -Ers210().shape.trunk_bottom, 1e-6);
    EXPECT_NEAR(rest.stance.pitch_rad, 0.0, 1e-6);
    EXPECT_NEAR(rest.stance.roll_rad, 0.0, 1e-6);
    double trunk = 0.0;
    double total = 0.0;
    for (int i = 0; i < openr::body::BODY_POINTS; ++i) {
        total += rest.load[i];
        if (i >= openr::body::TRUNK_POINT && i < openr::body::HEAD_POINT) trunk += rest.load[i];
    }
    EXPECT_NEAR(total, 1.0, 1e-6);
    EXPECT_NEAR(trunk, 1.0, 1e-6);
    for (int i = 0; i < 4; ++i) EXPECT_FALSE(rest.stance.contact[i]) << i;
}

TEST(FloorRestTest, SleepingRestsOnTheFoldedLegsWithTheBellyClear) {
    // Sony's sleeping angles fold the hind legs under the body: their paws
    // hold it with the belly just clear of the floor, and it does not fall.
    const FloorRest start = RestOnFloor(Ers210(), PointsOf(Pose{}), Vec3{}, nullptr, FRAME_S);
    const FloorRest rest = Settle(Sleeping(), start, 100);
    EXPECT_FALSE(rest.stance.falls);
    EXPECT_GE(rest.stance.height_mm + Ers210().shape.trunk_bottom, 0.0);
    EXPECT_LT(rest.stance.height_mm + Ers210().shape.trunk_bottom, 10.0);
    EXPECT_GT(rest.load[LH] + rest.load[RH], 0.5);
}

TEST(FloorRestTest, LiftingBothRightLegsTipsTheBodyOntoItsRightSide) {
    Pose lifted;
    for (int i : {RF, RH}) lifted.joints[i][0] = 117 * DEG;
    const FloorRest start = RestOnFloor(Ers210(), PointsOf(Pose{}), Vec3{}, nullptr, FRAME_S);
    int tipping = 0;
    const FloorRest rest = Settle(lifted, start, 200, &tipping);
    EXPECT_TRUE(rest.stance.falls);
    EXPECT_FALSE(rest.stance.tipping);
    EXPECT_GT(rest.stance.roll_rad, 40 * DEG);  // right side down
    // It lies on the right knees and the trunk's lower right edge, the left
    // paws in the air.
    EXPECT_TRUE(rest.contact[openr::body::KNEE_POINT + RF]);
    EXPECT_TRUE(rest.contact[openr::body::KNEE_POINT + RH]);
    EXPECT_TRUE(rest.stance.on_body);
    EXPECT_FALSE(rest.stance.contact[LF] || rest.stance.contact[LH]);
    // Over as a pendulum from its balance, not in a frame: a tenth of a
    // second at least.
    EXPECT_GE(tipping * FRAME_S, 0.1);
    // It stays there while its pose holds.
    const FloorRest later = Settle(lifted, rest, 100);
    EXPECT_NEAR(later.stance.roll_rad, rest.stance.roll_rad, 1e-9);
}

TEST(FloorRestTest, RockingOntoOtherPawsTurnsTheBodyOverFramesNotInOne) {
    // Both fore knees bend 60 deg at once: the paws' own rest pitches the
    // nose down by some 14 deg. The body turns towards it by MAX_SNAP_RAD a
    // frame and then holds it.
    Pose bent;
    bent.joints[LF][2] = 60 * DEG;
    bent.joints[RF][2] = 60 * DEG;
    const Stance target = StanceOf(bent);
    const FloorRest start = RestOnFloor(Ers210(), PointsOf(Pose{}), Vec3{}, nullptr, FRAME_S);
    const double total = std::acos(std::min(1.0, start.stance.up.x * target.up.x +
                                                     start.stance.up.y * target.up.y +
                                                     start.stance.up.z * target.up.z));
    ASSERT_GT(total, 3 * openr::body::MAX_SNAP_RAD);
    FloorRest rest = start;
    int frames = 0;
    for (; frames < 50; ++frames) {
        const FloorRest next = RestOnFloor(Ers210(), PointsOf(bent), Vec3{}, &rest, FRAME_S);
        const Vec3& a = rest.stance.up;
        const Vec3& b = next.stance.up;
        const double turned = std::acos(std::min(1.0, a.x * b.x + a.y * b.y + a.z * b.z));
        EXPECT_LE(turned, openr::body::MAX_SNAP_RAD + 1e-9) << frames;
        rest = next;
        if (turned < 1e-12) break;
    }
    EXPECT_GE(frames, 3);
    EXPECT_NEAR(rest.stance.height_mm, target.height_mm, 1e-9);
    EXPECT_NEAR(rest.stance.roll_rad, target.roll_rad, 1e-9);
    EXPECT_NEAR(rest.stance.pitch_rad, target.pitch_rad, 1e-9);
}

TEST(FloorRestTest, ALyingBodyIsHeldByItsTrunkWhileALegPushes) {
    // Lying flat, the left fore leg swings down and back, its paw pressing
    // on the floor ahead of the chest: the trunk's friction holds most of
    // the body, so the body moves forward by well under the paw's travel
    // along the floor (a standing body would move by all of it).
    const FloorRest start = RestOnFloor(Ers210(), PointsOf(Pose{}), Vec3{}, nullptr, FRAME_S);
    FloorRest rest = Settle(Flat(), start, 100);
    Pose pose = Flat();
    BodyPoints before = PointsOf(pose);
    double moved = 0.0;
    double travel = 0.0;
    for (int f = 0; f < 40; ++f) {
        pose.joints[LF][0] -= 1 * DEG;
        const BodyPoints after = PointsOf(pose);
        const FloorRest next = RestOnFloor(Ers210(), after, Vec3{}, &rest, FRAME_S);
        moved += FloorDisplacement(before, after, rest, next).dx_mm;
        if (rest.contact[LF] && next.contact[LF]) travel += before.at[LF].x - after.at[LF].x;
        EXPECT_FALSE(next.stance.falls);
        before = after;
        rest = next;
    }
    ASSERT_GT(travel, 10.0);
    EXPECT_GT(moved, 0.0);
    EXPECT_LT(moved, 0.5 * travel);
}

}  // namespace
