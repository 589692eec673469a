// vector.h: g++ 3.3's backward header, which made the standard names it
// brings along visible without std::.
#ifndef AIBO_GCC33_VECTOR_H
#define AIBO_GCC33_VECTOR_H

#include <vector>

using std::vector;

#endif
