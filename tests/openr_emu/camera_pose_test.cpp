// Tests the camera's pose on the floor (body/camera_pose): with the body
// level and the neck at zero the camera looks along the heading from the
// height the head chain gives; tilting down by 30 deg points the optical
// axis 30 deg down; panning left turns the view left; roll turns the image
// about the optical axis; a pitched body carries the camera with it; the
// rotation is a proper rotation, column-major, camera to floor.
#include <gtest/gtest.h>

#include <cmath>

#include "body/camera_pose.h"
#include "body/ers210_geometry.h"

namespace {

using openr::body::BodyOnFloor;
using openr::body::CameraPose;
using openr::body::CameraPoseOnFloor;
using openr::body::Ers210;
using openr::body::Vec3;

constexpr double PI = 3.14159265358979323846;
constexpr double DEG = PI / 180.0;

// Column c of the column-major rotation: where camera axis c points.
Vec3 Axis(const CameraPose& pose, int c) {
    return {pose.rotation[c * 3], pose.rotation[c * 3 + 1], pose.rotation[c * 3 + 2]};
}
double Dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr int RIGHT = 0;
constexpr int DOWN = 1;
constexpr int OPTICAL = 2;

BodyOnFloor Standing(double heading = 0.0) {
    BodyOnFloor body;
    body.x_mm = 100.0;
    body.y_mm = -50.0;
    body.heading_rad = heading;
    body.height_mm = 148.0;
    return body;
}

TEST(CameraPoseTest, LevelAndNeckAtZeroLooksAlongTheHeading) {
    const double heading = 40 * DEG;
    const CameraPose pose = CameraPoseOnFloor(Ers210(), Standing(heading), 0, 0, 0);
    // [TK]: tilt pivot 75 forward and 50 up; camera 66.6 forward, 48 up.
    const double forward = 75.0 + 66.6;
    EXPECT_NEAR(pose.position[0], 100.0 + forward * std::cos(heading), 1e-9);
    EXPECT_NEAR(pose.position[1], -50.0 + forward * std::sin(heading), 1e-9);
    EXPECT_NEAR(pose.position[2], 148.0 + 50.0 + 48.0, 1e-9);
    const Vec3 optical = Axis(pose, OPTICAL);
    EXPECT_NEAR(optical.x, std::cos(heading), 1e-12);
    EXPECT_NEAR(optical.y, std::sin(heading), 1e-12);
    EXPECT_NEAR(optical.z, 0.0, 1e-12);
    EXPECT_NEAR(Axis(pose, DOWN).z, -1.0, 1e-12);  // image y points at the floor
    EXPECT_NEAR(Axis(pose, RIGHT).x, std::sin(heading), 1e-12);
    EXPECT_NEAR(Axis(pose, RIGHT).y, -std::cos(heading), 1e-12);
}

TEST(CameraPoseTest, DefaultIsTheLevelPoseAlongX) {
    const CameraPose level = CameraPoseOnFloor(Ers210(), Standing(), 0, 0, 0);
    const CameraPose defaults;
    for (int i = 0; i < 9; ++i) EXPECT_NEAR(level.rotation[i], defaults.rotation[i], 1e-12) << i;
}

TEST(CameraPoseTest, TiltingDownBy30PointsTheAxis30Down) {
    const CameraPose level = CameraPoseOnFloor(Ers210(), Standing(), 0, 0, 0);
    const CameraPose down = CameraPoseOnFloor(Ers210(), Standing(), -30 * DEG, 0, 0);
    const Vec3 optical = Axis(down, OPTICAL);
    EXPECT_NEAR(std::asin(-optical.z), 30 * DEG, 1e-12);
    EXPECT_NEAR(optical.y, 0.0, 1e-12);
    EXPECT_LT(down.position[2], level.position[2]);  // the head dips about its pivot
}

TEST(CameraPoseTest, PanningLeftTurnsTheViewLeft) {
    const CameraPose left = CameraPoseOnFloor(Ers210(), Standing(), 0, 30 * DEG, 0);
    const Vec3 optical = Axis(left, OPTICAL);
    EXPECT_NEAR(std::atan2(optical.y, optical.x), 30 * DEG, 1e-12);
    EXPECT_GT(left.position[1], -50.0);  // the camera swings to the left too
}

TEST(CameraPoseTest, RollTurnsTheImageAboutTheOpticalAxis) {
    const CameraPose level = CameraPoseOnFloor(Ers210(), Standing(), 0, 0, 0);
    const CameraPose rolled = CameraPoseOnFloor(Ers210(), Standing(), 0, 0, 20 * DEG);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(rolled.position[i], level.position[i], 1e-9);
    EXPECT_NEAR(Dot(Axis(rolled, OPTICAL), Axis(level, OPTICAL)), 1.0, 1e-12);
    EXPECT_NEAR(Dot(Axis(rolled, RIGHT), Axis(level, RIGHT)), std::cos(20 * DEG), 1e-12);
    EXPECT_LT(Axis(rolled, RIGHT).z, 0.0);  // left side up: the image's right edge dips
}

TEST(CameraPoseTest, APitchedBodyCarriesTheCamera) {
    BodyOnFloor nose_down = Standing();
    nose_down.pitch_rad = -10 * DEG;
    const CameraPose pose = CameraPoseOnFloor(Ers210(), nose_down, 0, 0, 0);
    EXPECT_NEAR(std::asin(-Axis(pose, OPTICAL).z), 10 * DEG, 1e-12);
    const CameraPose level = CameraPoseOnFloor(Ers210(), Standing(), 0, 0, 0);
    EXPECT_LT(pose.position[2], level.position[2]);
}

TEST(CameraPoseTest, RotationIsOrthonormalAndRightHanded) {
    const CameraPose pose =
        CameraPoseOnFloor(Ers210(), Standing(0.3), -20 * DEG, 35 * DEG, 10 * DEG);
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
            EXPECT_NEAR(Dot(Axis(pose, a), Axis(pose, b)), a == b ? 1.0 : 0.0, 1e-12);
    const Vec3 x = Axis(pose, RIGHT);
    const Vec3 y = Axis(pose, DOWN);
    const Vec3 z = Axis(pose, OPTICAL);
    const Vec3 cross{x.y * y.z - x.z * y.y, x.z * y.x - x.x * y.z, x.x * y.y - x.y * y.x};
    EXPECT_NEAR(Dot(cross, z), 1.0, 1e-12);
}

}  // namespace
