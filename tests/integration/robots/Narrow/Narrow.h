// Narrow: a test robot written as for the robot's 32-bit MIPS. It passes
// unsigned int* where the API takes size_t* (GetPageSize, GetFreeMemorySize,
// OPENR::FindDesignData), and casts pointers from malloc, new, a shared
// memory region and an RCRegion to int and back, printing one "Narrow: ..."
// line with what came back.
#ifndef Narrow_h_DEFINED
#define Narrow_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include "def.h"

class Narrow : public OObject {
public:
    Narrow();
    virtual ~Narrow() {}

    OSubject* subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit(const OSystemEvent& event);
    virtual OStatus DoStart(const OSystemEvent& event);
    virtual OStatus DoStop(const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);
};

#endif
