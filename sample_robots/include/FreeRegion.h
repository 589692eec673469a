// FreeRegion: the first of a program's shared regions that only the program still holds (its
// observer has let go of it), to fill and send again; 0 while every one is on its way.
#ifndef FreeRegion_h_DEFINED
#define FreeRegion_h_DEFINED

#include <OPENR/RCRegion.h>

static inline RCRegion* FreeRegion(RCRegion* const* regions, int count)
{
    for (int i = 0; i < count; i++) {
        if (regions[i]->NumberOfReference() == 1) return regions[i];
    }
    return 0;
}

#endif
