// SharedMemoryAllocator.h: libObjectComm's shared-memory allocators.
//
// Part of Sony's libraries' insides, which the emulator's libraries do not share; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _SharedMemoryAllocator_h_DEFINED
#define _SharedMemoryAllocator_h_DEFINED

#include <OPENR/ShmUnitAllocator.h>
#include <OPENR/ShmNormalAllocator.h>

#endif  // _SharedMemoryAllocator_h_DEFINED
