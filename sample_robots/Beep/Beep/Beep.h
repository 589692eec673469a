// Beep: a 500 Hz tone of 1.024 s through the speaker, made in code: 32
// sound vectors of 32 ms, 8000 Hz 8-bit mono (the ERS-210's default sound
// type), two regions primed and each refilled when the speaker hands it back.
// As Sony's SoundPlay, it counts on the speaker's first ready coming before
// DoStart, and says so.
#ifndef Beep_h_DEFINED
#define Beep_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include <OPENR/ODataFormats.h>
#include "def.h"

const int BEEP_REGIONS = 2;
const int BEEP_VECTORS = 32;
const int BEEP_RATE = 8000;
const int BEEP_UNIT = 256;  // bytes per vector: 32 ms at 8000 Hz 8-bit
const int BEEP_HZ = 500;
const int BEEP_AMPLITUDE = 100;

class Beep : public OObject {
public:
    Beep();
    virtual ~Beep() {}

    OSubject* subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit(const OSystemEvent& event);
    virtual OStatus DoStart(const OSystemEvent& event);
    virtual OStatus DoStop(const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);

    void Ready(const OReadyEvent& event);

private:
    // Fills the next 32 ms of the tone; false once the tone is over.
    bool Fill(RCRegion* region);

    OPrimitiveID speaker_;
    RCRegion* region_[BEEP_REGIONS];
    bool started_;
    int filled_;     // vectors of the tone made so far
    long sample_;    // the next sample's index, for a phase without seams
};

#endif
