// Util.h: small helpers of the ANT network library: MIN, MAX, min and max
// (each only where not defined yet).
#ifndef _Util_h_DEFINED_
#define _Util_h_DEFINED_

#include <ant.h>

#ifndef MIN
#define MIN(x, y) ((x) < (y) ? (x) : (y))
#endif
#ifndef MAX
#define MAX(x, y) ((x) > (y) ? (x) : (y))
#endif
#ifndef min
#define min(x, y) ((x) < (y) ? (x) : (y))
#endif
#ifndef max
#define max(x, y) ((x) > (y) ? (x) : (y))
#endif

#endif  // _Util_h_DEFINED_
