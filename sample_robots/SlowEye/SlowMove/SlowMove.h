// SlowMove: a motion module that keeps the effector's buffers short, one
// 8 ms frame per command vector as a walk engine that reacts quickly does,
// and takes about 20 ms of the ERS-210's CPU to compute each (SLOWMOVE_PASSES
// of Burn). On the robot it cannot keep up: the effector's buffers run dry and
// the head holds where it was between vectors.
#ifndef SlowMove_h_DEFINED
#define SlowMove_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include <OPENR/ODataFormats.h>
#include "def.h"

// About 20 ms of ERS-210 time (docs/cpu.md's factor) on the PC it was tuned on.
const int SLOWMOVE_PASSES = 12;
const int SLOWMOVE_VECTORS = 2;
const double SLOWMOVE_AMPLITUDE_DEG = 40.0;

class SlowMove : public OObject {
public:
    SlowMove();
    virtual ~SlowMove() {}

    OSubject* subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit(const OSystemEvent& event);
    virtual OStatus DoStart(const OSystemEvent& event);
    virtual OStatus DoStop(const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);

    void Ready(const OReadyEvent& event);

private:
    void SendNext();

    OPrimitiveID pan_;
    RCRegion* region_[SLOWMOVE_VECTORS];
    int frames_;
    unsigned int result_;
};

#endif
