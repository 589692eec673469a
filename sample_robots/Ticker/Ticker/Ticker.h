// Ticker: an object with an Extra entry, Tick(), that a periodic kernel time
// event calls; it also reads its greeting from the memory stick, once through
// DESIGNDB.CFG and once with fopen on a /MS path.
#ifndef Ticker_h_DEFINED
#define Ticker_h_DEFINED

#include <EventID.h>
#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include "def.h"

const int TICKER_TICKS = 4;

class Ticker : public OObject {
public:
    Ticker();
    virtual ~Ticker() {}

    OSubject* subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit(const OSystemEvent& event);
    virtual OStatus DoStart(const OSystemEvent& event);
    virtual OStatus DoStop(const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);

    void Tick(void* msg);

private:
    EventID tickEvent_;
    int ticks_;
};

#endif
