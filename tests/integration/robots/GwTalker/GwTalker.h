// GwTalker: the robot side of a Remote Processing test. Its subject sends
// the next number each time its observer (the TCPGateway, standing for an
// observer on the PC) is ready.
#ifndef GwTalker_h_DEFINED
#define GwTalker_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include "def.h"

class GwTalker : public OObject {
public:
    GwTalker() : count_(0) {}
    virtual ~GwTalker() {}

    OSubject*  subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit   (const OSystemEvent& event);
    virtual OStatus DoStart  (const OSystemEvent& event);
    virtual OStatus DoStop   (const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);

    void Ready(const OReadyEvent& event);

private:
    int count_;
};

#endif
