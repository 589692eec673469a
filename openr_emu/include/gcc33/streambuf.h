// streambuf.h: g++ 3.3's backward header, which made the standard names it
// brings along visible without std::.
#ifndef AIBO_GCC33_STREAMBUF_H
#define AIBO_GCC33_STREAMBUF_H

#include <streambuf>

using std::streambuf;

#endif
