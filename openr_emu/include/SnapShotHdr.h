// SnapShotHdr.h: The header of a snapshot image (Sony's .BIN format).
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _SnapShotHdr_h_DEFINED
#define _SnapShotHdr_h_DEFINED

#include <Types.h>
#include <Params.h>

#endif  // _SnapShotHdr_h_DEFINED
