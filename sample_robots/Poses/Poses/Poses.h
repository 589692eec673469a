// Poses: stands up, sits, then lies down (PosesScript.h), one pose a couple
// of seconds, the joints moving in straight lines between them, 16 frames
// a vector. Its camera goes down as it lies: the integration tests watch
// the body trace.
#ifndef Poses_h_DEFINED
#define Poses_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include <OPENR/ODataFormats.h>
#include "def.h"
#include "PosesScript.h"

const int POSES_VECTORS = 2;

class Poses : public OObject {
public:
    Poses();
    virtual ~Poses() {}

    OSubject* subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit(const OSystemEvent& event);
    virtual OStatus DoStart(const OSystemEvent& event);
    virtual OStatus DoStop(const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);

    void Ready(const OReadyEvent& event);

private:
    void SendNext();

    OPrimitiveID joint_[POSES_JOINTS];
    OPrimitiveID head_[3];
    RCRegion* region_[POSES_VECTORS];
    int frame_;
};

#endif
