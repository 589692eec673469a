// AnalyzerTypes.h: The analyser's types.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _AnalyzerTypes_h_DEFINED
#define _AnalyzerTypes_h_DEFINED

#include <Types.h>

#endif  // _AnalyzerTypes_h_DEFINED
