// SharedMemoryHeader.h: The header libObjectComm keeps at the start of a shared region.
//
// Part of Sony's libraries' insides, which the emulator's libraries do not share; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _SharedMemoryHeader_h_DEFINED
#define _SharedMemoryHeader_h_DEFINED

#include <MCOOP.h>
#include <OPENR/ODataFormats.h>

#endif  // _SharedMemoryHeader_h_DEFINED
