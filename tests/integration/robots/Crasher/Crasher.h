// Crasher: a test object that fails, 100 ms after start, in the way its design
// data CRASH_MODE names (segv, abort, throw, exit2, spin, fpu-...), inside its Extra
// entry Boom.
#ifndef Crasher_h_DEFINED
#define Crasher_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include "def.h"

class Crasher : public OObject {
public:
    Crasher() {}
    virtual ~Crasher() {}
    OSubject* subject[numOfSubject];
    OObserver* observer[numOfObserver];
    virtual OStatus DoInit(const OSystemEvent& event);
    virtual OStatus DoStart(const OSystemEvent& event);
    void Boom(void* msg);

private:
    char mode_[16];
};

#endif
