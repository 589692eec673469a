// Tests the ERS-210 leg forward kinematics (body/ers210_geometry): the paw
// position for poses worked by hand from the geometry's link numbers, the
// joint sign conventions, left/right mirror symmetry, the fore/hind
// differences, and Sony's MovingLegs broadbase pose.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <utility>

#include "body/ers210_geometry.h"

namespace {

using openr::body::Ers210;
using openr::body::Leg;
using openr::body::LegForward;
using openr::body::Vec3;

constexpr double DEG = 3.14159265358979323846 / 180.0;
constexpr double TOL = 0.01;  // mm; the hand numbers carry three decimals

// Fore leg links (mm): upper (forward 9, up -69.5); lower to the paw ball
// (forward -5.030, outward 4.7, up -65.240); mount (65, 62.5, 0).
// Hind: the same upper, lower (forward -13.530, 4.7, -66.280), mount x -65.

void ExpectNear(const Vec3& got, double x, double y, double z) {
    EXPECT_NEAR(got.x, x, TOL);
    EXPECT_NEAR(got.y, y, TOL);
    EXPECT_NEAR(got.z, z, TOL);
}

TEST(KinematicsTest, AllJointsZeroHangsTheLegDown) {
    // Mount plus both links: z = -(69.5 + 65.240) = -134.740 fore,
    // -(69.5 + 66.280) = -135.780 hind.
    ExpectNear(LegForward(Ers210(), Leg::LEFT_FORE, 0, 0, 0), 65 + 9 - 5.030, 62.5 + 4.7, -134.740);
    ExpectNear(LegForward(Ers210(), Leg::LEFT_HIND, 0, 0, 0), -(65 + 9 - 13.530), 67.2, -135.780);
    // Standing on the balls, all joints zero: the mounts stand 147.74 mm
    // (fore) and 148.78 mm (hind) above the ground.
    EXPECT_NEAR(-LegForward(Ers210(), Leg::LEFT_FORE, 0, 0, 0).z + Ers210().paw_radius, 147.740,
                TOL);
}

TEST(KinematicsTest, KneeBentNinetyDegrees) {
    // The lower leg turns 90 deg: (forward, up) (-5.030, -65.240) becomes
    // (65.240, -5.030); fore paw at x = 65 + 9 + 65.240, z = -69.5 - 5.030.
    ExpectNear(LegForward(Ers210(), Leg::LEFT_FORE, 0, 0, 90 * DEG), 139.240, 67.2, -74.530);
    // Hind: (-13.530, -66.280) becomes (66.280, -13.530), backwards in x.
    ExpectNear(LegForward(Ers210(), Leg::LEFT_HIND, 0, 0, 90 * DEG), -140.280, 67.2, -83.030);
}

TEST(KinematicsTest, RotatorSwingsLegHorizontal) {
    // The straight leg (forward 3.970, up -134.740) turned 90 deg points
    // forward: (134.740, 3.970).
    ExpectNear(LegForward(Ers210(), Leg::LEFT_FORE, 90 * DEG, 0, 0), 199.740, 67.2, 3.970);
    // A hind leg's positive J1 swings it backward: (-4.530, -135.780) turns
    // into (135.780, -4.530) in its frame, i.e. x = -65 - 135.780.
    ExpectNear(LegForward(Ers210(), Leg::LEFT_HIND, 90 * DEG, 0, 0), -200.780, 67.2, -4.530);
}

TEST(KinematicsTest, AbductorMovesPawOutward) {
    // (outward, up) (4.7, -134.740) turned 90 deg: (134.740, 4.7).
    ExpectNear(LegForward(Ers210(), Leg::LEFT_FORE, 0, 90 * DEG, 0), 68.970, 197.240, 4.700);
    ExpectNear(LegForward(Ers210(), Leg::RIGHT_FORE, 0, 90 * DEG, 0), 68.970, -197.240, 4.700);
    // A small positive J2 moves every paw away from the midline.
    for (Leg leg : {Leg::LEFT_FORE, Leg::LEFT_HIND, Leg::RIGHT_FORE, Leg::RIGHT_HIND}) {
        const double y0 = LegForward(Ers210(), leg, 0, 0, 0).y;
        const double y1 = LegForward(Ers210(), leg, 0, 10 * DEG, 0).y;
        EXPECT_GT(std::fabs(y1), std::fabs(y0));
    }
}

TEST(KinematicsTest, RightLegsMirrorLeftLegs) {
    const double poses[][3] = {{0, 0, 0}, {0.3, 0.2, 0.5}, {-1.0, 1.2, 2.0}, {2.0, -0.1, -0.4}};
    for (const auto& q : poses) {
        for (auto [left, right] : {std::pair{Leg::LEFT_FORE, Leg::RIGHT_FORE},
                                   std::pair{Leg::LEFT_HIND, Leg::RIGHT_HIND}}) {
            const Vec3 l = LegForward(Ers210(), left, q[0], q[1], q[2]);
            const Vec3 r = LegForward(Ers210(), right, q[0], q[1], q[2]);
            EXPECT_NEAR(l.x, r.x, 1e-9);
            EXPECT_NEAR(l.y, -r.y, 1e-9);
            EXPECT_NEAR(l.z, r.z, 1e-9);
        }
    }
}

TEST(KinematicsTest, ForeAndHindSwingOppositeWays) {
    // The same positive J1 and J3 move a fore paw towards the head and a
    // hind paw towards the tail; the hind lower leg is longer.
    const Vec3 fore0 = LegForward(Ers210(), Leg::LEFT_FORE, 0, 0, 0);
    const Vec3 hind0 = LegForward(Ers210(), Leg::LEFT_HIND, 0, 0, 0);
    EXPECT_GT(LegForward(Ers210(), Leg::LEFT_FORE, 0.2, 0, 0).x, fore0.x);
    EXPECT_LT(LegForward(Ers210(), Leg::LEFT_HIND, 0.2, 0, 0).x, hind0.x);
    EXPECT_GT(LegForward(Ers210(), Leg::LEFT_FORE, 0, 0, 0.3).x, fore0.x);
    EXPECT_LT(LegForward(Ers210(), Leg::LEFT_HIND, 0, 0, 0.3).x, hind0.x);
    EXPECT_LT(hind0.z, fore0.z);
}

TEST(KinematicsTest, BroadbasePoseFromMovingLegs) {
    // Sony's MovingLegs BROADBASE_ANGLE: fore (117, 90, 30), hind
    // (-117, 70, 30) degrees. Worked by hand, fore leg:
    //   knee 30:  (-5.030, -65.240) -> (-5.030 cos30 + 65.240 sin30,
    //             -5.030 sin30 - 65.240 cos30) = (28.264, -59.014)
    //   + upper:  (37.264, outward 4.7, -128.514)
    //   J2 90:    (outward, up) (4.7, -128.514) -> (128.514, 4.7)
    //   J1 117:   cos = -0.45399, sin = 0.89101: forward
    //             37.264(-0.45399) - 4.7(0.89101) = -21.106, up
    //             37.264(0.89101) + 4.7(-0.45399) = 31.069
    //   paw:      (65 - 21.106, 62.5 + 128.514, 31.069)
    //             = (43.894, 191.014, 31.069)
    // Hind leg:
    //   knee 30:  (-13.530, -66.280) -> (21.423, -64.165)
    //   + upper:  (30.423, 4.7, -133.665)
    //   J2 70:    cos = 0.34202, sin = 0.93969: outward
    //             4.7(0.34202) + 133.665(0.93969) = 127.211, up
    //             4.7(0.93969) - 133.665(0.34202) = -41.299
    //   J1 -117:  forward 30.423(-0.45399) - 41.299(0.89101) = -50.610,
    //             up 30.423(-0.89101) + 41.299(0.45399) = -8.358
    //   paw:      (-(65 - 50.610), 62.5 + 127.211, -8.358)
    //             = (-14.390, 189.711, -8.358)
    // The pose does not stand: the lowest paw ball reaches only
    // 8.358 + 13 = 21.4 mm below the leg mounts, less than the trunk's own
    // depth there (about 46 mm in Model Information's §1.1.2 side view), so
    // the body lies on its belly with the legs spread flat.
    const double tol = 0.02;  // the hand work rounds each step to 3 decimals
    const Vec3 fore = LegForward(Ers210(), Leg::RIGHT_FORE, 117 * DEG, 90 * DEG, 30 * DEG);
    EXPECT_NEAR(fore.x, 43.894, tol);
    EXPECT_NEAR(fore.y, -191.014, tol);
    EXPECT_NEAR(fore.z, 31.069, tol);
    const Vec3 hind = LegForward(Ers210(), Leg::LEFT_HIND, -117 * DEG, 70 * DEG, 30 * DEG);
    EXPECT_NEAR(hind.x, -14.390, tol);
    EXPECT_NEAR(hind.y, 189.711, tol);
    EXPECT_NEAR(hind.z, -8.358, tol);
    EXPECT_LT(-hind.z + Ers210().paw_radius, 46.0);
}

TEST(KinematicsTest, HeadDescription) {
    EXPECT_DOUBLE_EQ(Ers210().neck_tilt_pivot.z, 50.0);
    EXPECT_DOUBLE_EQ(Ers210().camera_from_tilt.x, 66.6);
    EXPECT_DOUBLE_EQ(Ers210().camera_from_tilt.z, 48.0);
}

}  // namespace
