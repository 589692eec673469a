// WlanInfo: prints what the wireless LAN card reports, in the style of the
// era's programs that check their network at boot: the MAC address, the
// settings the card runs with, its statistics, and the robot's address from
// the IPStack registry, one line each.
#ifndef WlanInfo_h_DEFINED
#define WlanInfo_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include <ERA201D1.h>
#include "def.h"

class WlanInfo : public OObject {
public:
    WlanInfo() {}
    virtual ~WlanInfo() {}

    OSubject*  subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit   (const OSystemEvent& event);
    virtual OStatus DoStart  (const OSystemEvent& event);
    virtual OStatus DoStop   (const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);
};

#endif // WlanInfo_h_DEFINED
