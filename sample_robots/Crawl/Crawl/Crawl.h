// Crawl: a slow four-beat walk of our own, legs in the order left hind, left
// fore, right hind, right fore. In each beat one leg lifts (knee bent 70
// degrees), swings forward by 4 x STEP in the air and is put down; then all
// four push back by STEP. Each key pose is held for KEY_FRAMES frames, and
// the joints move between key poses in straight lines, 16 frames a vector.
// A cycle (four beats) moves the body forward by the stride its J1 sweep of
// 4 x STEP gives.
#ifndef Crawl_h_DEFINED
#define Crawl_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include <OPENR/ODataFormats.h>
#include "def.h"

const int CRAWL_LEGS = 4;
const int CRAWL_JOINTS = 12;
const int CRAWL_VECTORS = 2;
const int CRAWL_KEY_FRAMES = 8;        // 64 ms per key pose
const int CRAWL_PUSH_KEYS = 2;         // the push takes two key poses
const int CRAWL_KEYS_PER_BEAT = 4 + CRAWL_PUSH_KEYS;
const int CRAWL_START_FRAMES = 64;     // ease into the first pose
const double CRAWL_STEP_DEG = 8.0;
const double CRAWL_LIFT_DEG = 70.0;

class Crawl : public OObject {
public:
    Crawl();
    virtual ~Crawl() {}

    OSubject* subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit(const OSystemEvent& event);
    virtual OStatus DoStart(const OSystemEvent& event);
    virtual OStatus DoStop(const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);

    void Ready(const OReadyEvent& event);

private:
    void KeyPose(int key, double* joints) const;
    void Targets(int frame, double* joints) const;
    void SendNext();

    OPrimitiveID joint_[CRAWL_JOINTS];
    RCRegion* region_[CRAWL_VECTORS];
    int frame_;
};

#endif
