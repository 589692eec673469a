// MIPSRelocationEntry.h: MIPS relocation entries.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef MIPSRelocationEntry_h_DEFINED
#define MIPSRelocationEntry_h_DEFINED

#include "MIPSRelocationType.h"
#include <Types.h>

#endif  // MIPSRelocationEntry_h_DEFINED
