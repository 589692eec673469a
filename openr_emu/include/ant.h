// ant.h: everything a program needs to talk to ANT, the AIBO's network stack
// (the IPStack object).
//
// Networking is not emulated yet: every message a program sends to the stack
// fails with the stack's own failure code (ANT_FAIL, TCP_FAIL, ...), and the
// first use of each call logs one warning.
#ifndef _ant_H_
#define _ant_H_

#include <antTypes.h>
#include <antEnvMsg.h>
#include <antSharedBuffer.h>
#include <antModuleRef.h>

#endif
