// Tumble: a test robot that falls over twice (TumbleScript.h).
#ifndef Tumble_h_DEFINED
#define Tumble_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include <OPENR/ODataFormats.h>
#include "def.h"
#include "LegCommands.h"
#include "TumbleScript.h"


class Tumble : public OObject {
public:
    Tumble() {}
    virtual ~Tumble() {}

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
