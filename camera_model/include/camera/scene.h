// The scene the camera sees, in two parts kept apart: the field (a read-only
// description loaded from a .scene file: materials, static shapes, the
// background and the light) and the world state (what moves: the ball and
// the robots, loaded from a .scenario file or set by a simulator each frame).
//
// Both file formats are line based: one record per line, fields separated by
// blanks, '#' starts a comment. Bad input throws ParseError whose message
// starts with "file:line: ". The records are listed at the top of
// data/scenes/field_2004.scene and data/scenarios/pink_ball.scenario.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "world/field.h"

namespace camera {

// A bad .scene or .scenario file; what() is "file:line: what is wrong".
class ParseError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Rgb {
    std::uint8_t r = 0;
    std::uint8_t g = 0;
    std::uint8_t b = 0;
};

// Static shapes of the field, in field millimetres. Each names a material.
struct Box {  // axis aligned, from corner lo to corner hi
    int material = 0;
    double lo[3] = {0, 0, 0};
    double hi[3] = {0, 0, 0};
};
struct Cylinder {  // upright, from z0 to z1
    int material = 0;
    double x = 0, y = 0, z0 = 0, z1 = 0, radius = 0;
};
struct Ring {  // a flat annulus facing up at height z (the centre circle)
    int material = 0;
    double x = 0, y = 0, z = 0, inner = 0, outer = 0;
};

struct Material {
    std::string name;
    Rgb colour;
};

// The materials the renderer needs by name, whatever the scene file adds.
constexpr const char* BALL_ORANGE = "ball_orange";
constexpr const char* BALL_PINK = "ball_pink";
constexpr const char* ROBOT_RED = "robot_red";
constexpr const char* ROBOT_BLUE = "robot_blue";

struct FieldScene {
    std::vector<Material> materials;
    std::vector<Box> boxes;
    std::vector<Cylinder> cylinders;
    std::vector<Ring> rings;
    Rgb background;               // what a ray that meets nothing sees
    double ball_radius = 42.0;    // mm
    double light[3] = {0, 0, 1};  // direction towards the light, field frame
    double ambient = 0.5;         // share of a material's colour lit from everywhere

    // The field these shapes were built from (SetField), if any: the shapes past the
    // file's own are its carpet, walls, goals, lines and beacons.
    std::optional<world::FieldSpec> field;
    struct {
        std::size_t boxes = 0, cylinders = 0, rings = 0;
    } own;  // how many shapes the scene file drew itself, before the field's

    // The index of a material, or -1.
    int FindMaterial(const std::string& name) const;
};

// The materials the field's shapes are drawn in.
constexpr const char* FIELD_MATERIALS[] = {"carpet", "white", "yellow", "skyblue", "pink"};

// Builds the field's shapes from the one description of the field the world's physics also
// reads (world/field.h), in place of any an earlier call built: the carpet, the walls with
// their inner faces where the world's walls are (BuildGeometry's segments, thickened
// outwards), the goals (yellow at +x, sky blue at -x, coloured inside) with their posts, the
// lines inside the playing area and the four beacons (pink with the colour of the goal at
// their end; pink on top on the +y side). Throws ParseError naming `where` if the scene
// lacks one of FIELD_MATERIALS.
void SetField(FieldScene& scene, const world::FieldSpec& spec, const std::string& where);

// Parses a .scene file's text; `file` names it in errors.
FieldScene ParseScene(const std::string& text, const std::string& file);
// Reads and parses a .scene file.
FieldScene LoadScene(const std::string& path);

enum class BallColour { ORANGE, PINK };
enum class Team { RED, BLUE };

struct BallState {
    BallColour colour = BallColour::ORANGE;
    double position[3] = {0, 0, 42};  // centre, mm
};

// The head's three joints and each leg's three, radians, as OPEN-R gives them
// (PRM:/r1/c1-Joint2:j1 tilt, .../j2 pan, .../j3 roll; legs J1 rotator,
// J2 abductor, J3 knee). Legs in the order left fore, left hind, right fore,
// right hind.
struct JointAngles {
    double tilt = 0.0;
    double pan = 0.0;
    double roll = 0.0;
    std::array<std::array<double, 3>, 4> legs{};
};

// The default stance: the legs slightly bent and abducted.
JointAngles StandingJoints();

struct RobotState {
    Team team = Team::RED;
    double x = 0.0;  // body centre over the floor, mm
    double y = 0.0;
    double heading = 0.0;  // radians, counter-clockwise from field +x
    JointAngles joints = StandingJoints();
};

struct WorldState {
    bool has_ball = false;
    BallState ball;
    std::vector<RobotState> robots;
};

// Parses a .scenario file's text; `file` names it in errors.
WorldState ParseScenario(const std::string& text, const std::string& file);
// Reads and parses a .scenario file.
WorldState LoadScenario(const std::string& path);

// Reads a whole file; throws ParseError "path: cannot read" if it cannot.
std::string ReadTextFile(const std::string& path);

}  // namespace camera
