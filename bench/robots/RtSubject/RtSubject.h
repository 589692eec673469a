// RtSubject: answers every ASSERT-READY with a new notify, as fast as it can.
// With design data RT_COPY it sends a copy (SetData(buf, size)) each time;
// otherwise it reuses one region, the way Sony's samples do.
#ifndef RtSubject_h_DEFINED
#define RtSubject_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include "def.h"

class RtSubject : public OObject {
public:
    RtSubject() : region_(0), copy_(false), count_(0) {}
    virtual ~RtSubject() {}
    OSubject* subject[numOfSubject];
    OObserver* observer[numOfObserver];
    virtual OStatus DoInit(const OSystemEvent& event);
    virtual OStatus DoStart(const OSystemEvent& event);
    virtual OStatus DoStop(const OSystemEvent& event);
    void Ready(const OReadyEvent& event);

private:
    RCRegion* region_;
    bool copy_;
    unsigned long count_;
};

#endif
