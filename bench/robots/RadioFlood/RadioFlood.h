// RadioFlood: the radio benchmark's robot. It broadcasts 100-byte UDP
// datagrams to its subnet on port 5500 as fast as the stack takes them (the
// next one as soon as the last is answered) and counts what it receives on
// the same port from the other robots; at DoStop it prints both counts.
#ifndef RadioFlood_h_DEFINED
#define RadioFlood_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include <ant.h>
#include <IPAddress.h>
#include "def.h"

class RadioFlood : public OObject {
public:
    RadioFlood() : sent_(0), received_(0), data_(0), open_(false) {}
    virtual ~RadioFlood() {}

    OSubject*  subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit   (const OSystemEvent& event);
    virtual OStatus DoStart  (const OSystemEvent& event);
    virtual OStatus DoStop   (const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);

    void SendCont   (ANTENVMSG msg);
    void ReceiveCont(ANTENVMSG msg);

private:
    void Send();
    void Receive();

    antStackRef     stack_;
    antModuleRef    endpoint_;
    antSharedBuffer buffer_;
    IPAddress       broadcast_;
    int             sent_;
    int             received_;
    byte*           data_;
    bool            open_;
};

#endif
