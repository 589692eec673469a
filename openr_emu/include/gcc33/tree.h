// tree.h: g++ 3.3's backward header, which made the standard names it
// brings along visible without std::.
#ifndef AIBO_GCC33_TREE_H
#define AIBO_GCC33_TREE_H

#include <map>
#include <set>

#endif
