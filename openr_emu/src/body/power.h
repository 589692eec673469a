// The ERS-210's power: motor power, the battery, the pause switch and
// shutdown, behind OPENR::GetPowerStatus, ObservePowerStatus, SetMotorPower
// and Shutdown.
//
// The battery is a fixed, full one unless Update changes it (there is no
// discharge model yet): 100 %, 7.4 V, discharging at 1 A, 27 °C. As on the
// robot, ObservePowerStatus sends the observer the current status at once,
// then again on every change the observation status asks for (see
// PowerStatusNotifies): robot and battery status bits, and remaining capacity,
// temperature, time difference and volume either on every change or when they
// reach a value. Each notice is an OPowerStatusMessage to the entry the
// observer gave. Shutdown ends the run cleanly: the runner stops the scheduler
// and calls DoStop and DoDestroy.
#pragma once

#include <OPENR/OPENR.h>
#include <OPENR/OPower.h>

#include <mutex>
#include <vector>

namespace openr {
namespace body {

// Whether an observer watching with watch hears of the change from before to after:
// a watched robotStatus or batteryStatus bit changed; or remainingCapacity,
// temperature, timeDif or volume changed and watch asks for every change of it
// (opso*_NOTIFY_EVERY_CHANGE) or names a value it reached or passed (not for
// opso*_NOT_NOTIFY).
bool PowerStatusNotifies(const OPowerStatus& watch, const OPowerStatus& before,
                         const OPowerStatus& after);

class Power {
public:
    Power();

    OPowerStatus Status() const;
    // Switches the motors and notifies the observers of orsbMOTOR_POWER.
    void SetMotorPower(bool on);
    // Registers (or re-registers) entry and sends it the current status.
    void Observe(const OPowerStatus& mask, const OServiceEntry& entry);
    bool Unobserve(const OServiceEntry& entry);
    // Sets or clears robot-status bits and notifies the observers that asked for them.
    void SetRobotStatus(longword bits, bool on);
    // Takes every field but orsbMOTOR_POWER (the servos' own state) from next and
    // notifies the observers that asked for what changed.
    void Update(const OPowerStatus& next);
    // The boot condition the program asked for, once it has called Shutdown.
    void RequestShutdown(const OBootCondition& condition);
    bool ShutdownRequested() const;

private:
    // Sends the status to the observers that asked for the change from before to it.
    void NotifyChange(const OPowerStatus& before);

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
