// SwapObj: a test robot for a BIN renamed after linking. The test swaps the
// bytes "SwapObj" for "SwapTwo" throughout the linked file, as Tekkotsu's
// strswap makes MainObj and MotoObj of its one MMCombo BIN; the renamed object
// must still load (its symbols, _ZN7SwapObj... among them, are renamed too)
// and must take the branch its new name selects at run time. It prints
// "Renamed: ...", a word the swap leaves alone.
#ifndef SwapObj_h_DEFINED
#define SwapObj_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include "def.h"

class SwapObj : public OObject {
public:
    SwapObj();
    virtual ~SwapObj() {}

    OSubject* subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit(const OSystemEvent& event);
    virtual OStatus DoStart(const OSystemEvent& event);
    virtual OStatus DoStop(const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);
};

#endif
