// CPU.h: The R4000 CPU's registers.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef CPU_h_DEFINED
#define CPU_h_DEFINED

#include <Types.h>
#include "FPU.h"

#endif  // CPU_h_DEFINED
