// MetaSpaceConf.h: Metaspace configuration.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _MetaSpaceConf_h_DEFINED
#define _MetaSpaceConf_h_DEFINED

#include <Types.h>
#include <Params.h>

#endif  // _MetaSpaceConf_h_DEFINED
