// The ERS-210's Joint2 servos: gains, motor power, commanded and measured
// angles. Lives in libOPENR, where the OPENR:: joint calls reach it; the
// virtual robot's effector commands it and steps it every 8 ms frame.
//
// The servo model (docs/servo.md has the derivation and the figures). Each
// joint is a second-order plant, a geared motor with inertia and viscous
// friction, driven by a discrete PID controller that works in the servo's
// own units: the error in radians, the drive as a PWM duty in -511..511
// (what OJointValue::pwmDuty reports). The controller and the plant run at
// sub-steps of the frame (1 ms or finer). Its terms:
//   P  duty proportional to the error;
//   I  duty proportional to the error's integral, accumulated only while the
//      error is within INTEGRAL_BAND_RAD and the drive is not saturated (so
//      a large step does not wind it up); it removes the steady error a
//      constant load (gravity) leaves under P alone;
//   D  duty proportional to the measured speed, opposing it (on the
//      measurement, not the error, so a new command gives no kick).
// Gain g with shift s gives the coefficient g x 2^(s0 - s) x scale, s0 being
// the standard shift (§2.3: the shifts are fixed, 0x0E/0x02/0x0F, so in
// practice the coefficient is the gain times the scale). The plant of each
// joint is calibrated from its standard gains so that they give the response
// the first model had: a critically damped joint whose lag behind a ramp is
// SERVO_TAU_US (24 ms), that lag scaling as 1/P; more D damps overshoot,
// less D allows it, I removes a load's steady error.
//
// Gravity (the body taken as level, the ground's contact ignored) pulls the
// head tilt towards hanging down and the legs' J1/J2 towards the pose where
// the leg's centre of mass lies lowest; the torque comes from the leg
// geometry (ers210_geometry.h). A limp joint (gain disabled, zero P, or motor
// power off) sinks under it until static friction holds it or it reaches a
// mechanical stop; a driven joint holds against it with a small error that
// I removes. Gains are zero at boot: every joint starts limp.
#pragma once

#include <OPENR/ODataFormats.h>
#include <OPENR/OStatus.h>

#include <mutex>
#include <vector>

#include "ers210_primitives.h"

namespace openr {
namespace body {

// The lag of a joint behind a ramp at its default gains, in microseconds.
constexpr double SERVO_TAU_US = 24000.0;
// The PWM duty range's bound: the drive saturates here (a torque limit).
constexpr double SERVO_MAX_DUTY = 511.0;
// The integral accumulates only while |error| is below this (5 degrees).
constexpr double INTEGRAL_BAND_RAD = 0.0872664626;

// How a joint's plant responds, derived once from its standard gains.
struct ServoPlant {
    double accel_per_duty = 0.0;  // rad/s^2 per duty unit
    double damping = 0.0;         // 1/s: viscous friction, gears and back-EMF
};

struct JointState {
    bool gain_enabled = false;
    bool driven = false;  // enabled and given a nonzero P gain
    JointGains gains{};
    JointGains defaults{};
    bool commanded = false;
    slongword target = 0;   // µrad
    double measured = 0.0;  // µrad
    double velocity = 0.0;  // rad/s
    double integral = 0.0;  // rad s: the I term's accumulated error
    double duty = 0.0;      // the last drive, -511..511
    double load = 0.0;      // the last external (gravity) torque, in duty units
    ServoPlant plant{};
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
    // A hand moving a limp joint (to within its mechanical stops, at rest);
    // a driven joint resists and stays.
    void MoveByHand(OPrimitiveID id, slongword angle);
    // Turns gravity on or off (on by default); off, a limp joint stays put.
    void SetGravity(bool on);
    // Advances every servo by dt microseconds.
    void Step(double dt_us);

private:
    JointState* Find(OPrimitiveID id);
    const JointState* Find(OPrimitiveID id) const;
    // Fills every joint's load with the gravity torque at the measured pose.
    void GravityLoads();
    void StepJoint(size_t index, double dt_s);

    PrimitiveTable m_table;
    mutable std::mutex m_mutex;
    std::vector<JointState> m_states;  // by table index
    bool m_power = true;
    bool m_gravity = true;
    int m_head_tilt = -1;  // table index, -1 if the table has none
    int m_legs[4][3] = {{-1, -1, -1}, {-1, -1, -1}, {-1, -1, -1}, {-1, -1, -1}};  // Leg order
};

// The process's joints (one robot per process).
Joints& ProcessJoints();

}  // namespace body
}  // namespace openr
