// The Joint2 servos: a PID controller driving a second-order plant per
// joint, gravity on the head tilt and the legs' J1/J2, static friction on
// limp joints, mechanical stops.
#include "joints.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "ers210_geometry.h"

namespace openr {
namespace body {

namespace {

constexpr double TAU_S = SERVO_TAU_US * 1e-6;
// Critically damped at the standard gains: no overshoot, the fastest such
// response. A second-order joint's lag behind a ramp is 2 zeta / omega_n,
// so omega_n follows from the lag the first model had.
constexpr double ZETA = 1.0;
constexpr double OMEGA_N = 2.0 * ZETA / TAU_S;  // 83 rad/s

// Duty per radian of error per unit of P gain: 1/20000 per microradian, the
// scale OJointValue::pwmDuty had before (a 1 degree error at the head pan's
// P of 0x0D asks for 11 of the 511 duty units).
constexpr double KP_PER_GAIN = 50.0;
// Duty per rad/s of measured speed per unit of D gain. The plant's own
// viscous friction and D share the damping; this scale gives the joint with
// the most D for its P in §2.3 (tail tilt, D/P = 0x11/0x07) 90 % of its
// damping from D, the head pan 31 %, a leg's J1 13 %. So D = 0 leaves the
// head pan at zeta 0.69 (5 % overshoot), and a joint never needs negative
// friction to meet its calibration.
constexpr double MAX_D_OVER_P = 17.0 / 7.0;
constexpr double D_SHARE_OF_MAX = 0.9;
constexpr double KD_PER_GAIN = D_SHARE_OF_MAX * 2.0 * ZETA / (MAX_D_OVER_P * OMEGA_N) * KP_PER_GAIN;
// Duty per rad s of integrated error per unit of I gain: the head pan's
// standard gains (P 0x0D, I 0x08) close an error by integration with a time
// constant P/I of 0.1 s, the head tilt's 0.078 s, a leg's J1 0.34 s (slower
// than that and the I term's slow tail outlasts the step; faster, it rings).
constexpr double KI_PER_GAIN = 13.0 * KP_PER_GAIN / (8.0 * 0.1);
// The standard shifts (§2.3). A shift is read as a binary point: each step
// above the standard halves the coefficient.
constexpr int P_SHIFT0 = 0x0E;
constexpr int I_SHIFT0 = 0x02;
constexpr int D_SHIFT0 = 0x0F;

// The smallest damping a plant keeps, as a share of its total at the
// standard gains.
constexpr double MIN_PLANT_DAMPING_SHARE = 0.1;
// Sub-steps: at most 1 ms, and short enough that omega h stays below 0.25
// for the stiffest P a program sets (the damping is integrated implicitly,
// so any D is stable).
constexpr double MAX_SUBSTEP_S = 0.001;
constexpr double MAX_OMEGA_H = 0.25;
constexpr int MAX_SUBSTEPS = 1024;

// Gravity, in duty units. The Model Information gives no masses or motor
// torques, so the loads are set by what they should do: a driven joint at
// its standard gains sags by about 1-2 degrees before I takes the error
// away; a limp leg swings down from horizontal in about a second.
// Holding the head level (its mass centre forward of the tilt axis):
constexpr double HEAD_GRAVITY_DUTY = 20.0;
// Per millimetre of horizontal lever of a leg's mass centre: a straight
// leg held horizontal (lever 69 mm) takes 25 duty units.
constexpr double LEG_GRAVITY_DUTY_PER_MM = 25.0 / 69.0;
// Static and sliding friction of a limp joint's gears. A limp joint slower
// than STICK_SPEED whose load is below the static friction sticks; a moving
// one is braked by the sliding friction. So a limp leg comes to rest within
// about 12 degrees of hanging (where its load has fallen to about 4.3 of the
// 25 duty units a horizontal leg takes) and the limp head once it has sunk
// below about -78 degrees. A driven joint's controller is taken to overcome
// friction (real servos dither), so it acts on limp joints only.
constexpr double STATIC_FRICTION_DUTY = 5.0;
constexpr double SLIDING_FRICTION_DUTY = 4.0;
constexpr double STICK_SPEED = 0.02;  // rad/s, about 1 degree a second

const char* const HEAD_TILT = "PRM:/r1/c1-Joint2:j1";
// The three Joint2 locators of each leg, in Leg order (r2, r3, r4, r5).
const char* const LEG_JOINTS[4][3] = {
    {"PRM:/r2/c1-Joint2:j1", "PRM:/r2/c1/c2-Joint2:j2", "PRM:/r2/c1/c2/c3-Joint2:j3"},
    {"PRM:/r3/c1-Joint2:j1", "PRM:/r3/c1/c2-Joint2:j2", "PRM:/r3/c1/c2/c3-Joint2:j3"},
    {"PRM:/r4/c1-Joint2:j1", "PRM:/r4/c1/c2-Joint2:j2", "PRM:/r4/c1/c2/c3-Joint2:j3"},
    {"PRM:/r5/c1-Joint2:j1", "PRM:/r5/c1/c2-Joint2:j2", "PRM:/r5/c1/c2/c3-Joint2:j3"},
};

// Gain times 2^(shift0 - shift); an absurd shift saturates rather than
// overflowing.
double Coefficient(word gain, word shift, int shift0) {
    int exponent = std::clamp(shift0 - static_cast<int>(shift), -30, 30);
    return std::ldexp(static_cast<double>(gain), exponent);
}

ServoPlant PlantFor(const JointGains& standard) {
    ServoPlant plant;
    double kp0 = Coefficient(standard.p, standard.p_shift, P_SHIFT0) * KP_PER_GAIN;
    if (kp0 <= 0.0) return plant;
    double kd0 = Coefficient(standard.d, standard.d_shift, D_SHIFT0) * KD_PER_GAIN;
    plant.accel_per_duty = OMEGA_N * OMEGA_N / kp0;
    double total = 2.0 * ZETA * OMEGA_N;
    plant.damping = std::max(total - plant.accel_per_duty * kd0, MIN_PLANT_DAMPING_SHARE * total);
    return plant;
}

// The height of a leg's mass centre in the body frame, in millimetres: the
// upper and lower links taken as equal uniform rods, so the centre lies at
// (mount + 2 knee + paw) / 4.
double LegMassHeight(Leg leg, double j1, double j2, double j3) {
    static const Ers210Geometry KNEES = [] {
        Ers210Geometry g = Ers210();
        for (LegLinks* links : {&g.fore, &g.hind}) {
            links->lower_forward = 0.0;
            links->lower_outward = 0.0;
            links->lower_up = 0.0;
        }
        return g;
    }();
    const Ers210Geometry& geometry = Ers210();
    bool fore = leg == Leg::LEFT_FORE || leg == Leg::RIGHT_FORE;
    double mount = (fore ? geometry.fore : geometry.hind).mount.z;
    double knee = LegForward(KNEES, leg, j1, j2, j3).z;
    double paw = LegForward(geometry, leg, j1, j2, j3).z;
    return (mount + 2.0 * knee + paw) / 4.0;
}

double Sign(double x) { return x > 0.0 ? 1.0 : x < 0.0 ? -1.0 : 0.0; }

}  // namespace

Joints::Joints(PrimitiveTable table) : m_table(table), m_states(table.size) {
    for (std::size_t i = 0; i < table.size; ++i) {
        if (table[i].has_gains) {
            m_states[i].defaults = table[i].gains;
            m_states[i].plant = PlantFor(table[i].gains);
        }
    }
    auto joint_index = [&](const char* locator) {
        int index = FindPrimitive(table, locator);
        return index >= 0 && table[index].type == oprimitiveJOINT2 && table[index].has_gains ? index
                                                                                             : -1;
    };
    m_head_tilt = joint_index(HEAD_TILT);
    for (int leg = 0; leg < 4; ++leg) {
        for (int j = 0; j < 3; ++j) m_legs[leg][j] = joint_index(LEG_JOINTS[leg][j]);
    }
}

JointState* Joints::Find(OPrimitiveID id) {
    int index = IndexOfPrimitiveID(m_table, id);
    if (index < 0 || m_table[index].type != oprimitiveJOINT2) return nullptr;
    return &m_states[index];
}

const JointState* Joints::Find(OPrimitiveID id) const {
    return const_cast<Joints*>(this)->Find(id);
}

bool Joints::IsJoint(OPrimitiveID id) const { return Find(id) != nullptr; }

bool Joints::IsCommanded(OPrimitiveID id) const {
    std::lock_guard<std::mutex> lock(m_mutex);
    const JointState* j = Find(id);
    return j != nullptr && j->commanded;
}

OStatus Joints::Enable(OPrimitiveID id) {
    std::lock_guard<std::mutex> lock(m_mutex);
    JointState* j = Find(id);
    if (j == nullptr) return oINVALID_PRIMITIVE_ID;
    j->gain_enabled = true;
    return oSUCCESS;
}

OStatus Joints::Disable(OPrimitiveID id) {
    std::lock_guard<std::mutex> lock(m_mutex);
    JointState* j = Find(id);
    if (j == nullptr) return oINVALID_PRIMITIVE_ID;
    j->gain_enabled = false;
    j->driven = false;
    j->gains = JointGains{};
    j->integral = 0.0;
    return oSUCCESS;
}

OStatus Joints::SetGain(OPrimitiveID id, const JointGains& gains) {
    std::lock_guard<std::mutex> lock(m_mutex);
    JointState* j = Find(id);
    if (j == nullptr) return oINVALID_PRIMITIVE_ID;
    if (!j->gain_enabled) return oGAIN_DISABLED;
    bool was_driven = j->driven;
    j->gains = gains;
    j->driven = gains.p > 0;
    // A joint that becomes stiff before any command holds where it is.
    if (j->driven && !was_driven && !j->commanded) {
        j->target = static_cast<slongword>(std::lround(j->measured));
    }
    if (!j->driven) j->integral = 0.0;
    return oSUCCESS;
}

OStatus Joints::RegisterDefault(OPrimitiveID id, const JointGains& gains) {
    std::lock_guard<std::mutex> lock(m_mutex);
    JointState* j = Find(id);
    if (j == nullptr) return oINVALID_PRIMITIVE_ID;
    j->defaults = gains;
    return oSUCCESS;
}

OStatus Joints::SetDefault(OPrimitiveID id) {
    JointGains defaults;
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        const JointState* j = Find(id);
        if (j == nullptr) return oINVALID_PRIMITIVE_ID;
        defaults = j->defaults;
    }
    return SetGain(id, defaults);
}

OStatus Joints::GetGain(OPrimitiveID id, JointGains* gains) const {
    std::lock_guard<std::mutex> lock(m_mutex);
    const JointState* j = Find(id);
    if (j == nullptr) return oINVALID_PRIMITIVE_ID;
    *gains = j->gains;
    return oSUCCESS;
}

OStatus Joints::GetDefault(OPrimitiveID id, JointGains* gains) const {
    std::lock_guard<std::mutex> lock(m_mutex);
    const JointState* j = Find(id);
    if (j == nullptr) return oFAIL;
    *gains = j->defaults;
    return oSUCCESS;
}

OStatus Joints::Value(OPrimitiveID id, OJointValue* value) const {
    std::lock_guard<std::mutex> lock(m_mutex);
    const JointState* j = Find(id);
    if (j == nullptr) return oINVALID_PRIMITIVE_ID;
    slongword measured = static_cast<slongword>(std::lround(j->measured));
    value->value = measured;
    value->signal = 0;
    value->pwmDuty = static_cast<sword>(std::lround(j->duty));
    value->refValue = j->commanded ? j->target : measured;
    value->refSignal = 0;
    value->padding[0] = 0;
    return oSUCCESS;
}

void Joints::SetMotorPower(bool on) {
    std::lock_guard<std::mutex> lock(m_mutex);
    if (on && !m_power) {
        for (JointState& j : m_states) {
            if (j.driven && !j.commanded)
                j.target = static_cast<slongword>(std::lround(j.measured));
        }
    }
    m_power = on;
}

bool Joints::MotorPower() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_power;
}

void Joints::Command(OPrimitiveID id, slongword target) {
    std::lock_guard<std::mutex> lock(m_mutex);
    if (JointState* j = Find(id)) {
        j->target = target;
        j->commanded = true;
    }
}

void Joints::MoveByHand(OPrimitiveID id, slongword angle) {
    std::lock_guard<std::mutex> lock(m_mutex);
    int index = IndexOfPrimitiveID(m_table, id);
    JointState* j = Find(id);
    if (j == nullptr || (j->driven && m_power)) return;
    double to = angle;
    if (m_table[index].has_limits) {
        to = std::clamp(to, static_cast<double>(m_table[index].limits.mechanical_min),
                        static_cast<double>(m_table[index].limits.mechanical_max));
    }
    j->measured = to;
    j->velocity = 0.0;
}

void Joints::SetGravity(bool on) {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_gravity = on;
}

void Joints::GravityLoads() {
    for (JointState& j : m_states) j.load = 0.0;
    if (!m_gravity) return;
    if (m_head_tilt >= 0) {
        // Tilt up is positive; the head's mass centre lies forward of the
        // axis at zero tilt, so its height goes as sin(tilt).
        JointState& tilt = m_states[m_head_tilt];
        tilt.load = -HEAD_GRAVITY_DUTY * std::cos(tilt.measured * 1e-6);
    }
    // The torque about each joint is minus the weight times the derivative
    // of the mass centre's height along that joint.
    const double delta = 1e-4;
    for (int leg = 0; leg < 4; ++leg) {
        const int* idx = m_legs[leg];
        if (idx[0] < 0 || idx[1] < 0 || idx[2] < 0) continue;
        double q[3];
        for (int k = 0; k < 3; ++k) q[k] = m_states[idx[k]].measured * 1e-6;
        for (int k = 0; k < 2; ++k) {  // J1 and J2; the knee is not loaded
            double up[3] = {q[0], q[1], q[2]};
            double down[3] = {q[0], q[1], q[2]};
            up[k] += delta;
            down[k] -= delta;
            Leg which = static_cast<Leg>(leg);
            double slope = (LegMassHeight(which, up[0], up[1], up[2]) -
                            LegMassHeight(which, down[0], down[1], down[2])) /
                           (2.0 * delta);
            m_states[idx[k]].load = -LEG_GRAVITY_DUTY_PER_MM * slope;
        }
    }
}

void Joints::StepJoint(size_t index, double dt_s) {
    JointState& j = m_states[index];
    const PrimitiveSpec& spec = m_table[index];
    const ServoPlant& plant = j.plant;
    if (plant.accel_per_duty <= 0.0) return;
    const bool active = j.driven && m_power;
    double kp = 0.0, ki = 0.0, kd = 0.0;
    if (active) {
        kp = Coefficient(j.gains.p, j.gains.p_shift, P_SHIFT0) * KP_PER_GAIN;
        ki = Coefficient(j.gains.i, j.gains.i_shift, I_SHIFT0) * KI_PER_GAIN;
        kd = Coefficient(j.gains.d, j.gains.d_shift, D_SHIFT0) * KD_PER_GAIN;
    } else {
        j.integral = 0.0;
    }
    const double a = plant.accel_per_duty;
    const double beta = plant.damping;
    const double omega = std::sqrt(a * kp);
    int steps = static_cast<int>(std::ceil(dt_s / MAX_SUBSTEP_S));
    steps = std::max(steps, static_cast<int>(std::ceil(dt_s * omega / MAX_OMEGA_H)));
    steps = std::clamp(steps, 1, MAX_SUBSTEPS);
    const double h = dt_s / steps;
    const double target = j.target * 1e-6;
    const double load = j.load;
    const double integral_max = ki > 0.0 ? SERVO_MAX_DUTY / ki : 0.0;
    double theta = j.measured * 1e-6;
    double v = j.velocity;
    double u = 0.0;
    for (int s = 0; s < steps; ++s) {
        double v_new;
        if (active) {
            // The D term and the friction are taken at the new speed
            // (implicit), the rest at the start of the sub-step.
            double e = target - theta;
            double u0 = kp * e + ki * j.integral;
            v_new = (v + h * a * (u0 + load)) / (1.0 + h * (beta + a * kd));
            u = u0 - kd * v_new;
            bool saturated = std::fabs(u) > SERVO_MAX_DUTY;
            if (saturated) {
                u = std::copysign(SERVO_MAX_DUTY, u);
                v_new = (v + h * a * (u + load)) / (1.0 + h * beta);
            } else if (std::fabs(e) < INTEGRAL_BAND_RAD) {
                j.integral = std::clamp(j.integral + e * h, -integral_max, integral_max);
            }
        } else if (std::fabs(v) < STICK_SPEED && std::fabs(load) <= STATIC_FRICTION_DUTY) {
            v_new = 0.0;  // static friction holds it
        } else {
            double direction = v != 0.0 ? Sign(v) : Sign(load);
            v_new = (v + h * a * (load - SLIDING_FRICTION_DUTY * direction)) / (1.0 + h * beta);
            if (v != 0.0 && v_new * v < 0.0) v_new = 0.0;  // friction stops it, no reversal
        }
        v = v_new;
        theta += h * v;
        if (spec.has_limits) {
            double lo = spec.limits.mechanical_min * 1e-6;
            double hi = spec.limits.mechanical_max * 1e-6;
            if (theta < lo) {
                theta = lo;
                v = std::max(v, 0.0);
            } else if (theta > hi) {
                theta = hi;
                v = std::min(v, 0.0);
            }
        }
    }
    j.measured = theta * 1e6;
    j.velocity = v;
    j.duty = active ? u : 0.0;
}

void Joints::Step(double dt_us) {
    std::lock_guard<std::mutex> lock(m_mutex);
    GravityLoads();
    for (std::size_t i = 0; i < m_states.size(); ++i) StepJoint(i, dt_us * 1e-6);
}

Joints& ProcessJoints() {
    static Joints joints(Ers210Primitives());
    return joints;
}

}  // namespace body
}  // namespace openr
