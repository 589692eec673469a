// ant.h: everything a program needs to talk to ANT, the AIBO's network stack
// (the IPStack object).
//
// The stack is the system object "IPStack"; every request is a message to it
// (antEnvMsg::Call or Send), answered with the codes of TCPEndpointMsg.h,
// UDPEndpointMsg.h, DNSEndpointErr.h and antTypes.h.
#ifndef _ant_H_
#define _ant_H_

#include <antTypes.h>
#include <antEnvMsg.h>
#include <antSharedBuffer.h>
#include <antModuleRef.h>

#endif
