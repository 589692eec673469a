// AnalyzerError.h: The analyser's error codes.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _AnalyzerError_h_DEFINED
#define _AnalyzerError_h_DEFINED

#endif  // _AnalyzerError_h_DEFINED
