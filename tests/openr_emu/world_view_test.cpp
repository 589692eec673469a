// Tests of the robot-side hooks the world server's link uses: EmbeddedField::SetWorld puts the
// world's ball and other robots in the camera's world while this robot stays robot 0, posed by
// its own body; Body::SetFieldPose moves the body on the field and keeps its stance; LastStep
// is the body's move in the last update (none when the legs hold still).
#include <gtest/gtest.h>

#include "body/body_state.h"
#include "camera/camera_source.h"

namespace {

using namespace openr;

TEST(WorldView, SetWorldReplacesTheScenarioButNotThisRobot) {
    camera::WorldState scenario;
    scenario.robots.resize(3);
    scenario.robots[1].x = 1234.0;
    image::EmbeddedField field(scenario);
    body::ProcessBody().Update();
    body::ProcessBody().SetFieldPose(500.0, -200.0, 1.0);

    camera::WorldState world;
    world.has_ball = true;
    world.ball.position[0] = 300.0;
    world.ball.position[1] = 100.0;
    camera::RobotState other;
    other.team = camera::Team::BLUE;
    other.x = -700.0;
    other.y = 50.0;
    other.heading = 2.0;
    other.joints.pan = 0.5;
    world.robots.push_back(other);
    field.SetWorld(world);

    camera::WorldState seen;
    field.StateAt(0, seen);
    ASSERT_EQ(seen.robots.size(), 2u);
    EXPECT_DOUBLE_EQ(seen.robots[0].x, 500.0);
    EXPECT_DOUBLE_EQ(seen.robots[0].y, -200.0);
    EXPECT_DOUBLE_EQ(seen.robots[0].heading, 1.0);
    EXPECT_EQ(seen.robots[1].team, camera::Team::BLUE);
    EXPECT_DOUBLE_EQ(seen.robots[1].x, -700.0);
    EXPECT_DOUBLE_EQ(seen.robots[1].joints.pan, 0.5);
    EXPECT_TRUE(seen.has_ball);
    EXPECT_DOUBLE_EQ(seen.ball.position[0], 300.0);
    EXPECT_DOUBLE_EQ(seen.ball.position[1], 100.0);

    // A world with nobody else and no ball empties the view but for this robot.
    field.SetWorld(camera::WorldState{});
    field.StateAt(0, seen);
    EXPECT_EQ(seen.robots.size(), 1u);
    EXPECT_FALSE(seen.has_ball);
}

TEST(WorldView, SetFieldPoseMovesTheBodyAndKeepsItsStance) {
    body::ProcessBody().Update();
    body::ProcessBody().Update();
    const body::BodyPose before = body::ProcessBody().Pose();
    const body::Step2D still = body::ProcessBody().LastStep();
    EXPECT_DOUBLE_EQ(still.dx_mm, 0.0);
    EXPECT_DOUBLE_EQ(still.dy_mm, 0.0);
    EXPECT_DOUBLE_EQ(still.dtheta_rad, 0.0);
    body::ProcessBody().SetFieldPose(-1000.0, 300.0, -0.5);
    const body::BodyPose after = body::ProcessBody().Pose();
    EXPECT_DOUBLE_EQ(after.x_mm, -1000.0);
    EXPECT_DOUBLE_EQ(after.y_mm, 300.0);
    EXPECT_DOUBLE_EQ(after.heading_rad, -0.5);
    EXPECT_DOUBLE_EQ(after.stance.height_mm, before.stance.height_mm);
    body::ProcessBody().Update();
    EXPECT_DOUBLE_EQ(body::ProcessBody().Pose().x_mm, -1000.0);
}

}  // namespace
