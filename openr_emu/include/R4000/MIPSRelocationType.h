// MIPSRelocationType.h: MIPS relocation types.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef MIPSRelocationType_h_DEFINED
#define MIPSRelocationType_h_DEFINED

#endif  // MIPSRelocationType_h_DEFINED
