// Turn: the four-beat crawl of Crawl (FourBeatGait.h) turned into a turn
// on the spot, counter-clockwise seen from above (numbers in TurnGait.h). The right legs step
// forward and the left legs back, and each leg's J2 steps its paw across
// as well, so every standing paw pushes along its circle about the body
// centre (the paws sit about as far fore-aft as sideways from it, so a
// J2 step as large as the J1 step). J2 stands at 15 degrees so the paws
// can move both ways.
#ifndef Turn_h_DEFINED
#define Turn_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include <OPENR/ODataFormats.h>
#include "def.h"
#include "LegCommands.h"
#include "TurnGait.h"


class Turn : public OObject {
public:
    Turn() {}
    virtual ~Turn() {}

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
