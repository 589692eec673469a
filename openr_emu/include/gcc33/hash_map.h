// hash_map.h: g++ 3.3's backward header, which made the standard names it
// brings along visible without std::.
#ifndef AIBO_GCC33_HASH_MAP_H
#define AIBO_GCC33_HASH_MAP_H

#include <hash_map>

using __gnu_cxx::hash_map;
using __gnu_cxx::hash_multimap;

#endif
