// OTime.h: a calendar time as the robot's clock keeps it: seconds since
// 2000-01-01 00:00 UTC, and the time difference (hours from UTC) of the
// owner's time zone.
//
// The time difference is -12..12, or otimeTIME_DIF_UNDEF when unknown (the
// local time is then taken to be UTC).
#ifndef _OTime_h_DEFINED
#define _OTime_h_DEFINED

#include <time.h>
#include <Types.h>
#include <OPENR/OStatus.h>

const sbyte otimeTIME_DIF_UNDEF = 0x7F;

// The year the robot's clock counts from.
const int otimeSTART_YEAR = 2000;

class OCalendarTime;

class OTime {
    friend class OCalendarTime;

public:
    OTime();                          // clock 0, time difference undefined
    OTime(time_t clock, sbyte timeDif);
    OTime(const OTime& time);

    OTime& operator=(const OTime& time);

    // Comparisons look at the clock (UTC) only.
    bool operator<(const OTime& rhs) const;
    bool operator<=(const OTime& rhs) const;
    bool operator>(const OTime& rhs) const;
    bool operator>=(const OTime& rhs) const;
    bool operator==(const OTime& rhs) const;

    // Each returns oINVALID_ARG, changing nothing, for a time difference out
    // of range; oSUCCESS otherwise.
    OStatus Set(time_t clock, sbyte timeDif);
    OStatus SetClock(time_t clock);
    OStatus SetLocalTime(time_t localTime); // clock = localTime - timeDif hours
    OStatus SetTimeDif(sbyte timeDif);

    time_t GetClock() const;
    time_t GetLocalTime() const; // clock + timeDif hours
    sbyte GetTimeDif() const;

private:
    time_t clock_;
    sbyte timeDif_;
};

#endif /* _OTime_h_DEFINED */
