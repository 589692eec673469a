// Power status, its observers, and shutdown.
#include "power.h"

#include <MCOOP.h>
#include <OPENR/OPENRMessages.h>

#include "aperios/kernel.h"
#include "joints.h"

namespace openr {
namespace body {

namespace {

const longword POWERED = orsbBATTERY_CONNECTED | orsbOPEN_R_POWER_GOOD;

}  // namespace

Power::Power()
    : m_status(POWERED, obsbINITIALIZED | obsbDISCHARGING, 100, 3000, 1300, 7400, -1000, 0, 3) {}

// The motor power bit is the servos' own state (Joints), not a copy of it.
OPowerStatus Power::Status() const {
    OPowerStatus status;
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        status = m_status;
    }
    if (ProcessJoints().MotorPower()) {
        status.robotStatus |= orsbMOTOR_POWER;
    } else {
        status.robotStatus &= ~orsbMOTOR_POWER;
    }
    return status;
}

void Power::SetMotorPower(bool on) { ProcessJoints().SetMotorPower(on); }

void Power::Observe(const OPowerStatus& mask, const OServiceEntry& entry) {
    std::lock_guard<std::mutex> lock(m_mutex);
    for (Observer& o : m_observers) {
        if (o.entry == entry) {
            o.mask = mask;
            return;
        }
    }
    m_observers.push_back(Observer{mask, entry});
}

bool Power::Unobserve(const OServiceEntry& entry) {
    std::lock_guard<std::mutex> lock(m_mutex);
    for (auto it = m_observers.begin(); it != m_observers.end(); ++it) {
        if (it->entry == entry) {
            m_observers.erase(it);
            return true;
        }
    }
    return false;
}

void Power::SetRobotStatus(longword bits, bool on) {
    std::vector<OServiceEntry> notify;
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        longword before = m_status.robotStatus;
        m_status.robotStatus = on ? (before | bits) : (before & ~bits);
        longword changed = before ^ m_status.robotStatus;
        if (changed == 0) return;
        for (const Observer& o : m_observers) {
            if (o.mask.robotStatus & changed) notify.push_back(o.entry);
        }
    }
    OPowerStatusMessage msg(Status());
    for (const OServiceEntry& e : notify) Send(e.oid, e.selector, &msg, sizeof(msg));
}

void Power::RequestShutdown(const OBootCondition&) {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_shutdown = true;
    }
    if (aperios::Kernel* k = aperios::ActiveKernel()) k->RequestStop();
}

bool Power::ShutdownRequested() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_shutdown;
}

Power& ProcessPower() {
    static Power power;
    return power;
}

}  // namespace body
}  // namespace openr
