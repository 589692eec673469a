// PowerWatch: reports the battery at start and, when the pause switch is
// pressed, turns the motors off and shuts the robot down, the way every
// robot's power monitor does.
#ifndef PowerWatch_h_DEFINED
#define PowerWatch_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include "def.h"

class PowerWatch : public OObject {
public:
    PowerWatch() {}
    virtual ~PowerWatch() {}

    OSubject* subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit(const OSystemEvent& event);
    virtual OStatus DoStart(const OSystemEvent& event);
    virtual OStatus DoStop(const OSystemEvent& event);

    void UpdatePowerStatus(void* msg);
};

#endif
