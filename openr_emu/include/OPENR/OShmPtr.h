// OShmPtr.h: Shared-memory pointers inside libObjectComm.
//
// Part of Sony's libraries' insides, which the emulator's libraries do not share; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _OShmPtr_h_DEFINED
#define _OShmPtr_h_DEFINED

#include <string.h>
#include <OPENR/RCRegion.h>
#include <OPENR/OShmPtrBase.h>
#include <OPENR/SharedMemoryAllocator.h>

#endif  // _OShmPtr_h_DEFINED
