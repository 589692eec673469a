// StackAllocator.h: A stack allocator inside libObjectComm.
//
// Part of Sony's libraries' insides, which the emulator's libraries do not share; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _StackAllocator_h_DEFINED
#define _StackAllocator_h_DEFINED

#include <OPENR/ArrayStack.h>

#endif  // _StackAllocator_h_DEFINED
