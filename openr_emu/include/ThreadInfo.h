// ThreadInfo.h: Kernel threads.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _ThreadInfo_h_DEFINED
#define _ThreadInfo_h_DEFINED

#include <Types.h>

#endif  // _ThreadInfo_h_DEFINED
