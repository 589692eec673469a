#include <MCOOP.h>
#include <OPENR/OSyslog.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/core_macro.h>
#include "TouchProbe.h"

static const char* const NAMES[PROBE_SENSORS] = {"head", "chin", "back"};
static const char* const LOCATORS[PROBE_SENSORS] = {
    "PRM:/r1/c1/c2/c3/f1-Sensor:f1", "PRM:/r1/c1/c2/c3/c4/s5-Sensor:s5", "PRM:/r6/s1-Sensor:s1"};

TouchProbe::TouchProbe()
{
    for (int i = 0; i < PROBE_SENSORS; i++) last_[i] = 0;
}

OStatus TouchProbe::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    for (int i = 0; i < PROBE_SENSORS; i++) {
        if (OPENR::OpenPrimitive(LOCATORS[i], &sensor_[i]) != oSUCCESS) return oFAIL;
    }
    return oSUCCESS;
}

OStatus TouchProbe::DoStart(const OSystemEvent& event)
{
    ENABLE_ALL_SUBJECT;
    ASSERT_READY_TO_ALL_OBSERVER;
    return oSUCCESS;
}

OStatus TouchProbe::DoStop(const OSystemEvent& event)
{
    DISABLE_ALL_SUBJECT;
    DEASSERT_READY_TO_ALL_OBSERVER;
    return oSUCCESS;
}

OStatus TouchProbe::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

void TouchProbe::Notify(const ONotifyEvent& event)
{
    SystemTime now;
    GetSystemTime(&now);
    for (int i = 0; i < PROBE_SENSORS; i++) {
        OSensorValue value;
        if (OPENR::GetSensorValue(sensor_[i], &value) != oSUCCESS) continue;
        if (value.value != last_[i]) {
            OSYSPRINT(("TouchProbe: %s %d at %d.%03d s\n", NAMES[i], (int)value.value,
                       (int)now.seconds, (int)(now.useconds / 1000)));
            last_[i] = value.value;
        }
    }
    observer[event.ObsIndex()]->AssertReady();
}
