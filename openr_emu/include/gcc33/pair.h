// pair.h: g++ 3.3's backward header, which made the standard names it
// brings along visible without std::.
#ifndef AIBO_GCC33_PAIR_H
#define AIBO_GCC33_PAIR_H

#include <utility>

using std::pair;
using std::make_pair;

#endif
