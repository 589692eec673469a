// algo.h: g++ 3.3's backward header, which made the standard names it
// brings along visible without std::.
#ifndef AIBO_GCC33_ALGO_H
#define AIBO_GCC33_ALGO_H

#include <algorithm>

using std::min;
using std::max;
using std::swap;
using std::copy;
using std::fill;
using std::find;
using std::find_if;
using std::for_each;
using std::sort;
using std::stable_sort;
using std::reverse;
using std::unique;
using std::remove;
using std::remove_if;
using std::replace;
using std::count;
using std::count_if;
using std::lower_bound;
using std::upper_bound;
using std::binary_search;
using std::equal_range;
using std::merge;
using std::random_shuffle;
using std::transform;

#endif
