// What the world accepts from a robot: every field of a Hello and of a RobotTick checked
// against the ERS-210 the world simulates, before any of it reaches the world's state or
// another robot's WorldTick. A message that passes the decoder (well-formed frames, finite
// reals) can still describe a body no ERS-210 has: 13089 joints, a joint id the model lacks,
// a leg that moves the body 100 m in one tick. Such a message is a broken or hostile client;
// the world closes that one session and names the peer and robot in its log.
//
// The limits are the model's, generous by an order of magnitude where a real robot's
// figures are uncertain, so that no robot the emulator runs comes near them.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "world/protocol.h"

namespace world {

// Joint ids the ERS-210 sends (world_host.h: 0..14, head then legs), each at most once.
constexpr size_t MAX_WIRE_JOINTS = 15;
// No ERS-210 joint turns further than this from its zero (the knees reach about 2.6 rad).
constexpr double MAX_JOINT_ANGLE_RAD = 3.2;
// Four paws, the head and the chin are all the points that can touch the ball; twice that.
constexpr size_t MAX_WIRE_CONTACTS = 12;
// A contact point further than this from the body's centre is not on an ERS-210.
constexpr double MAX_CONTACT_REACH_MM = 500.0;
// Faster than any part of a robot can swing (mm/s); a kick multiplies it by at most 2.
constexpr double MAX_CONTACT_SPEED_MM_S = 10000.0;
// A move in one 8 ms tick beyond these is no gait at all (100 mm: 12.5 m/s); the world
// clamps the moves it accepts to FieldSpec::max_robot_speed (step.h).
constexpr double MAX_WIRE_MOVE_MM = 100.0;
constexpr double MAX_WIRE_TURN_RAD = 1.0;
// The trunk's height above the carpet and its tilt.
constexpr double MAX_BODY_HEIGHT_MM = 500.0;
constexpr double MAX_BODY_TILT_RAD = 3.15;

// Whether a robot's name may be used: 1 to MAX_NAME_LENGTH letters, digits, '-', '_' or
// '.', so that it cannot break a log line, the summary or a match file. nullopt when it
// may, else why not.
std::optional<std::string> CheckRobotName(const std::string& name);

// Whether a RobotTick describes an ERS-210: the joint list, the contacts, the move and the
// attitude within the limits above. Contacts are compared with the robot's pose before the
// move (x_mm, y_mm). The tick number is the clock's to judge. nullopt when it does, else a
// sentence naming the field, e.g. "RobotTick: 13089 joints, the ERS-210 has 15".
std::optional<std::string> CheckRobotTick(const RobotTick& tick, double x_mm, double y_mm);

}  // namespace world
