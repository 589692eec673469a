// istream.h: g++ 3.3's backward header, which made the standard names it
// brings along visible without std::.
#ifndef AIBO_GCC33_ISTREAM_H
#define AIBO_GCC33_ISTREAM_H

#include <istream>

using std::istream;
using std::iostream;
using std::ws;

#endif
