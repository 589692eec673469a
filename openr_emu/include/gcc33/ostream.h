// ostream.h: g++ 3.3's backward header, which made the standard names it
// brings along visible without std::.
#ifndef AIBO_GCC33_OSTREAM_H
#define AIBO_GCC33_OSTREAM_H

#include <ostream>

using std::ostream;
using std::endl;
using std::ends;
using std::flush;

#endif
