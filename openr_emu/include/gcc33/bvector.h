// bvector.h: g++ 3.3's backward header, which made the standard names it
// brings along visible without std::.
#ifndef AIBO_GCC33_BVECTOR_H
#define AIBO_GCC33_BVECTOR_H

#include <vector>

using std::vector;

#endif
