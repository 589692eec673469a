// The ERS-210's power: motor power, the battery, the pause switch and
// shutdown, behind OPENR::GetPowerStatus, ObservePowerStatus, SetMotorPower
// and Shutdown.
//
// The battery is a fixed, full one (there is no discharge model yet): 100 %,
// 7.4 V, discharging at 1 A, 27 °C. Pressing the pause switch sets orsbPAUSE
// and notifies every observer whose observation status asks for that bit,
// with an OPowerStatusMessage to the entry it gave, as the robot does.
// Shutdown ends the run cleanly: the runner stops the scheduler and calls
// DoStop and DoDestroy.
#pragma once

#include <OPENR/OPENR.h>
#include <OPENR/OPower.h>

#include <mutex>
#include <vector>

namespace openr {
namespace body {

class Power {
public:
    Power();

    OPowerStatus Status() const;
    void SetMotorPower(bool on);
    void Observe(const OPowerStatus& mask, const OServiceEntry& entry);
    bool Unobserve(const OServiceEntry& entry);
    // Sets or clears robot-status bits and notifies the observers that asked for them.
    void SetRobotStatus(longword bits, bool on);
    // The boot condition the program asked for, once it has called Shutdown.
    void RequestShutdown(const OBootCondition& condition);
    bool ShutdownRequested() const;

private:
    struct Observer {
        OPowerStatus mask;
        OServiceEntry entry;
    };
    mutable std::mutex m_mutex;
    OPowerStatus m_status;
    std::vector<Observer> m_observers;
    bool m_shutdown = false;
};

Power& ProcessPower();

}  // namespace body
}  // namespace openr
