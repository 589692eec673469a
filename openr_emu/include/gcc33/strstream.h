// strstream.h: g++ 3.3's backward header, which made the standard names it
// brings along visible without std::.
#ifndef AIBO_GCC33_STRSTREAM_H
#define AIBO_GCC33_STRSTREAM_H

#include <strstream>

using std::strstreambuf;
using std::istrstream;
using std::ostrstream;
using std::strstream;

#endif
