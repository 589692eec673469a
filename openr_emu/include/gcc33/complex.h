// complex.h: in C++, g++ 3.3's backward header, which made the standard names it
// brings along visible without std::.
#ifndef AIBO_GCC33_COMPLEX_H
#define AIBO_GCC33_COMPLEX_H

#ifdef __cplusplus
#include <complex>

using std::complex;
#else
#include_next <complex.h>  // C99's, for C code
#endif

#endif
