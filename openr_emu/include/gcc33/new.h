// new.h: g++ 3.3's backward header, which made the standard names it
// brings along visible without std::.
#ifndef AIBO_GCC33_NEW_H
#define AIBO_GCC33_NEW_H

#include <new>

using std::bad_alloc;
using std::nothrow_t;
using std::nothrow;
using std::new_handler;
using std::set_new_handler;

#endif
