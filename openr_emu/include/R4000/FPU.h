// FPU.h: The R4000 FPU's registers.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef FPU_h_DEFINED
#define FPU_h_DEFINED

#include <Types.h>

#endif  // FPU_h_DEFINED
