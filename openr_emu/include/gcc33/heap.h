// heap.h: g++ 3.3's backward header, which made the standard names it
// brings along visible without std::.
#ifndef AIBO_GCC33_HEAP_H
#define AIBO_GCC33_HEAP_H

#include <algorithm>

using std::push_heap;
using std::pop_heap;
using std::make_heap;
using std::sort_heap;

#endif
