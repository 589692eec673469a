// Time_a.h: RelativeTime, the duration type of kernel time events.
#ifndef _Time_a_h_DEFINED
#define _Time_a_h_DEFINED

#include <Types.h>
#include <SystemTime.h>

#ifdef __cplusplus
struct RelativeTime {
    longword sec;
    longword msec;
    RelativeTime() : sec(0), msec(0) {}
    RelativeTime(longword sc) : sec(sc), msec(0) {}
    RelativeTime(longword sc, longword msc) : sec(sc), msec(msc) {}
};

inline int operator==(const RelativeTime& a, const RelativeTime& b) {
    return a.sec == b.sec && a.msec == b.msec;
}

inline RelativeTime ConvertToRelativeTime(const SystemTime& t) {
    return RelativeTime(t.seconds, t.useconds / 1000);
}

inline SystemTime ConvertToSystemTime(const RelativeTime& t) {
    return SystemTime(t.sec + t.msec / 1000, (t.msec % 1000) * 1000);
}
#else
typedef struct RelativeTime {
    longword sec;
    longword msec;
} RelativeTime;
#endif

struct InternalTime {
    int day;      /* days since 1900-01-01 */
    longword sec; /* seconds since midnight */
    int msec;
};

#endif
