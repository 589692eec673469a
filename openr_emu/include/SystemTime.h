// SystemTime.h: time since boot, seconds and microseconds.
//
// GetSystemTime() fills one; on the emulator it is virtual time, which advances
// with the scheduler, not with the wall clock.
#ifndef _SystemTime_h_DEFINED
#define _SystemTime_h_DEFINED

#include <Types.h>

struct structSystemTime {
    longword seconds;
    longword useconds;
};

#ifdef __cplusplus
struct SystemTime : structSystemTime {
    SystemTime() { seconds = 0; useconds = 0; }
    SystemTime(longword sec, longword usec) { seconds = sec; useconds = usec; }
    Boolean IsValid() { return !(seconds == 0xffffffff && useconds == 0xffffffff); }
    void MakeInvalid() { seconds = 0xffffffff; useconds = 0xffffffff; }
};

inline int operator<(const SystemTime& a, const SystemTime& b) {
    return a.seconds < b.seconds || (a.seconds == b.seconds && a.useconds < b.useconds);
}

inline SystemTime operator+(const SystemTime& a, const SystemTime& b) {
    SystemTime t(a.seconds + b.seconds, a.useconds + b.useconds);
    if (t.useconds >= 1000000) {
        t.seconds++;
        t.useconds -= 1000000;
    }
    return t;
}

inline SystemTime operator-(const SystemTime& a, const SystemTime& b) {
    SystemTime t(a.seconds - b.seconds, 0);
    if (a.useconds < b.useconds) {
        t.useconds = 1000000 + a.useconds - b.useconds;
        t.seconds--;
    } else {
        t.useconds = a.useconds - b.useconds;
    }
    return t;
}
#else
typedef struct structSystemTime SystemTime;
#endif

#endif /* _SystemTime_h_DEFINED */
