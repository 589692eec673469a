// HeadPan: the head eases from where it is to zero over 2 s, then pans
// +-60 degrees with a 4 s period while tilt and roll stay at zero; 16 frames
// (128 ms) per command vector, two vectors in turn.
#ifndef HeadPan_h_DEFINED
#define HeadPan_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include <OPENR/ODataFormats.h>
#include "def.h"

const int HEADPAN_JOINTS = 3;  // tilt, pan, roll
const int HEADPAN_VECTORS = 2;
const int HEADPAN_EASE_FRAMES = 250;          // 2 s of 8 ms frames
const double HEADPAN_AMPLITUDE_DEG = 60.0;
const double HEADPAN_PERIOD_FRAMES = 500.0;   // 4 s

class HeadPan : public OObject {
public:
    HeadPan();
    virtual ~HeadPan() {}

    OSubject* subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit(const OSystemEvent& event);
    virtual OStatus DoStart(const OSystemEvent& event);
    virtual OStatus DoStop(const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);

    void Ready(const OReadyEvent& event);

private:
    void SendNext();
    double Target(int joint, int frame) const;

    OPrimitiveID joint_[HEADPAN_JOINTS];
    double start_[HEADPAN_JOINTS];  // radians, where the head was at start
    RCRegion* region_[HEADPAN_VECTORS];
    int frame_;
};

#endif
