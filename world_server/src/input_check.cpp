// The checks of a robot's messages against the ERS-210; the limits are in input_check.h.
#include "world/input_check.h"

#include <bitset>
#include <cmath>
#include <cstdio>

namespace world {

namespace {

std::string Number(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%g", value);
    return buffer;
}

}  // namespace

std::optional<std::string> CheckRobotName(const std::string& name) {
    if (name.empty()) return std::string("the robot's name is empty");
    if (name.size() > MAX_NAME_LENGTH) {
        return "the robot's name is " + std::to_string(name.size()) + " bytes, over " +
               std::to_string(MAX_NAME_LENGTH);
    }
    for (const char c : name) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                        c == '-' || c == '_' || c == '.';
        if (!ok) {
            char code[8];
            std::snprintf(code, sizeof(code), "0x%02x", static_cast<unsigned char>(c));
            return std::string("the robot's name holds byte ") + code +
                   "; names are letters, digits, '-', '_' and '.'";
        }
    }
    return std::nullopt;
}

std::optional<std::string> CheckRobotTick(const RobotTick& tick, double x_mm, double y_mm) {
    if (tick.joints.size() > MAX_WIRE_JOINTS) {
        return "RobotTick: " + std::to_string(tick.joints.size()) + " joints, the ERS-210 has " +
               std::to_string(MAX_WIRE_JOINTS);
    }
    std::bitset<MAX_WIRE_JOINTS> seen;
    for (const JointAngle& joint : tick.joints) {
        if (joint.id >= MAX_WIRE_JOINTS) {
            return "RobotTick: joint id " + std::to_string(joint.id) +
                   ", the ERS-210's are 0 to " + std::to_string(MAX_WIRE_JOINTS - 1);
        }
        if (seen[joint.id]) return "RobotTick: joint id " + std::to_string(joint.id) + " twice";
        seen[joint.id] = true;
        if (std::fabs(joint.microrad * 1e-6) > MAX_JOINT_ANGLE_RAD) {
            return "RobotTick: joint " + std::to_string(joint.id) + " at " +
                   std::to_string(joint.microrad) + " µrad, beyond any ERS-210 joint";
        }
    }
    if (tick.contacts.size() > MAX_WIRE_CONTACTS) {
        return "RobotTick: " + std::to_string(tick.contacts.size()) + " contact points, at most " +
               std::to_string(MAX_WIRE_CONTACTS);
    }
    // Squared lengths against squared limits: this runs for every robot in every tick.
    const auto longer = [](double a, double b, double limit) { return a * a + b * b > limit * limit; };
    for (const WireContact& c : tick.contacts) {
        if (longer(c.x - x_mm, c.y - y_mm, MAX_CONTACT_REACH_MM) ||
            std::fabs(c.z) > MAX_CONTACT_REACH_MM) {
            return "RobotTick: a contact point at " + Number(c.x) + ", " + Number(c.y) + ", " +
                   Number(c.z) + " mm, more than " + Number(MAX_CONTACT_REACH_MM) +
                   " mm from the body";
        }
        if (longer(c.vx, c.vy, MAX_CONTACT_SPEED_MM_S)) {
            return "RobotTick: a contact point moving at " + Number(std::hypot(c.vx, c.vy)) +
                   " mm/s, over " + Number(MAX_CONTACT_SPEED_MM_S);
        }
    }
    if (longer(tick.dx, tick.dy, MAX_WIRE_MOVE_MM)) {
        return "RobotTick: a move of " + Number(tick.dx) + ", " + Number(tick.dy) +
               " mm in one tick, over " + Number(MAX_WIRE_MOVE_MM);
    }
    if (std::fabs(tick.dtheta) > MAX_WIRE_TURN_RAD) {
        return "RobotTick: a turn of " + Number(tick.dtheta) + " rad in one tick, over " +
               Number(MAX_WIRE_TURN_RAD);
    }
    const Attitude& a = tick.attitude;
    if (a.height < -MAX_BODY_HEIGHT_MM || a.height > MAX_BODY_HEIGHT_MM ||
        std::fabs(a.pitch) > MAX_BODY_TILT_RAD || std::fabs(a.roll) > MAX_BODY_TILT_RAD) {
        return "RobotTick: attitude height " + Number(a.height) + " mm, pitch " + Number(a.pitch) +
               ", roll " + Number(a.roll) + " rad, not a body's";
    }
    return std::nullopt;
}

}  // namespace world
