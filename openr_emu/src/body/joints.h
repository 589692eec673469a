// The ERS-210's Joint2 servos: gains, motor power, commanded and measured
// angles. Lives in libOPENR, where the OPENR:: joint calls reach it; the
// virtual robot's effector commands it and steps it every 8 ms frame.
//
// The servo model, simple on purpose: gains are zero at boot (every joint is
// limp); a joint is driven once its gain is enabled and set (EnableJointGain,
// then SetJointGain or SetDefaultJointGain), with the motors powered. A
// driven joint tracks its target as a first-order lag whose time constant is
// SERVO_TAU_US at the joint's default P gain and scales as 1/P; a limp joint
// stays where it is (there is no gravity model yet) unless moved by hand.
#pragma once

#include <OPENR/ODataFormats.h>
#include <OPENR/OStatus.h>

#include <mutex>
#include <vector>

#include "ers210_primitives.h"

namespace openr {
namespace body {

// The lag of a joint at its default P gain, in microseconds.
constexpr double SERVO_TAU_US = 24000.0;

struct JointState {
    bool gain_enabled = false;
    bool driven = false;  // enabled and given a nonzero P gain
    JointGains gains{};
    JointGains defaults{};
    bool commanded = false;
    slongword target = 0;   // µrad
    double measured = 0.0;  // µrad
};

class Joints {
public:
    explicit Joints(PrimitiveTable table);

    // Each takes one Joint2 primitive ID; oINVALID_PRIMITIVE_ID otherwise.
    OStatus Enable(OPrimitiveID id);
    OStatus Disable(OPrimitiveID id);
    OStatus SetGain(OPrimitiveID id, const JointGains& gains);  // oGAIN_DISABLED if not enabled
    OStatus RegisterDefault(OPrimitiveID id, const JointGains& gains);
    OStatus SetDefault(OPrimitiveID id);
    OStatus GetGain(OPrimitiveID id, JointGains* gains) const;
    OStatus GetDefault(OPrimitiveID id, JointGains* gains) const;
    OStatus Value(OPrimitiveID id, OJointValue* value) const;
    bool IsJoint(OPrimitiveID id) const;
    bool IsCommanded(OPrimitiveID id) const;

    void SetMotorPower(bool on);
    bool MotorPower() const;
    // A new target from the effector (already clipped to the limits).
    void Command(OPrimitiveID id, slongword target);
    // A hand moving a limp joint; a driven joint resists and stays.
    void MoveByHand(OPrimitiveID id, slongword angle);
    // Advances every servo by dt microseconds.
    void Step(double dt_us);

private:
    JointState* Find(OPrimitiveID id);
    const JointState* Find(OPrimitiveID id) const;

    PrimitiveTable m_table;
    mutable std::mutex m_mutex;
    std::vector<JointState> m_states;  // by table index
    bool m_power = true;
};

// The process's joints (one robot per process).
Joints& ProcessJoints();

}  // namespace body
}  // namespace openr
