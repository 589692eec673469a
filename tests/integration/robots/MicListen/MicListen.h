// MicListen: prints, for each of the mic's first vectors, when it came, its
// format and frame number, and its first and last stereo sample.
#ifndef MicListen_h_DEFINED
#define MicListen_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include <OPENR/ODataFormats.h>
#include "def.h"

const int MICLISTEN_PRINTED = 8;

class MicListen : public OObject {
public:
    MicListen() : heard_(0) {}
    virtual ~MicListen() {}

    OSubject* subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit(const OSystemEvent& event);
    virtual OStatus DoStart(const OSystemEvent& event);
    virtual OStatus DoStop(const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);

    void Notify(const ONotifyEvent& event);

private:
    int heard_;
};

#endif
