// RtObserver: asserts ready again as soon as a notify arrives.
#ifndef RtObserver_h_DEFINED
#define RtObserver_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include "def.h"

class RtObserver : public OObject {
public:
    RtObserver() {}
    virtual ~RtObserver() {}
    OSubject* subject[numOfSubject];
    OObserver* observer[numOfObserver];
    virtual OStatus DoInit(const OSystemEvent& event);
    virtual OStatus DoStart(const OSystemEvent& event);
    void Notify(const ONotifyEvent& event);
};

#endif
