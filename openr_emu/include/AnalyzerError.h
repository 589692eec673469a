// AnalyzerError.h: The analyser's status codes.
//
// Success and failure are the system's own (sSUCCESS and sFAIL, 0 and 2); the analyser's
// own codes start at 2000.
#ifndef _AnalyzerError_h_DEFINED
#define _AnalyzerError_h_DEFINED

#define azrSUCCESS 0
#define azrFAIL 2

#define azrErrorBASE 2000

#define azrINVALIDARG (azrErrorBASE + 1)
#define azrNOTSUPPORTED (azrErrorBASE + 2)

#endif  // _AnalyzerError_h_DEFINED
