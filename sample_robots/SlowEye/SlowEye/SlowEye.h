// SlowEye: an image handler too slow for the camera. Each image costs it
// about 60 ms of the ERS-210's CPU (SLOWEYE_PASSES of Burn), longer than the
// 40 ms between images, so on the robot it gets every second or third image:
// the frame numbers it sees step by 10 or 15 (images come every fifth 8 ms
// frame) instead of 5. It says so for every image, and sums up at the end.
#ifndef SlowEye_h_DEFINED
#define SlowEye_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include <OPENR/ODataFormats.h>
#include "def.h"

// About 60 ms of ERS-210 time (docs/cpu.md's factor) on the PC it was tuned on.
const int SLOWEYE_PASSES = 38;
const int SLOWEYE_FRAMES_PER_IMAGE = 5;

class SlowEye : public OObject {
public:
    SlowEye();
    virtual ~SlowEye() {}

    OSubject* subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit(const OSystemEvent& event);
    virtual OStatus DoStart(const OSystemEvent& event);
    virtual OStatus DoStop(const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);

    void Notify(const ONotifyEvent& event);

private:
    int images_;
    int missed_;
    longword lastFrame_;
    longword minStep_, maxStep_;
    unsigned int result_;
};

#endif
