// RelocationInfo.h: Relocation records of object images.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _RelocationInfo_h_DEFINED
#define _RelocationInfo_h_DEFINED

#include <BaseRegister.h>

#endif  // _RelocationInfo_h_DEFINED
