// ContextInfo.h: Thread contexts.
//
// Aperios' own internals, which robot code has no use for on the emulator; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _ContextInfo_h_DEFINED
#define _ContextInfo_h_DEFINED

#include <Types.h>
#include <CPURegisterInfo.h>

#endif  // _ContextInfo_h_DEFINED
