/* string.h: the host's <string.h>, plus newlib's spellings of the
 * case-insensitive comparisons, which robot code of the era used. */
#ifndef AIBO_GCC33_STRING_H
#define AIBO_GCC33_STRING_H

#include_next <string.h>
#include <strings.h>

#ifndef stricmp
#define stricmp strcasecmp
#endif
#ifndef strnicmp
#define strnicmp strncasecmp
#endif
#ifndef strcmpi
#define strcmpi strcasecmp
#endif
#ifndef strncmpi
#define strncmpi strncasecmp
#endif

#endif
