// MemoryMapAgent.h: libObjectComm's map of attached shared regions.
//
// Part of Sony's libraries' insides, which the emulator's libraries do not share; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _MemoryMapAgent_h_DEFINED
#define _MemoryMapAgent_h_DEFINED

#include <Types.h>
#include <map>
#include <OPENR/OPENR.h>

#endif  // _MemoryMapAgent_h_DEFINED
