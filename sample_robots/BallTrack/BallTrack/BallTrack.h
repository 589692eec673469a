// BallTrack: keeps the ball in the middle of the camera image. It loads a
// colour table for the ball into channel 0 of the colour detection engine
// (from the design data file BALL_COLOUR), finds the ball's pixels in layer C
// of each image, and turns the head by the ball's angle from the image
// centre. Without the ball in view for a second it pans slowly to find it.
#ifndef BallTrack_h_DEFINED
#define BallTrack_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include <OPENR/ODataFormats.h>
#include <OPENR/OFbkImage.h>
#include "def.h"

const int BALLTRACK_JOINTS = 2;   // tilt, pan
const int BALLTRACK_VECTORS = 2;
const int BALLTRACK_FRAMES = 4;   // 32 ms per command vector
const int BALLTRACK_MIN_PIXELS = 6;
const double BALLTRACK_FOV_H_DEG = 57.6;
const double BALLTRACK_FOV_V_DEG = 47.8;
const double BALLTRACK_MAX_SPEED_DEG = 1.5;  // per 8 ms frame
const double BALLTRACK_GAIN = 0.6;           // share of the angle turned per image

class BallTrack : public OObject {
public:
    BallTrack();
    virtual ~BallTrack() {}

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

    OPrimitiveID joint_[BALLTRACK_JOINTS];
    OPrimitiveID camera_;
    RCRegion* region_[BALLTRACK_VECTORS];
    double target_[BALLTRACK_JOINTS];     // degrees
    double commanded_[BALLTRACK_JOINTS];  // degrees, the last frame sent
    int images_;
    int lastSeen_;  // the image the ball was last seen in
    bool seen_;
};

#endif
