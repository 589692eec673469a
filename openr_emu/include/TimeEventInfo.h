// TimeEventInfo.h: what SetTimeEvent() is told: when first, and how often after.
#ifndef _TimeEventInfo_h_DEFINED
#define _TimeEventInfo_h_DEFINED

#include <Types.h>
#include <Time_a.h>

#ifdef __cplusplus
struct TimeEventInfo {
    typedef enum { Periodic, NonPeriodic } EventType;
    typedef enum { ExceedStartImmediate = 0x00000000, ExceedStartError = 0x00010000 } EventAttr;
    RelativeTime relativeTime;
    RelativeTime periodicTime;
};

// A time event relative to now; a zero period makes it fire once.
struct TimeEventInfoWithRelativeTime : public TimeEventInfo {
    bool isRelativeTime;
    EventType eventType;
    longword eventAttr;

    TimeEventInfoWithRelativeTime(RelativeTime rel, RelativeTime period = 0,
                                  longword attr = TimeEventInfo::ExceedStartImmediate) {
        Set(rel, period, attr);
    }
    TimeEventInfoWithRelativeTime(EventType type, RelativeTime rel) { Set(type, rel); }

    void Set(RelativeTime rel, RelativeTime period = 0,
             longword attr = TimeEventInfo::ExceedStartImmediate) {
        isRelativeTime = true;
        relativeTime = rel;
        periodicTime = period;
        eventAttr = attr;
        eventType = (period.sec == 0 && period.msec == 0) ? NonPeriodic : Periodic;
    }
    void Set(EventType type, RelativeTime rel) {
        isRelativeTime = true;
        eventType = type;
        eventAttr = ExceedStartImmediate;
        relativeTime = rel;
        periodicTime = (type == NonPeriodic) ? RelativeTime(0) : rel;
    }
};
#else
typedef enum { Periodic, NonPeriodic } EventType;
typedef struct TimeEventInfo {
    RelativeTime relativeTime;
    RelativeTime periodicTime;
} TimeEventInfo;
#endif

#endif
