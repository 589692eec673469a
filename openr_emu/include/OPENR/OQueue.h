// OQueue.h: A fixed-size queue of the OPEN-R template library.
//
// Part of Sony's libraries' insides, which the emulator's libraries do not share; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _OQueue_h_DEFINED
#define _OQueue_h_DEFINED

#include <OPENR/OTLStatus.h>

#endif  // _OQueue_h_DEFINED
