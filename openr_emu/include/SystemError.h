// SystemError.h: the Aperios kernel's status codes (sError).
#ifndef _SystemError_h_DEFINED
#define _SystemError_h_DEFINED

#define sSUCCESS 0
#define sErrorBASE 0
#define SystemCommonErrorBase (sErrorBASE + 0)
#define sUNDEF (SystemCommonErrorBase + 1)
#define sFAIL (SystemCommonErrorBase + 2)
#define sNOTSUPPORTED (SystemCommonErrorBase + 3)
#define sNOTENOUGHRES (SystemCommonErrorBase + 4)
#define sINVALIDARG (SystemCommonErrorBase + 5)
#define sNOMEMORY (SystemCommonErrorBase + 6)
#define sINVALIDOID (SystemCommonErrorBase + 7)
#define sNOTIMPLYET (SystemCommonErrorBase + 9)
#define SystemErrorBase (sErrorBASE + 10)

#endif
