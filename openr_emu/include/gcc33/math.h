// math.h: the C library's <math.h> as g++ 3.3 and newlib gave it to C++.
//
// There, <math.h> was newlib's own: the C99 classification names (isnan,
// signbit, ...) were macros, and no std:: functions of those names came into
// the global namespace. g++ 12's <math.h> wrapper includes <cmath> and, with
// C99 support, adds `using std::signbit;` and the rest. In C++98 mode this
// header takes the host's without the C99 part (see this folder's <cmath>) and
// gives the names back as macros, over the compiler's builtins, unless <cmath>
// was included first (g++ 3.3's <cmath> had removed them for good then: newlib's
// <math.h> was not read twice). With -std=c++11 or later, or in C, the host's
// header is left as it is.
#if defined(__cplusplus) && __cplusplus < 201103L

#ifndef AIBO_GCC33_MATH_H
#define AIBO_GCC33_MATH_H
#if !defined(AIBO_GCC33_CMATH)
#define AIBO_GCC33_MATH_MACROS 1
#endif
#include <cmath>
#include_next <math.h>
#if defined(AIBO_GCC33_MATH_MACROS)
#define fpclassify(x) __builtin_fpclassify(FP_NAN, FP_INFINITE, FP_NORMAL, FP_SUBNORMAL, FP_ZERO, x)
#define isfinite(x) __builtin_isfinite(x)
#define isinf(x) __builtin_isinf_sign(x)
#define isnan(x) __builtin_isnan(x)
#define isnormal(x) __builtin_isnormal(x)
#define signbit(x) __builtin_signbit(x)
#define isgreater(x, y) __builtin_isgreater(x, y)
#define isgreaterequal(x, y) __builtin_isgreaterequal(x, y)
#define isless(x, y) __builtin_isless(x, y)
#define islessequal(x, y) __builtin_islessequal(x, y)
#define islessgreater(x, y) __builtin_islessgreater(x, y)
#define isunordered(x, y) __builtin_isunordered(x, y)
#endif
#endif

#else
#include_next <math.h>
#endif
