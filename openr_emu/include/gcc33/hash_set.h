// hash_set.h: g++ 3.3's backward header, which made the standard names it
// brings along visible without std::.
#ifndef AIBO_GCC33_HASH_SET_H
#define AIBO_GCC33_HASH_SET_H

#include <hash_set>

using __gnu_cxx::hash_set;
using __gnu_cxx::hash_multiset;

#endif
