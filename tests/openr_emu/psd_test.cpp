// Tests the PSD range sensor (body/psd, read through body/sensors): a ray
// looking down at the floor from a known height reads the analytic
// distance; facing a wall at a known distance reads it; a ray over the wall
// or too far reads the far end, too near the near end; and on the body,
// the head tilted down reads the floor where the head chain puts it.
#include <OPENR/OUnits.h>

#include <gtest/gtest.h>

#include <cmath>

#include "body/body_state.h"
#include "body/ers210_primitives.h"
#include "body/joints.h"
#include "body/psd.h"
#include "body/sensors.h"

namespace {

using namespace openr::body;

constexpr double PI = 3.14159265358979323846;
constexpr double DEG = PI / 180.0;

// A camera at (x, y, z) whose optical axis points along heading, pitched
// down by down_rad; only the axis matters to the PSD.
CameraPose Looking(double x, double y, double z, double heading, double down_rad) {
    CameraPose pose;
    pose.position[0] = x;
    pose.position[1] = y;
    pose.position[2] = z;
    pose.rotation[6] = std::cos(down_rad) * std::cos(heading);
    pose.rotation[7] = std::cos(down_rad) * std::sin(heading);
    pose.rotation[8] = -std::sin(down_rad);
    return pose;
}

TEST(PsdTest, LookingDownAtTheFloorReadsTheSlantDistance) {
    // 200 mm up, 40 deg down: 200 / sin 40 = 311.1 mm.
    const slongword um = PsdReading(EmbeddedField{}, Looking(0, 0, 200, 0, 40 * DEG));
    EXPECT_NEAR(um, 200.0 / std::sin(40 * DEG) * 1000.0, 1.0);
    // Straight down from 150 mm.
    EXPECT_NEAR(PsdReading(EmbeddedField{}, Looking(0, 0, 150, 0, 90 * DEG)), 150000, 1);
}

TEST(PsdTest, FacingAWallReadsItsDistance) {
    const EmbeddedField field;
    // 50 mm up, level, 450 mm short of the +x wall; then the -y wall.
    EXPECT_NEAR(PsdReading(field, Looking(field.half_length_mm - 450, 0, 50, 0, 0)), 450000, 1);
    EXPECT_NEAR(PsdReading(field, Looking(300, -field.half_width_mm + 620, 50, -PI / 2, 0)), 620000,
                1);
    // At 60 deg to the wall the ray runs 1 / cos 60 as far.
    EXPECT_NEAR(PsdReading(field, Looking(field.half_length_mm - 300, 0, 50, 60 * DEG, 0)), 600000,
                1);
}

TEST(PsdTest, OutOfRangeReadsTheEnds) {
    const EmbeddedField field;
    // Level at the standing camera's 246 mm: over the 100 mm walls.
    EXPECT_EQ(PsdReading(field, Looking(0, 0, 246, 0, 0)), PSD_FAR_UM);
    // A wall 1.5 m off is beyond the 90 cm range; the floor 5 cm off inside 10 cm.
    EXPECT_EQ(PsdReading(field, Looking(field.half_length_mm - 1500, 0, 50, 0, 0)), PSD_FAR_UM);
    EXPECT_EQ(PsdReading(field, Looking(0, 0, 50, 0, 90 * DEG)), PSD_NEAR_UM);
    // Looking up.
    EXPECT_EQ(PsdReading(field, Looking(0, 0, 50, 0, -20 * DEG)), PSD_FAR_UM);
}

TEST(PsdTest, TheBodysHeadTiltedDownReadsTheFloor) {
    PrimitiveTable table = Ers210Primitives();
    const int tilt = FindPrimitive(table, "PRM:/r1/c1-Joint2:j1");
    const int psd = FindPrimitive(table, "PRM:/r1/c1/c2/c3/p1-Sensor:p1");
    ASSERT_GE(tilt, 0);
    ASSERT_GE(psd, 0);
    ProcessJoints().MoveByHand(PrimitiveIDOfIndex(tilt), oradians(-60));
    ProcessBody().Update();
    const CameraPose camera = CameraOf(ProcessBody().Pose());
    const double* axis = camera.rotation + 6;
    ASSERT_LT(axis[2], 0.0);
    const double expected_mm = camera.position[2] / -axis[2];
    OSensorValue v;
    ReadSensor(table[psd], PrimitiveIDOfIndex(psd), &v);
    EXPECT_NEAR(v.value, expected_mm * 1000.0, 1.0);
    EXPECT_GT(v.value, PSD_NEAR_UM);
    EXPECT_LT(v.value, PSD_FAR_UM);
    ProcessJoints().MoveByHand(PrimitiveIDOfIndex(tilt), 0);
}

}  // namespace
