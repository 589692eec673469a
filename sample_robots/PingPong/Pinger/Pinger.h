// Pinger: a subject that sends numbered pings to every observer in lock-step,
// reusing its shared regions once no observer holds them any more.
#ifndef Pinger_h_DEFINED
#define Pinger_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include "def.h"

const int PINGER_REGIONS = 2;

class Pinger : public OObject {
public:
    Pinger();
    virtual ~Pinger() {}

    OSubject* subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit(const OSystemEvent& event);
    virtual OStatus DoStart(const OSystemEvent& event);
    virtual OStatus DoStop(const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);

    void Ready(const OReadyEvent& event);

private:
    void SendPing();
    int FindFreeRegion();

    RCRegion* region_[PINGER_REGIONS];
    unsigned int round_;
};

#endif
