// escseqs.h: Terminal escape sequences of the robot's console.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _escseqs_h_DEFINED
#define _escseqs_h_DEFINED

#endif  // _escseqs_h_DEFINED
