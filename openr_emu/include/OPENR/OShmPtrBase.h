// OShmPtrBase.h: The base of shared-memory pointers inside libObjectComm.
//
// Part of Sony's libraries' insides, which the emulator's libraries do not share; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _OShmPtrBase_h_DEFINED
#define _OShmPtrBase_h_DEFINED

#include <OPENR/RCRegion.h>

#endif  // _OShmPtrBase_h_DEFINED
