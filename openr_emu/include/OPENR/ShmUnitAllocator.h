// ShmUnitAllocator.h: A shared-memory allocator inside libObjectComm.
//
// Part of Sony's libraries' insides, which the emulator's libraries do not share; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _ShmUnitAllocator_h_DEFINED
#define _ShmUnitAllocator_h_DEFINED

#include <list>
#include <OPENR/SharedMemoryHeader.h>
#include <OPENR/MemoryMapAgent.h>

#endif  // _ShmUnitAllocator_h_DEFINED
