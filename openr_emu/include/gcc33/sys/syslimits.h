/* sys/syslimits.h: newlib's system limits, as the robot's C library had them,
 * wherever the host's <limits.h> leaves one undefined. */
#ifndef AIBO_GCC33_SYS_SYSLIMITS_H
#define AIBO_GCC33_SYS_SYSLIMITS_H

#include <limits.h>

#ifndef ARG_MAX
#define ARG_MAX 65536
#endif
#ifndef CHILD_MAX
#define CHILD_MAX 40
#endif
#ifndef LINK_MAX
#define LINK_MAX 32767
#endif
#ifndef MAX_CANON
#define MAX_CANON 255
#endif
#ifndef MAX_INPUT
#define MAX_INPUT 255
#endif
#ifndef NAME_MAX
#define NAME_MAX 255
#endif
#ifndef NGROUPS_MAX
#define NGROUPS_MAX 16
#endif
#ifndef OPEN_MAX
#define OPEN_MAX 64
#endif
#ifndef PATH_MAX
#define PATH_MAX 1024
#endif
#ifndef PIPE_BUF
#define PIPE_BUF 512
#endif
#ifndef IOV_MAX
#define IOV_MAX 1024
#endif
#ifndef BC_BASE_MAX
#define BC_BASE_MAX 99
#endif
#ifndef BC_DIM_MAX
#define BC_DIM_MAX 2048
#endif
#ifndef BC_SCALE_MAX
#define BC_SCALE_MAX 99
#endif
#ifndef BC_STRING_MAX
#define BC_STRING_MAX 1000
#endif
#ifndef COLL_WEIGHTS_MAX
#define COLL_WEIGHTS_MAX 0
#endif
#ifndef EXPR_NEST_MAX
#define EXPR_NEST_MAX 32
#endif
#ifndef LINE_MAX
#define LINE_MAX 2048
#endif
#ifndef RE_DUP_MAX
#define RE_DUP_MAX 255
#endif

#endif
