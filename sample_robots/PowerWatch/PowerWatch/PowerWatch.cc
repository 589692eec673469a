#include <MCOOP.h>
#include <OPENR/OSyslog.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/core_macro.h>
#include "PowerWatch.h"

OStatus PowerWatch::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    return oSUCCESS;
}

OStatus PowerWatch::DoStart(const OSystemEvent& event)
{
    OPowerStatus status;
    if (OPENR::GetPowerStatus(&status) == oSUCCESS) {
        OSYSPRINT(("PowerWatch: battery %d %%, %d mV, motors %s\n", status.remainingCapacity,
                   status.voltage, (status.robotStatus & orsbMOTOR_POWER) ? "on" : "off"));
    }
    OPowerStatus watch;
    watch.Set(orsbPAUSE | orsbBATTERY_CAPACITY_LOW, obsbALL, 0, 0, 0, 0);
    OServiceEntry entry(myOID_, Extra_Entry[entryUpdatePowerStatus]);
    if (OPENR::ObservePowerStatus(watch, entry) != oSUCCESS) {
        OSYSLOG1((osyslogERROR, "PowerWatch: ObservePowerStatus failed"));
    }
    return oSUCCESS;
}

OStatus PowerWatch::DoStop(const OSystemEvent& event)
{
    OSYSPRINT(("PowerWatch: stopped\n"));
    return oSUCCESS;
}

void PowerWatch::UpdatePowerStatus(void* msg)
{
    OPowerStatus status = ((OPowerStatusMessage*)msg)->powerStatus;
    if (status.robotStatus & orsbPAUSE) {
        SystemTime now;
        GetSystemTime(&now);
        OSYSPRINT(("PowerWatch: pause switch at %u.%06u s, shutting down\n", now.seconds,
                   now.useconds));
        OPENR::SetMotorPower(opowerOFF);
        OPENR::Shutdown(OBootCondition(obcbPAUSE_SW));
    }
}
