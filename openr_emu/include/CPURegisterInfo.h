// CPURegisterInfo.h: Saved CPU registers.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _CPURegisterInfo_h_DEFINED
#define _CPURegisterInfo_h_DEFINED

#endif  // _CPURegisterInfo_h_DEFINED
