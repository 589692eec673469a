// DownloaderError.h: module loader errors (none are raised by the emulator).
#ifndef _DownloaderError_h_DEFINED
#define _DownloaderError_h_DEFINED
#include <Types.h>
#include <SystemError.h>

const sError sNOMODULE = SystemErrorBase + 80;
const sError sBADFORMATMODULE = SystemErrorBase + 81;
const sError sBADCONFIGMODULE = SystemErrorBase + 82;
const sError sOBLETNOTFOUND = SystemErrorBase + 83;
const sError sOBLETNAMETOOLONG = SystemErrorBase + 84;
#endif
