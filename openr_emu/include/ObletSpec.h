// ObletSpec.h: Oblet specifications.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _ObletSpec_h_DEFINED
#define _ObletSpec_h_DEFINED

#include <Types.h>
#include <string.h>
#include <assert.h>
#include <Params.h>

#endif  // _ObletSpec_h_DEFINED
