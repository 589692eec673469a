// iostream.h: g++ 3.3's backward header, which made the standard names it
// brings along visible without std::.
#ifndef AIBO_GCC33_IOSTREAM_H
#define AIBO_GCC33_IOSTREAM_H

#include <iostream>

using std::iostream;
using std::istream;
using std::ostream;
using std::ios;
using std::streambuf;
using std::cin;
using std::cout;
using std::cerr;
using std::clog;
using std::endl;
using std::ends;
using std::flush;
using std::ws;

#endif
