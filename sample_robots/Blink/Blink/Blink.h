// Blink: the face LEDs alternate, even against odd, every 512 ms, and the ears
// flick with them, through OVirtualRobotComm's effector.
#ifndef Blink_h_DEFINED
#define Blink_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include <OPENR/ODataFormats.h>
#include "def.h"

const int BLINK_LEDS = 6;
const int BLINK_EARS = 2;
const int BLINK_ELEMENTS = BLINK_LEDS + BLINK_EARS;
const int BLINK_VECTORS = 2;
const word BLINK_PERIOD = 64;  // 8 ms frames: 512 ms

class Blink : public OObject {
public:
    Blink();
    virtual ~Blink() {}

    OSubject* subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit(const OSystemEvent& event);
    virtual OStatus DoStart(const OSystemEvent& event);
    virtual OStatus DoStop(const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);

    void Ready(const OReadyEvent& event);

private:
    void Fill(OCommandVectorData* vec, bool even_on);

    OPrimitiveID primitive_[BLINK_ELEMENTS];
    RCRegion* region_[BLINK_VECTORS];
};

#endif
