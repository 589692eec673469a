// algobase.h: g++ 3.3's backward header, which made the standard names it
// brings along visible without std::.
#ifndef AIBO_GCC33_ALGOBASE_H
#define AIBO_GCC33_ALGOBASE_H

#include <algorithm>

using std::min;
using std::max;
using std::swap;
using std::copy;
using std::copy_backward;
using std::fill;
using std::fill_n;
using std::equal;
using std::lexicographical_compare;
using std::mismatch;
using std::iter_swap;

#endif
