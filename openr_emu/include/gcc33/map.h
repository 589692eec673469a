// map.h: g++ 3.3's backward header, which made the standard names it
// brings along visible without std::.
#ifndef AIBO_GCC33_MAP_H
#define AIBO_GCC33_MAP_H

#include <map>

using std::map;

#endif
