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

// A field watched for every change, never, or for reaching a value.
template <class T>
bool Reached(T watch, T every_change, T not_notify, T before, T after) {
    if (before == after || watch == not_notify) return false;
    if (watch == every_change) return true;
    return (before > watch && after <= watch) || (before < watch && after >= watch);
}

}  // namespace

bool PowerStatusNotifies(const OPowerStatus& watch, const OPowerStatus& before,
                         const OPowerStatus& after) {
    if (watch.robotStatus & (before.robotStatus ^ after.robotStatus)) return true;
    if (watch.batteryStatus & (before.batteryStatus ^ after.batteryStatus)) return true;
    return Reached<word>(watch.remainingCapacity, opsoREMAINING_CAPACITY_NOTIFY_EVERY_CHANGE,
                         opsoREMAINING_CAPACITY_NOT_NOTIFY, before.remainingCapacity,
                         after.remainingCapacity) ||
           Reached<word>(watch.temperature, opsoTEMPERATURE_NOTIFY_EVERY_CHANGE,
                         opsoTEMPERATURE_NOT_NOTIFY, before.temperature, after.temperature) ||
           Reached<sbyte>(watch.timeDif, opsoTIME_DIF_NOTIFY_EVERY_CHANGE,
                          opsoTIME_DIF_NOT_NOTIFY, before.timeDif, after.timeDif) ||
           Reached<byte>(watch.volume, opsoVOLUME_NOTIFY_EVERY_CHANGE, opsoVOLUME_NOT_NOTIFY,
                         before.volume, after.volume);
}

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

void Power::SetMotorPower(bool on) {
    OPowerStatus before = Status();
    ProcessJoints().SetMotorPower(on);
    NotifyChange(before);
}

void Power::Observe(const OPowerStatus& mask, const OServiceEntry& entry) {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        bool known = false;
        for (Observer& o : m_observers) {
            if (o.entry == entry) {
                o.mask = mask;
                known = true;
            }
        }
        if (!known) m_observers.push_back(Observer{mask, entry});
    }
    // The robot answers an observation with the status as it is (Tekkotsu waits for it).
    OPowerStatusMessage msg(Status());
    Send(entry.oid, entry.selector, &msg, sizeof(msg));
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
    OPowerStatus before = Status();
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_status.robotStatus = on ? (m_status.robotStatus | bits) : (m_status.robotStatus & ~bits);
    }
    NotifyChange(before);
}

void Power::Update(const OPowerStatus& next) {
    OPowerStatus before = Status();
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_status = next;
    }
    NotifyChange(before);
}

void Power::NotifyChange(const OPowerStatus& before) {
    OPowerStatus after = Status();
    std::vector<OServiceEntry> notify;
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        for (const Observer& o : m_observers) {
            if (PowerStatusNotifies(o.mask, before, after)) notify.push_back(o.entry);
        }
    }
    OPowerStatusMessage msg(after);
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
