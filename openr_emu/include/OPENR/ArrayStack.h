// ArrayStack.h: A fixed-size stack inside libObjectComm.
//
// Part of Sony's libraries' insides, which the emulator's libraries do not share; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _ArrayStack_h_DEFINED
#define _ArrayStack_h_DEFINED

#include <Types.h>

#endif  // _ArrayStack_h_DEFINED
