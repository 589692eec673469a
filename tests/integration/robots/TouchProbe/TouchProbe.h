// TouchProbe: a test robot that observes the sensor frames and, on each,
// reads the head, chin and back sensors with OPENR::GetSensorValue, printing
// a line with the time whenever one changes.
#ifndef TouchProbe_h_DEFINED
#define TouchProbe_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include <OPENR/ODataFormats.h>
#include "def.h"

const int PROBE_SENSORS = 3;

class TouchProbe : public OObject {
public:
    TouchProbe();
    virtual ~TouchProbe() {}

    OSubject* subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit(const OSystemEvent& event);
    virtual OStatus DoStart(const OSystemEvent& event);
    virtual OStatus DoStop(const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);

    void Notify(const ONotifyEvent& event);

private:
    OPrimitiveID sensor_[PROBE_SENSORS];
    slongword last_[PROBE_SENSORS];
};

#endif
