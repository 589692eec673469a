// OCalendarTime.h: an OTime broken down into local date and time of day.
//
// year_ counts from otimeSTART_YEAR (0 is 2000); the fields are public, as
// on the robot. The date is the local one: the clock plus the time
// difference.
#ifndef _OCalendarTime_h_DEFINED
#define _OCalendarTime_h_DEFINED

#include <time.h>
#include <Types.h>
#include <OPENR/OStatus.h>
#include <OPENR/OTime.h>

// Days of the week (dow_).
const int ocldtdowSUNDAY = 0;
const int ocldtdowMONDAY = 1;
const int ocldtdowTUESDAY = 2;
const int ocldtdowWEDNESDAY = 3;
const int ocldtdowTHURSDAY = 4;
const int ocldtdowFRIDAY = 5;
const int ocldtdowSATURDAY = 6;

// 2000-01-01 was a Saturday.
const int ocldtSTART_DAY_OF_THE_WEEK = ocldtdowSATURDAY;

class OCalendarTime {
public:
    OCalendarTime(); // 2000-01-01 00:00:00, time difference 0
    OCalendarTime(time_t clock, sbyte timeDif);
    OCalendarTime(const OTime& time);
    OCalendarTime(const OCalendarTime& calendarTime);

    OCalendarTime& operator=(const OCalendarTime& calendarTime);

    // Comparisons look at the instant (local time less the time difference).
    bool operator<(const OCalendarTime& rhs) const;
    bool operator<=(const OCalendarTime& rhs) const;
    bool operator>(const OCalendarTime& rhs) const;
    bool operator>=(const OCalendarTime& rhs) const;
    bool operator==(const OCalendarTime& rhs) const;

    // oINVALID_ARG for a time difference out of range or a clock before 2000.
    OStatus SetTime(time_t clock, sbyte timeDif);
    OStatus SetTime(const OTime& time);

    // oFAIL unless ProperDate().
    OStatus GetTime(time_t* clock, sbyte* timeDif) const;
    OStatus GetTime(OTime* time) const;

    // Whether every field is in range (the day of the week is not checked).
    bool ProperDate() const;
    // Sets dow_ from the date; oFAIL unless ProperDate().
    OStatus CorrectDayOfTheWeek();

    void Print() const;             // Sprint's text and a newline, to the console
    void Sprint(char* str) const;   // "2000/01/01 00:00:00", 20 bytes with the NUL
    void RFC2822(char* str) const;  // "Sat, 01 Jan 2000 00:00:00 +0000", 32 bytes

    int year_;  // years since otimeSTART_YEAR
    int month_; // 1..12
    int day_;   // 1..31
    int hour_;  // 0..23
    int min_;   // 0..59
    int sec_;   // 0..59
    int dow_;   // ocldtdow*
    sbyte timeDif_; // hours from UTC, -12..12
};

// Whether year (Gregorian, or counted from 2000) is a leap year.
inline bool LeapYear(int year) {
    return (year % 4 == 0) && !((year % 100 == 0) && (year % 400 != 0));
}

#endif /* _OCalendarTime_h_DEFINED */
