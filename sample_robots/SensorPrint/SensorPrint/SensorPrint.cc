#include <OPENR/OSyslog.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/OUnits.h>
#include <OPENR/core_macro.h>
#include "SensorPrint.h"

// The sensors in the order they are printed.
enum {
    TILT, PAN, ROLL, MOUTH,
    LF1, LF2, LF3, LH1, LH2, LH3, RF1, RF2, RF3, RH1, RH2, RH3,
    TAIL_PAN, TAIL_TILT,
    ACC_FRONT, ACC_RIGHT, ACC_UP,
    PAW_LF, PAW_LH, PAW_RF, PAW_RH, CHIN, BACK,
    HEAD_BACK, HEAD_FRONT, PSD, THERMO
};

static const char* const LOCATORS[SENSORPRINT_NUM] = {
    "PRM:/r1/c1-Joint2:j1", "PRM:/r1/c1/c2-Joint2:j2", "PRM:/r1/c1/c2/c3-Joint2:j3",
    "PRM:/r1/c1/c2/c3/c4-Joint2:j4",
    "PRM:/r2/c1-Joint2:j1", "PRM:/r2/c1/c2-Joint2:j2", "PRM:/r2/c1/c2/c3-Joint2:j3",
    "PRM:/r3/c1-Joint2:j1", "PRM:/r3/c1/c2-Joint2:j2", "PRM:/r3/c1/c2/c3-Joint2:j3",
    "PRM:/r4/c1-Joint2:j1", "PRM:/r4/c1/c2-Joint2:j2", "PRM:/r4/c1/c2/c3-Joint2:j3",
    "PRM:/r5/c1-Joint2:j1", "PRM:/r5/c1/c2-Joint2:j2", "PRM:/r5/c1/c2/c3-Joint2:j3",
    "PRM:/r6/c1-Joint2:j1", "PRM:/r6/c2-Joint2:j2",
    "PRM:/a1-Sensor:a1", "PRM:/a2-Sensor:a2", "PRM:/a3-Sensor:a3",
    "PRM:/r2/c1/c2/c3/c4-Sensor:s4", "PRM:/r3/c1/c2/c3/c4-Sensor:s4",
    "PRM:/r4/c1/c2/c3/c4-Sensor:s4", "PRM:/r5/c1/c2/c3/c4-Sensor:s4",
    "PRM:/r1/c1/c2/c3/c4/s5-Sensor:s5", "PRM:/r6/s1-Sensor:s1",
    "PRM:/r1/c1/c2/c3/f1-Sensor:f1", "PRM:/r1/c1/c2/c3/f2-Sensor:f2",
    "PRM:/r1/c1/c2/c3/p1-Sensor:p1", "PRM:/r6/t1-Sensor:t1"
};

SensorPrint::SensorPrint() : indexed_(false), printed_(-1)
{
    for (int i = 0; i < SENSORPRINT_NUM; i++) index_[i] = -1;
}

OStatus SensorPrint::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    for (int i = 0; i < SENSORPRINT_NUM; i++) {
        if (OPENR::OpenPrimitive(LOCATORS[i], &id_[i]) != oSUCCESS) {
            OSYSLOG1((osyslogERROR, "SensorPrint: cannot open %s", LOCATORS[i]));
            return oFAIL;
        }
    }
    return oSUCCESS;
}

OStatus SensorPrint::DoStart(const OSystemEvent& event)
{
    ENABLE_ALL_SUBJECT;
    ASSERT_READY_TO_ALL_OBSERVER;
    return oSUCCESS;
}

OStatus SensorPrint::DoStop(const OSystemEvent& event)
{
    DISABLE_ALL_SUBJECT;
    DEASSERT_READY_TO_ALL_OBSERVER;
    return oSUCCESS;
}

OStatus SensorPrint::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

// The vector carries the sensors by primitive ID; find each once.
void SensorPrint::FindIndices(OSensorFrameVectorData* vec)
{
    for (int i = 0; i < SENSORPRINT_NUM; i++) {
        for (int k = 0; k < (int)vec->vectorInfo.numData; k++) {
            if (vec->GetInfo(k)->primitiveID == id_[i]) {
                index_[i] = k;
                break;
            }
        }
        if (index_[i] < 0) OSYSLOG1((osyslogWARNING, "SensorPrint: %s not sensed", LOCATORS[i]));
    }
    indexed_ = true;
}

// The newest frame's value of one sensor (the raw unit), 0 if it is absent.
slongword SensorPrint::Latest(OSensorFrameVectorData* vec, int sensor) const
{
    if (index_[sensor] < 0) return 0;
    OSensorFrameInfo* info = vec->GetInfo(index_[sensor]);
    OSensorFrameData* data = vec->GetData(index_[sensor]);
    int last = info->numFrames > 0 ? (int)info->numFrames - 1 : 0;
    if (info->type == odataJOINT_VALUE) {
        return ((OJointValue*)data->frame)[last].value;
    }
    return data->frame[last].value;
}

static double Deg(slongword urad) { return degrees(urad / 1000000.0); }

void SensorPrint::Print(OSensorFrameVectorData* vec, int second)
{
    OSYSPRINT(("SensorPrint: t %d s\n", second));
    OSYSPRINT(("SensorPrint: head [deg] tilt %.1f pan %.1f roll %.1f mouth %.1f\n",
               Deg(Latest(vec, TILT)), Deg(Latest(vec, PAN)), Deg(Latest(vec, ROLL)),
               Deg(Latest(vec, MOUTH))));
    static const char* const LEGS[4] = {"LF", "LH", "RF", "RH"};
    for (int leg = 0; leg < 4; leg++) {
        int j = LF1 + 3 * leg;
        OSYSPRINT(("SensorPrint: leg %s [deg] J1 %.1f J2 %.1f J3 %.1f\n", LEGS[leg],
                   Deg(Latest(vec, j)), Deg(Latest(vec, j + 1)), Deg(Latest(vec, j + 2))));
    }
    OSYSPRINT(("SensorPrint: tail [deg] pan %.1f tilt %.1f\n", Deg(Latest(vec, TAIL_PAN)),
               Deg(Latest(vec, TAIL_TILT))));
    OSYSPRINT(("SensorPrint: accel [m/s^2] front %.2f right %.2f up %.2f\n",
               Latest(vec, ACC_FRONT) / 1000000.0, Latest(vec, ACC_RIGHT) / 1000000.0,
               Latest(vec, ACC_UP) / 1000000.0));
    OSYSPRINT(("SensorPrint: paws LF %d LH %d RF %d RH %d\n", (int)Latest(vec, PAW_LF),
               (int)Latest(vec, PAW_LH), (int)Latest(vec, PAW_RF), (int)Latest(vec, PAW_RH)));
    OSYSPRINT(("SensorPrint: switches chin %d back %d\n", (int)Latest(vec, CHIN),
               (int)Latest(vec, BACK)));
    OSYSPRINT(("SensorPrint: head touch [N] back %.3f front %.3f\n",
               Latest(vec, HEAD_BACK) / 1000000.0, Latest(vec, HEAD_FRONT) / 1000000.0));
    OSYSPRINT(("SensorPrint: psd [mm] %.1f\n", Latest(vec, PSD) / 1000.0));
    OSYSPRINT(("SensorPrint: thermo [C] %.1f\n", Latest(vec, THERMO) / 1000000.0));
}

void SensorPrint::Notify(const ONotifyEvent& event)
{
    OSensorFrameVectorData* vec = (OSensorFrameVectorData*)event.Data(0);
    if (!indexed_) FindIndices(vec);
    // The newest frame's number says how much robot time has passed.
    OSensorFrameInfo* info = vec->GetInfo(0);
    longword frame = info->frameNumber + info->numFrames - 1;
    int second = (int)(frame / SENSORPRINT_FRAMES_PER_S);
    if (second > printed_) {
        Print(vec, second);
        printed_ = second;
    }
    observer[event.ObsIndex()]->AssertReady();
}
