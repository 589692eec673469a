// MasterSlave: the left legs are the masters, the right legs their slaves.
// First every leg is given gains and eased into a raised pose (J1 60, J2 45,
// J3 30 degrees) and held there; then the left legs' gains are disabled, so
// they go limp (gravity lets them sink, or a hand moves them), and from then
// on the right fore and hind legs are sent, every vector, the angles the
// sensor frames last measured on the left fore and hind legs.
#ifndef MasterSlave_h_DEFINED
#define MasterSlave_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include <OPENR/ODataFormats.h>
#include "def.h"

const int MASTERSLAVE_LEG_JOINTS = 12;  // left fore, left hind, right fore, right hind; J1-J3
const int MASTERSLAVE_SLAVES = 6;       // the right legs' joints
const int MASTERSLAVE_VECTORS = 2;
const int MASTERSLAVE_FRAMES = 4;          // per command vector: one sensor vector's span
const int MASTERSLAVE_EASE_FRAMES = 125;   // 1 s into the pose
const int MASTERSLAVE_HOLD_FRAMES = 250;   // held until 2 s, then the left legs go limp

class MasterSlave : public OObject {
public:
    MasterSlave();
    virtual ~MasterSlave() {}

    OSubject* subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit(const OSystemEvent& event);
    virtual OStatus DoStart(const OSystemEvent& event);
    virtual OStatus DoStop(const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);

    void Ready(const OReadyEvent& event);
    void Notify(const ONotifyEvent& event);

private:
    void SendNext();

    OPrimitiveID joint_[MASTERSLAVE_LEG_JOINTS];
    int sensor_index_[MASTERSLAVE_LEG_JOINTS];  // in the sensor vector, -1 until found
    slongword master_[MASTERSLAVE_SLAVES];      // the left legs' last measured angles, µrad
    double start_[MASTERSLAVE_LEG_JOINTS];      // radians, where the legs were at start
    RCRegion* region_[MASTERSLAVE_VECTORS];
    int frame_;
    bool slaving_;
    bool have_master_;
};

#endif
