// DataManager.h: libObjectComm's bookkeeping of received data.
//
// Part of Sony's libraries' insides, which the emulator's libraries do not share; the
// name exists, with Sony's includes, so that code including it still compiles.
#ifndef _DataManager_h_DEFINED
#define _DataManager_h_DEFINED

#include <list>
#include <Types.h>
#include <OPENR/OPENR.h>
#include <OPENR/ObjcommTypes.h>
#include <OPENR/RCRegion.h>

#endif  // _DataManager_h_DEFINED
