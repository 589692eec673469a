// ObletManagerTypes.h: The oblet manager's types.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _ObletManagerTypes_h_DEFINED
#define _ObletManagerTypes_h_DEFINED

#include <Types.h>
#include <ObletSpec.h>

#endif  // _ObletManagerTypes_h_DEFINED
