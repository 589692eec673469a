// Hello: the smallest OPEN-R object; it greets at start and says goodbye at stop.
#ifndef Hello_h_DEFINED
#define Hello_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include "def.h"

class Hello : public OObject {
public:
    Hello();
    virtual ~Hello() {}

    OSubject* subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit(const OSystemEvent& event);
    virtual OStatus DoStart(const OSystemEvent& event);
    virtual OStatus DoStop(const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);
};

#endif
