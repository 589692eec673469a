// deque.h: g++ 3.3's backward header, which made the standard names it
// brings along visible without std::.
#ifndef AIBO_GCC33_DEQUE_H
#define AIBO_GCC33_DEQUE_H

#include <deque>

using std::deque;

#endif
