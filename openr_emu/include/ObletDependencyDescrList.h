// ObletDependencyDescrList.h: Lists of oblet dependencies.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _ObletDependencyDescrList_h_DEFINED
#define _ObletDependencyDescrList_h_DEFINED

#include <Types.h>
#include <ObletDependencyDescr.h>
#include <ObletManagerTypes.h>

#endif  // _ObletDependencyDescrList_h_DEFINED
