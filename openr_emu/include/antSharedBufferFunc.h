// antSharedBufferFunc.h: on the robot, the stack-internal half of
// antSharedBuffer. Programs never need it; it is kept so that an include of it
// still compiles.
#ifndef _antSharedBufferFunc_H_
#define _antSharedBufferFunc_H_

#include <antTypes.h>

#endif
