// step.h: advancing the world by one tick.
//
// The rules, after the paper (robots reduced to translation and rotation on
// the field plane; rectangles that stop on contact; the ball reflected with
// coefficient 0.5; the kick's distance random):
//
// 1. Robots. Each robot on the field and not frozen proposes its pose moved by
//    its input (displacement in its own frame, applied at its old heading,
//    then its turn). A proposal that overlaps a wall or a goal post is refused;
//    then, until nothing changes, two robots whose poses overlap and did not
//    overlap before the tick both have their proposals refused. A refused
//    robot stays where it was, turn included: "a robot that collides with a
//    robot or a wall moves no further". The rule does not depend on the
//    robots' order. Robots placed overlapping may still move (apart or not).
//    A move is first bounded by what legs can do in a tick (max_robot_speed
//    and max_robot_turn_rate times tick_s; the rest of it is lost, as a paw
//    slips) and then swept: every pose along it, in steps of a quarter of the
//    body's width, is checked against walls and posts, so that no move passes
//    through a wall, and the body's centre must stay inside the walls.
// 2. Kicks. Each contact point (paw, head) that overlaps the ball while its
//    speed along the normal towards the ball exceeds the ball's sends the ball
//    off along that normal (gain and angle drawn from the Rng, FieldSpec's
//    kick_* parameters). Robots in order, points in list order; one draw of
//    gain and angle per kick.
// 3. The ball rolls: its speed drops by ball_deceleration * tick_s, to rest.
//    It moves in sub-steps short enough not to pass through a wall, bouncing
//    off walls and posts (the normal speed times -restitution) and off robot
//    rectangles (the same, relative to the robot's own motion at the point of
//    contact, so a walking robot pushes the ball ahead). Walls have the last
//    word: a ball that a robot squeezes against a wall stays on its side of
//    the wall and overlaps the robot instead (robots never stop for the ball).
// 4. Goal: the ball fully over a goal line between the posts: the attacking
//    team scores and the ball goes back to the centre spot at rest (the
//    league's kick-off replacement; robots stay where they are, for the
//    server's referee to place).
// 5. Out of field (the league's "ball leaving the field", simplified): the ball
//    fully over a side line, or over an end line outside the goal, goes back
//    at rest `throw_in_inset` inside the line it crossed, at its position
//    along that line clamped to the field, and no further than the inset from
//    a corner.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "world/field.h"
#include "world/rng.h"
#include "world/state.h"

namespace world {

// A part of a robot that can touch the ball: a paw or the head, as a circle on
// the field plane, in the robot's own frame after this tick's move (x forward,
// y to its left, mm) with its velocity relative to the body (mm/s). The body
// model of the emulator computes them from the joints.
struct ContactPoint {
    double x = 0.0, y = 0.0;
    double vx = 0.0, vy = 0.0;
    double radius = 20.0;
};

// What one robot gives the world for one tick: the body's displacement its
// legs made in this tick, in its own frame (dx forward, dy left, mm; dtheta
// counter-clockwise, rad), and its contact points.
struct RobotInput {
    double dx = 0.0, dy = 0.0, dtheta = 0.0;
    std::vector<ContactPoint> contacts;
};

enum class BallOut : std::uint8_t { None, SideLine, EndLine };

// What happened in one tick, for the server and its referee.
struct StepEvents {
    bool goal = false;
    Team scorer = Team::Red;  // valid when goal
    BallOut out = BallOut::None;
    int kicks = 0;  // kicks this tick
};

// Advances the world by one tick (spec.tick_s). inputs[i] is robot i's input
// (state.robots' order); robots without one (inputs shorter) stand still and
// extra inputs are ignored. rng is drawn only on kicks.
StepEvents Step(const FieldSpec& spec, WorldState& state, const std::vector<RobotInput>& inputs,
                Rng& rng);

// The same, with the geometry already built from spec (the server builds it once).
StepEvents Step(const FieldSpec& spec, const FieldGeometry& geometry, WorldState& state,
                const std::vector<RobotInput>& inputs, Rng& rng);

// Why a robot of this size cannot be put at this pose by a referee's hand (aibo-world --place,
// a match file's start, the monitor's drag): a coordinate that is not a finite number, the
// body's centre outside the walls, or the body overlapping a wall or a goal post. nullopt
// where it may stand.
std::optional<std::string> RobotPlacementError(const FieldSpec& spec, const FieldGeometry& geometry,
                                               double x, double y, double heading,
                                               double length = ERS210_BODY_LENGTH,
                                               double width = ERS210_BODY_WIDTH);
// The same for the ball at rest: it must lie on the field, not wholly over a line (the referee
// would at once score it as a goal or throw it in), and not on a post.
std::optional<std::string> BallPlacementError(const FieldSpec& spec, const FieldGeometry& geometry,
                                              double x, double y);

}  // namespace world
