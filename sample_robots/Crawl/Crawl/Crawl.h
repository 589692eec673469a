// Crawl: a slow four-beat walk of our own (FourBeatGait.h, numbers in
// CrawlGait.h), legs in the order left hind, left fore, right hind, right
// fore. In each beat one leg lifts (knee bent 70 degrees), swings forward by
// 4 steps of 8 degrees of J1 in the air and is put down; then all four push
// back by a step. The knees stay bent 20 degrees while the legs stand, so a
// paw leaves and meets the ground without scuffing. Key poses are 64 ms
// apart, the joints moving between them in straight lines, 16 frames a
// vector. A cycle (four beats) moves the body forward by the stride its J1
// sweep of 4 steps gives.
#ifndef Crawl_h_DEFINED
#define Crawl_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include <OPENR/ODataFormats.h>
#include "def.h"
#include "LegCommands.h"
#include "CrawlGait.h"


class Crawl : public OObject {
public:
    Crawl() {}
    virtual ~Crawl() {}

    OSubject* subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit(const OSystemEvent& event);
    virtual OStatus DoStart(const OSystemEvent& event);
    virtual OStatus DoStop(const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);

    void Ready(const OReadyEvent& event);

private:
    void SendNext();

    LegCommands legs_;
};

#endif
