// multiset.h: g++ 3.3's backward header, which made the standard names it
// brings along visible without std::.
#ifndef AIBO_GCC33_MULTISET_H
#define AIBO_GCC33_MULTISET_H

#include <set>

using std::multiset;

#endif
