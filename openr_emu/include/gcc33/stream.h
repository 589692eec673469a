// stream.h: g++ 3.3's backward header; it gave what iostream.h gives.
#ifndef AIBO_GCC33_STREAM_H
#define AIBO_GCC33_STREAM_H

#include "iostream.h"

#endif
