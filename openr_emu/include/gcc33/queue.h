// queue.h: g++ 3.3's backward header, which made the standard names it
// brings along visible without std::.
#ifndef AIBO_GCC33_QUEUE_H
#define AIBO_GCC33_QUEUE_H

#include <queue>

using std::queue;
using std::priority_queue;

#endif
