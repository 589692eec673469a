// The Joint2 servos.
#include "joints.h"

#include <cmath>

namespace openr {
namespace body {

Joints::Joints(PrimitiveTable table) : m_table(table), m_states(table.size) {
    for (std::size_t i = 0; i < table.size; ++i) {
        if (table[i].has_gains) m_states[i].defaults = table[i].gains;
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
    return oSUCCESS;
}

OStatus Joints::SetGain(OPrimitiveID id, const JointGains& gains) {
    std::lock_guard<std::mutex> lock(m_mutex);
    JointState* j = Find(id);
    if (j == nullptr) return oINVALID_PRIMITIVE_ID;
    if (!j->gain_enabled) return oGAIN_DISABLED;
    j->gains = gains;
    j->driven = gains.p > 0;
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
    // The drive a P controller would give, in the servo's ±511 duty range.
    double duty = j->driven && m_power ? (j->target - j->measured) * j->gains.p / 20000.0 : 0.0;
    value->pwmDuty = static_cast<sword>(duty > 511 ? 511 : duty < -511 ? -511 : duty);
    value->refValue = j->commanded ? j->target : measured;
    value->refSignal = 0;
    value->padding[0] = 0;
    return oSUCCESS;
}

void Joints::SetMotorPower(bool on) {
    std::lock_guard<std::mutex> lock(m_mutex);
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
    JointState* j = Find(id);
    if (j != nullptr && !(j->driven && m_power)) j->measured = angle;
}

void Joints::Step(double dt_us) {
    std::lock_guard<std::mutex> lock(m_mutex);
    if (!m_power) return;
    for (std::size_t i = 0; i < m_states.size(); ++i) {
        JointState& j = m_states[i];
        if (!j.driven || !j.commanded || !m_table[i].has_gains) continue;
        double tau = SERVO_TAU_US * m_table[i].gains.p / j.gains.p;
        double alpha = 1.0 - std::exp(-dt_us / tau);
        j.measured += (j.target - j.measured) * alpha;
    }
}

Joints& ProcessJoints() {
    static Joints joints(Ers210Primitives());
    return joints;
}

}  // namespace body
}  // namespace openr
