// DownloaderError.h: module loader errors (none are raised by the emulator).
#ifndef _DownloaderError_h_DEFINED
#define _DownloaderError_h_DEFINED
#include <SystemError.h>
#endif
