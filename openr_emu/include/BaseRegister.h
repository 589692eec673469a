// BaseRegister.h: The CPU's base registers.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _BaseRegister_h_DEFINED
#define _BaseRegister_h_DEFINED

#include <Types.h>
#include <R4000/CPU.h>

#endif  // _BaseRegister_h_DEFINED
