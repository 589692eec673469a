// Judge: pairs Scout's and Keeper's reports of each sensor vector. It has a
// deliberate order-dependent bug: it takes for granted that Scout's report
// of a vector comes before Keeper's, because Scout is connected first and in
// this emulator's default order it always does. On the robot, where Scout and
// Keeper run concurrently, either may come first; when Keeper's does, Judge
// pairs it with Scout's report of the vector before and says the two
// disagree. aibo-robot --find-races finds it.
#ifndef Judge_h_DEFINED
#define Judge_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include "def.h"

class Judge : public OObject {
public:
    Judge();
    virtual ~Judge() {}

    OSubject* subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit(const OSystemEvent& event);
    virtual OStatus DoStart(const OSystemEvent& event);
    virtual OStatus DoStop(const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);

    void Notify(const ONotifyEvent& event);

private:
    longword scoutFrame_;  // the frame of Scout's last report
    int agreed_;
    int disagreed_;
};

#endif
