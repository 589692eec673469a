// AnalyzerAPI.h: The heap and thread analyser's API.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _AnalyzerAPI_h_DEFINED
#define _AnalyzerAPI_h_DEFINED

#include <Types.h>
#include <AnalyzerTypes.h>
#include <AnalyzerError.h>
#include <OID.h>
#include <ExecSpaceInfo.h>
#include <ThreadInfo.h>
#include <ContextInfo.h>
#include <SegmentInfo.h>
#include <EventInfo.h>

#endif  // _AnalyzerAPI_h_DEFINED
