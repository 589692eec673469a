// state.h: the mutable state of the world, apart from its description
// (FieldSpec in field.h): the tick, the ball, the robots' bodies and the
// match's counters. Step (step.h) is the only thing that advances it; the
// server may edit it between steps (placing robots, freezing them), as a
// referee would.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace world {

// The ERS-210's body as a rectangle on the field plane, from Sony's Model
// Information for ERS-210, 1.1.2 Measurements of External Appearance: 289 mm
// long and 152 mm wide seen from above, standing, legs and head included.
inline constexpr double ERS210_BODY_LENGTH = 289.0;
inline constexpr double ERS210_BODY_WIDTH = 152.0;

// Red defends the goal at -x, blue the goal at +x.
enum class Team : std::uint8_t { Red = 0, Blue = 1 };

struct Ball {
    double x = 0.0, y = 0.0;    // centre, mm
    double vx = 0.0, vy = 0.0;  // mm/s
};

// One robot's body on the field. The pose is the centre of its rectangle;
// heading is the direction its head points (its own +x).
struct Robot {
    int id = 0;  // the server's name for it; unique in a world
    std::string name;
    Team team = Team::Red;
    double x = 0.0, y = 0.0, heading = 0.0;
    double length = ERS210_BODY_LENGTH;  // along its heading
    double width = ERS210_BODY_WIDTH;
    // A frozen robot ignores its input but still stands in the way (a
    // penalised robot held by the referee); a robot off the field is not
    // simulated at all: it neither moves nor touches anything.
    bool frozen = false;
    bool off_field = false;
    // Whether it touched the ball in the last tick; a new touch counts only
    // when this was false.
    bool touching_ball = false;
    // Set by Step: whether this tick's move was refused (wall or robot).
    bool blocked = false;
    std::uint32_t ball_touches = 0;
    // mm walked: the path through where the body was every half second (WALK_SAMPLE_S), and
    // on from the last of those to where it is now. The legs' sway within a step (the body
    // rocks some 10 mm to and fro each 8 ms frame while it walks) is not walking.
    double distance_walked = 0.0;
    // The last half-second mark: where the body was, the distance to it; unset until the
    // robot's first move, and again after it is placed (a placing is not walking).
    bool walk_marked = false;
    double walk_mark_x = 0.0, walk_mark_y = 0.0;
    double walked_to_mark = 0.0;
};

// How often the distance walked takes the body's place (s).
constexpr double WALK_SAMPLE_S = 0.5;

struct WorldState {
    std::uint64_t tick = 0;  // ticks stepped so far
    Ball ball;
    std::vector<Robot> robots;        // in the order inputs are given to Step
    std::uint32_t score[2] = {0, 0};  // indexed by Team
    int last_touch_id = -1;           // the id of the robot that touched the ball last, or -1
};

// The robot with this id, or nullptr.
Robot* FindRobot(WorldState& state, int id);
const Robot* FindRobot(const WorldState& state, int id);

// FNV-1a (64 bit) over the exact bytes of every field of the state, in a fixed
// order (tick, ball, score, last touch, then each robot's fields in
// declaration order, name as length and bytes). Equal states give equal
// hashes; it is the determinism test's fingerprint.
std::uint64_t HashWorldState(const WorldState& state);

}  // namespace world
