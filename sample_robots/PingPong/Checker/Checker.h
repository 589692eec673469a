// Checker: an observer that keeps the previous ping (an extra reference on
// its region) to check that rounds arrive in order, so Pinger must use its
// other region meanwhile.
#ifndef Checker_h_DEFINED
#define Checker_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include "def.h"

class Checker : public OObject {
public:
    Checker();
    virtual ~Checker() {}

    OSubject* subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit(const OSystemEvent& event);
    virtual OStatus DoStart(const OSystemEvent& event);
    virtual OStatus DoStop(const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);

    void Notify(const ONotifyEvent& event);

private:
    RCRegion* previous_;
};

#endif
