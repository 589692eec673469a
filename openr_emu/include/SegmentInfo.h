// SegmentInfo.h: Memory segments.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _SegmentInfo_h_DEFINED
#define _SegmentInfo_h_DEFINED

#include <Types.h>

#endif  // _SegmentInfo_h_DEFINED
