// ExecSpaceInfo.h: Execution spaces.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _ExecSpaceInfo_h_DEFINED
#define _ExecSpaceInfo_h_DEFINED

#include <Types.h>
#include <RegistryTypes.h>
#include <string.h>

#endif  // _ExecSpaceInfo_h_DEFINED
