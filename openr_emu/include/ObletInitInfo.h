// ObletInitInfo.h: Oblet start-up records.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _ObletInitInfo_h_DEFINED
#define _ObletInitInfo_h_DEFINED

#include <ObletDependencyDescrList.h>

#endif  // _ObletInitInfo_h_DEFINED
