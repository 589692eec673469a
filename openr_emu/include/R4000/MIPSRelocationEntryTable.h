// MIPSRelocationEntryTable.h: Tables of MIPS relocation entries.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef MIPSRelocationEntryTable_h_DEFINED
#define MIPSRelocationEntryTable_h_DEFINED

#include "MIPSRelocationEntry.h"
#include <Types.h>

#endif  // MIPSRelocationEntryTable_h_DEFINED
