// ObletDependencyDescr.h: Oblet dependency descriptions.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _ObletDependencyDescr_h_DEFINED
#define _ObletDependencyDescr_h_DEFINED

#include <Types.h>
#include <ObletSpec.h>

#endif  // _ObletDependencyDescr_h_DEFINED
