// OPair.h: A pair of the OPEN-R template library.
//
// Part of Sony's libraries' insides, which the emulator's libraries do not share; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _OPair_h_DEFINED
#define _OPair_h_DEFINED

#endif  // _OPair_h_DEFINED
