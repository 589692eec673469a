// Tests the .scene and .scenario parsers: the shipped files load, and bad
// input fails with an error naming the file and line.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "camera/scene.h"

namespace {

constexpr double PI = 3.14159265358979323846;
const std::string DATA = std::string(AIBO_SOURCE_DIR) + "/data/";

const char* const MATERIALS =
    "material ball_orange 235 127 52\n"
    "material ball_pink 235 99 163\n"
    "material robot_red 200 30 40\n"
    "material robot_blue 30 50 170\n";

std::string ErrorOf(void (*parse)(const std::string&), const std::string& text) {
    try {
        parse(text);
    } catch (const camera::ParseError& e) {
        return e.what();
    }
    return "(no error)";
}

void ParseSceneText(const std::string& text) { camera::ParseScene(text, "t.scene"); }
void ParseScenarioText(const std::string& text) { camera::ParseScenario(text, "t.scenario"); }

TEST(Scene, ShippedFieldLoads) {
    const camera::FieldScene scene = camera::LoadScene(DATA + "scenes/field_2004.scene");
    EXPECT_DOUBLE_EQ(scene.ball_radius, 42.0);
    EXPECT_EQ(scene.cylinders.size(), 12u);  // four beacons of three parts
    ASSERT_GE(scene.FindMaterial("yellow"), 0);
    ASSERT_GE(scene.FindMaterial("skyblue"), 0);
    // The goals are 600 mm wide inside: the yellow back wall spans them.
    bool found = false;
    for (const camera::Box& b : scene.boxes) {
        if (b.material == scene.FindMaterial("yellow") && b.hi[1] - b.lo[1] > 600) {
            EXPECT_DOUBLE_EQ(b.hi[1] - b.lo[1], 640.0);  // 600 plus the two 20 mm side walls
            found = true;
        }
    }
    EXPECT_TRUE(found);
}

TEST(Scene, ErrorsNameFileAndLine) {
    const std::string m(MATERIALS);
    EXPECT_EQ(ErrorOf(ParseSceneText, m + "\n# c\nbox nothing 0 0 0 1 1 1\n"),
              "t.scene:7: unknown material 'nothing' (declare it first)");
    EXPECT_EQ(ErrorOf(ParseSceneText, m + "box ball_pink 0 0 zero 1 1 1\n"),
              "t.scene:5: 'zero' is not a number");
    EXPECT_EQ(ErrorOf(ParseSceneText, m + "cube ball_pink\n"), "t.scene:5: unknown record 'cube'");
    EXPECT_EQ(ErrorOf(ParseSceneText, m + "material x 0 256 0\n"),
              "t.scene:5: colour channel must be 0..255");
    EXPECT_EQ(ErrorOf(ParseSceneText, m + "box ball_pink 0 0 0 1 1\n"),
              "t.scene:5: expected 'box MATERIAL X0 Y0 Z0 X1 Y1 Z1'");
    EXPECT_EQ(ErrorOf(ParseSceneText, "material carpet 1 2 3\n"),
              "t.scene: material 'ball_orange' missing (the renderer needs it)");
    EXPECT_EQ(ErrorOf(ParseSceneText, m + "light 0 0 0 0.5\n"),
              "t.scene:5: light direction must not be zero");
}

TEST(Scene, MissingFileIsAnError) {
    EXPECT_THROW(camera::LoadScene(DATA + "scenes/no_such.scene"), camera::ParseError);
}

TEST(Scenario, ShippedScenariosLoad) {
    const camera::WorldState pink = camera::LoadScenario(DATA + "scenarios/pink_ball.scenario");
    ASSERT_TRUE(pink.has_ball);
    EXPECT_EQ(pink.ball.colour, camera::BallColour::PINK);
    EXPECT_DOUBLE_EQ(pink.ball.position[2], 42.0);
    ASSERT_EQ(pink.robots.size(), 1u);
    EXPECT_NEAR(pink.robots[0].joints.tilt, -20.0 * PI / 180.0, 1e-12);
    const camera::WorldState match = camera::LoadScenario(DATA + "scenarios/match_2v2.scenario");
    EXPECT_EQ(match.ball.colour, camera::BallColour::ORANGE);
    EXPECT_EQ(match.robots.size(), 4u);
    EXPECT_EQ(match.robots[2].team, camera::Team::BLUE);
}

TEST(Scenario, JointsAndDefaults) {
    const camera::WorldState s =
        camera::ParseScenario("robot blue 1 2 90 pan=30 lf=10,20,30\n", "t.scenario");
    ASSERT_EQ(s.robots.size(), 1u);
    const camera::RobotState& r = s.robots[0];
    EXPECT_FALSE(s.has_ball);
    EXPECT_NEAR(r.heading, PI / 2, 1e-12);
    EXPECT_NEAR(r.joints.pan, PI / 6, 1e-12);
    EXPECT_NEAR(r.joints.legs[0][2], PI / 6, 1e-12);
    EXPECT_EQ(r.joints.legs[1], camera::StandingJoints().legs[1]);
}

TEST(Scenario, ErrorsNameFileAndLine) {
    EXPECT_EQ(ErrorOf(ParseScenarioText, "ball green 0 0\n"),
              "t.scenario:1: ball colour must be orange or pink");
    EXPECT_EQ(ErrorOf(ParseScenarioText, "ball pink 0 0\nball pink 1 1\n"),
              "t.scenario:2: a second ball");
    EXPECT_EQ(ErrorOf(ParseScenarioText, "\nrobot green 0 0 0\n"),
              "t.scenario:2: team must be red or blue");
    EXPECT_EQ(ErrorOf(ParseScenarioText, "robot red 0 0 0 lf=1,2\n"),
              "t.scenario:1: a leg takes three angles J1,J2,J3");
    EXPECT_EQ(ErrorOf(ParseScenarioText, "robot red 0 0 0 nose=3\n"),
              "t.scenario:1: unknown key 'nose' (tilt pan roll lf lh rf rh)");
    EXPECT_EQ(ErrorOf(ParseScenarioText, "robot red 0 0 0 tilt\n"),
              "t.scenario:1: 'tilt' is not KEY=VALUE");
    EXPECT_EQ(ErrorOf(ParseScenarioText, "goal 1 2\n"), "t.scenario:1: unknown record 'goal'");
}

TEST(Scenario, ValuesOutsideTheirRangeNameTheRange) {
    EXPECT_EQ(ErrorOf(ParseScenarioText, "robot red 0 0 0 tilt=999\n"),
              "t.scenario:1: tilt (degrees) 999 is outside -180 .. 180");
    EXPECT_EQ(ErrorOf(ParseScenarioText, "robot red 1e308 0 0\n"),
              "t.scenario:1: robot x (mm) 1e308 is outside -100000 .. 100000");
    EXPECT_EQ(ErrorOf(ParseScenarioText, "\nball pink 0 -2e5\n"),
              "t.scenario:2: ball y (mm) -2e5 is outside -100000 .. 100000");
    EXPECT_EQ(ErrorOf(ParseScenarioText, "robot red 0 0 0 rf=0,400,0\n"),
              "t.scenario:1: rf (degrees) 400 is outside -180 .. 180");
    EXPECT_EQ(ErrorOf(ParseScenarioText, "robot red 0 0 0 pan=nan\n"),
              "t.scenario:1: 'nan' is not a number");
}

}  // namespace
