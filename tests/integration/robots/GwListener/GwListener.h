// GwListener: the PC side of a Remote Processing test. Its observer, fed by
// the TCPGateway, prints each number and asks for the next, ten in all.
#ifndef GwListener_h_DEFINED
#define GwListener_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include "def.h"

const int GWLISTENER_WANTED = 10;

class GwListener : public OObject {
public:
    GwListener() : heard_(0) {}
    virtual ~GwListener() {}

    OSubject*  subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit   (const OSystemEvent& event);
    virtual OStatus DoStart  (const OSystemEvent& event);
    virtual OStatus DoStop   (const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);

    void Notify(const ONotifyEvent& event);

private:
    int heard_;
};

#endif
