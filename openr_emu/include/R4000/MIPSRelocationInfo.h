// MIPSRelocationInfo.h: MIPS relocation records.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef MIPSRelocationInfo_h_DEFINED
#define MIPSRelocationInfo_h_DEFINED

#include "BaseRegister.h"
#include "MIPSRelocationEntryTable.h"
#include "RelocationInfo.h"

#endif  // MIPSRelocationInfo_h_DEFINED
