// MAVTypes.h: Metaspace types.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _MAVTypes_h_DEFINED
#define _MAVTypes_h_DEFINED

#include <Types.h>
#include <TID.h>

#endif  // _MAVTypes_h_DEFINED
