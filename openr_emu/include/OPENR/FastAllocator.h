// FastAllocator.h: A pool allocator inside libOPENR.
//
// Part of Sony's libraries' insides, which the emulator's libraries do not share; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _FastAllocator_h_DEFINED
#define _FastAllocator_h_DEFINED

#include <OPENR/OSyslog.h>
#include <list>

#endif  // _FastAllocator_h_DEFINED
