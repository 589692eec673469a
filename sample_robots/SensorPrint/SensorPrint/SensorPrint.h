// SensorPrint: observes OVirtualRobotComm.Sensor and prints, once a second
// of robot time, every sensor of the ERS-210 in the units of the Model
// Information: joint angles in degrees, accelerations in m/s^2, the head
// touch sensors in newtons, the PSD in millimetres, the thermometer in
// degrees Celsius, the switches as 0 (open) or 1 (pressed).
#ifndef SensorPrint_h_DEFINED
#define SensorPrint_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include <OPENR/ODataFormats.h>
#include "def.h"

const int SENSORPRINT_NUM = 31;           // every sensed primitive (Model Information p.15)
const int SENSORPRINT_FRAMES_PER_S = 125;  // 8 ms frames

class SensorPrint : public OObject {
public:
    SensorPrint();
    virtual ~SensorPrint() {}

    OSubject* subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit(const OSystemEvent& event);
    virtual OStatus DoStart(const OSystemEvent& event);
    virtual OStatus DoStop(const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);

    void Notify(const ONotifyEvent& event);

private:
    void FindIndices(OSensorFrameVectorData* vec);
    slongword Latest(OSensorFrameVectorData* vec, int sensor) const;
    void Print(OSensorFrameVectorData* vec, int second);

    OPrimitiveID id_[SENSORPRINT_NUM];
    int index_[SENSORPRINT_NUM];  // where each sensor sits in the vector, -1 if absent
    bool indexed_;
    int printed_;  // the last whole second printed
};

#endif
