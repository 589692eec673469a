// AnalyzerTypes.h: The analyser's types.
//
// The analyser is Aperios' window on its own state (execution spaces, threads, message
// queues, memory); its calls answer with an sError under their own name.
#ifndef _AnalyzerTypes_h_DEFINED
#define _AnalyzerTypes_h_DEFINED

#include <Types.h>

typedef sError azrError;

#endif  // _AnalyzerTypes_h_DEFINED
