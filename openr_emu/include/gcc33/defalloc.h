// defalloc.h: g++ 3.3's backward header, which made the standard names it
// brings along visible without std::.
#ifndef AIBO_GCC33_DEFALLOC_H
#define AIBO_GCC33_DEFALLOC_H

#include <memory>

using std::allocator;

#endif
