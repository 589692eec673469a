// tempbuf.h: g++ 3.3's backward header, which made the standard names it
// brings along visible without std::.
#ifndef AIBO_GCC33_TEMPBUF_H
#define AIBO_GCC33_TEMPBUF_H

#include <memory>

using std::get_temporary_buffer;
using std::return_temporary_buffer;

#endif
