// OMemoryLocator.h: a place in shared memory (region ID and offset).
#ifndef _OMemoryLocator_h_DEFINED
#define _OMemoryLocator_h_DEFINED

#include <Types.h>
#include <iostream>
#include <MCOOP.h>
#include <OID.h>

struct OMemoryLocator {
    MemoryRegionID memID;
    unsigned int offset;
    OMemoryLocator() : memID(0xffffffff), offset(0) {}
    OMemoryLocator(MemoryRegionID m, unsigned int o) : memID(m), offset(o) {}
    bool IsValid() const { return memID != 0xffffffff; }
    void MakeInvalid() { memID = 0xffffffff; }
};

#endif
