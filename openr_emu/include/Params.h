// Params.h: Kernel build parameters.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _Params_h_DEFINED
#define _Params_h_DEFINED

#endif  // _Params_h_DEFINED
