// EventInfo.h: Kernel event records.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _EventInfo_h_DEFINED
#define _EventInfo_h_DEFINED

#include <MAVTypes.h>

#endif  // _EventInfo_h_DEFINED
