// time.cpp: OTime and OCalendarTime (the robot's clock counts seconds from 2000-01-01 UTC, with
// a time difference in whole hours) and the OPENR:: clock calls, which read the host's clock
// and time zone.
#include <OPENR/OPENRAPI.h>

#include <OPENR/OCalendarTime.h>
#include <OPENR/OSyslog.h>
#include <OPENR/OTime.h>

#include <ctime>

#include "openrapi_internal.h"

namespace openr {
namespace {

// Seconds from 1970-01-01 to 2000-01-01 00:00 UTC, where the robot's clock starts.
const time_t kUnixSecondsAt2000 = 946684800;
const long kSecondsPerDay = 86400;

bool ValidTimeDif(sbyte time_dif) {
    return time_dif == otimeTIME_DIF_UNDEF || (time_dif >= -12 && time_dif <= 12);
}

// The offset of a time difference in seconds (an undefined one counts as UTC).
long TimeDifSeconds(sbyte time_dif) {
    return time_dif == otimeTIME_DIF_UNDEF ? 0 : 3600L * time_dif;
}

// Days from 2000-01-01 to the Gregorian date year-month-day.
long DaysFromCivil(long year, int month, int day) {
    year -= month <= 2 ? 1 : 0;
    const long era = (year >= 0 ? year : year - 399) / 400;
    const long year_of_era = year - era * 400;
    const long day_of_year = (153L * (month + (month > 2 ? -3 : 9)) + 2) / 5 + day - 1;
    const long day_of_era = year_of_era * 365 + year_of_era / 4 - year_of_era / 100 + day_of_year;
    const long days_from_1970 = era * 146097 + day_of_era - 719468;
    return days_from_1970 - 10957;  // 10957 days from 1970-01-01 to 2000-01-01
}

// The Gregorian date that is days after 2000-01-01.
void CivilFromDays(long days, long* year, int* month, int* day) {
    const long z = days + 10957 + 719468;
    const long era = (z >= 0 ? z : z - 146096) / 146097;
    const long day_of_era = z - era * 146097;
    const long year_of_era =
        (day_of_era - day_of_era / 1460 + day_of_era / 36524 - day_of_era / 146096) / 365;
    const long day_of_year = day_of_era - (365 * year_of_era + year_of_era / 4 - year_of_era / 100);
    const long mp = (5 * day_of_year + 2) / 153;
    *day = (int)(day_of_year - (153 * mp + 2) / 5 + 1);
    *month = (int)(mp < 10 ? mp + 3 : mp - 9);
    *year = year_of_era + era * 400 + (*month <= 2 ? 1 : 0);
}

int DaysInMonth(int year, int month) {
    static const int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    if (month == 2 && LeapYear(year)) return 29;
    return kDays[month - 1];
}

// 0 (Sunday) .. 6 for the date days after 2000-01-01, a Saturday.
int DayOfWeek(long days) { return (int)(((days + ocldtSTART_DAY_OF_THE_WEEK) % 7 + 7) % 7); }

// The host time zone's offset from UTC at when, in whole hours, -12..12.
sbyte HostTimeDifference(time_t when) {
    struct tm local;
    if (localtime_r(&when, &local) == NULL) return 0;
    long hours = local.tm_gmtoff / 3600;
    if (hours < -12) hours = -12;
    if (hours > 12) hours = 12;
    return (sbyte)hours;
}

}  // namespace
}  // namespace openr

using openr::Unsupported;

// ---------------------------------------------------------------------------
// OTime
// ---------------------------------------------------------------------------
OTime::OTime() : clock_(0), timeDif_(otimeTIME_DIF_UNDEF) {}

OTime::OTime(time_t clock, sbyte timeDif) : clock_(clock), timeDif_(otimeTIME_DIF_UNDEF) {
    if (openr::ValidTimeDif(timeDif)) timeDif_ = timeDif;
}

OTime::OTime(const OTime& time) : clock_(time.clock_), timeDif_(time.timeDif_) {}

OTime& OTime::operator=(const OTime& time) {
    clock_ = time.clock_;
    timeDif_ = time.timeDif_;
    return *this;
}

bool OTime::operator<(const OTime& rhs) const { return clock_ < rhs.clock_; }
bool OTime::operator<=(const OTime& rhs) const { return clock_ <= rhs.clock_; }
bool OTime::operator>(const OTime& rhs) const { return clock_ > rhs.clock_; }
bool OTime::operator>=(const OTime& rhs) const { return clock_ >= rhs.clock_; }
bool OTime::operator==(const OTime& rhs) const { return clock_ == rhs.clock_; }

OStatus OTime::Set(time_t clock, sbyte timeDif) {
    if (!openr::ValidTimeDif(timeDif)) return oINVALID_ARG;
    clock_ = clock;
    timeDif_ = timeDif;
    return oSUCCESS;
}

OStatus OTime::SetClock(time_t clock) {
    clock_ = clock;
    return oSUCCESS;
}

OStatus OTime::SetLocalTime(time_t localTime) {
    clock_ = localTime - openr::TimeDifSeconds(timeDif_);
    return oSUCCESS;
}

OStatus OTime::SetTimeDif(sbyte timeDif) {
    if (!openr::ValidTimeDif(timeDif)) return oINVALID_ARG;
    timeDif_ = timeDif;
    return oSUCCESS;
}

time_t OTime::GetClock() const { return clock_; }
time_t OTime::GetLocalTime() const { return clock_ + openr::TimeDifSeconds(timeDif_); }
sbyte OTime::GetTimeDif() const { return timeDif_; }

// ---------------------------------------------------------------------------
// OCalendarTime
// ---------------------------------------------------------------------------
namespace openr {
namespace {

// value brought into lo..hi (for printing fixed-width fields).
int Clamp(int value, int lo, int hi) { return value < lo ? lo : (value > hi ? hi : value); }

// The local seconds since 2000 that the fields of t name.
long long LocalSeconds(const OCalendarTime& t) {
    const long days = DaysFromCivil(otimeSTART_YEAR + (long)t.year_, t.month_, t.day_);
    return (long long)days * kSecondsPerDay + 3600LL * t.hour_ + 60LL * t.min_ + t.sec_;
}

// The instant (UTC seconds since 2000) that t names.
long long Instant(const OCalendarTime& t) { return LocalSeconds(t) - TimeDifSeconds(t.timeDif_); }

}  // namespace
}  // namespace openr

OCalendarTime::OCalendarTime()
    : year_(0), month_(1), day_(1), hour_(0), min_(0), sec_(0), dow_(ocldtSTART_DAY_OF_THE_WEEK),
      timeDif_(0) {}

OCalendarTime::OCalendarTime(time_t clock, sbyte timeDif)
    : year_(0), month_(1), day_(1), hour_(0), min_(0), sec_(0), dow_(ocldtSTART_DAY_OF_THE_WEEK),
      timeDif_(0) {
    SetTime(clock, timeDif);
}

OCalendarTime::OCalendarTime(const OTime& time)
    : year_(0), month_(1), day_(1), hour_(0), min_(0), sec_(0), dow_(ocldtSTART_DAY_OF_THE_WEEK),
      timeDif_(0) {
    SetTime(time);
}

OCalendarTime::OCalendarTime(const OCalendarTime& t)
    : year_(t.year_), month_(t.month_), day_(t.day_), hour_(t.hour_), min_(t.min_), sec_(t.sec_),
      dow_(t.dow_), timeDif_(t.timeDif_) {}

OCalendarTime& OCalendarTime::operator=(const OCalendarTime& t) {
    year_ = t.year_;
    month_ = t.month_;
    day_ = t.day_;
    hour_ = t.hour_;
    min_ = t.min_;
    sec_ = t.sec_;
    dow_ = t.dow_;
    timeDif_ = t.timeDif_;
    return *this;
}

bool OCalendarTime::operator<(const OCalendarTime& rhs) const {
    return openr::Instant(*this) < openr::Instant(rhs);
}
bool OCalendarTime::operator<=(const OCalendarTime& rhs) const {
    return openr::Instant(*this) <= openr::Instant(rhs);
}
bool OCalendarTime::operator>(const OCalendarTime& rhs) const {
    return openr::Instant(*this) > openr::Instant(rhs);
}
bool OCalendarTime::operator>=(const OCalendarTime& rhs) const {
    return openr::Instant(*this) >= openr::Instant(rhs);
}
bool OCalendarTime::operator==(const OCalendarTime& rhs) const {
    return openr::Instant(*this) == openr::Instant(rhs);
}

OStatus OCalendarTime::SetTime(time_t clock, sbyte timeDif) {
    if (!openr::ValidTimeDif(timeDif)) return oINVALID_ARG;
    const long long local = (long long)clock + openr::TimeDifSeconds(timeDif);
    if (local < 0) return oINVALID_ARG;
    const long days = (long)(local / openr::kSecondsPerDay);
    const long seconds_of_day = (long)(local % openr::kSecondsPerDay);
    long year = 0;
    openr::CivilFromDays(days, &year, &month_, &day_);
    year_ = (int)(year - otimeSTART_YEAR);
    hour_ = (int)(seconds_of_day / 3600);
    min_ = (int)(seconds_of_day / 60 % 60);
    sec_ = (int)(seconds_of_day % 60);
    dow_ = openr::DayOfWeek(days);
    timeDif_ = timeDif;
    return oSUCCESS;
}

OStatus OCalendarTime::SetTime(const OTime& time) { return SetTime(time.clock_, time.timeDif_); }

OStatus OCalendarTime::GetTime(time_t* clock, sbyte* timeDif) const {
    if (clock == NULL || timeDif == NULL) return oINVALID_ARG;
    if (!ProperDate()) return oFAIL;
    *clock = (time_t)openr::Instant(*this);
    *timeDif = timeDif_;
    return oSUCCESS;
}

OStatus OCalendarTime::GetTime(OTime* time) const {
    if (time == NULL) return oINVALID_ARG;
    time_t clock = 0;
    sbyte time_dif = 0;
    const OStatus status = GetTime(&clock, &time_dif);
    if (status != oSUCCESS) return status;
    time->clock_ = clock;
    time->timeDif_ = time_dif;
    return oSUCCESS;
}

bool OCalendarTime::ProperDate() const {
    if (year_ < 0 || month_ < 1 || month_ > 12) return false;
    if (day_ < 1 || day_ > openr::DaysInMonth(otimeSTART_YEAR + year_, month_)) return false;
    if (hour_ < 0 || hour_ > 23 || min_ < 0 || min_ > 59 || sec_ < 0 || sec_ > 59) return false;
    return openr::ValidTimeDif(timeDif_);
}

OStatus OCalendarTime::CorrectDayOfTheWeek() {
    if (!ProperDate()) return oFAIL;
    dow_ = openr::DayOfWeek(openr::DaysFromCivil(otimeSTART_YEAR + year_, month_, day_));
    return oSUCCESS;
}

void OCalendarTime::Print() const {
    char text[32];
    Sprint(text);
    osysprint("%s\n", text);
}

void OCalendarTime::Sprint(char* str) const {
    if (str == NULL) return;
    using openr::Clamp;
    std::snprintf(str, 20, "%04d/%02d/%02d %02d:%02d:%02d", Clamp(otimeSTART_YEAR + year_, 0, 9999),
                  Clamp(month_, 0, 99), Clamp(day_, 0, 99), Clamp(hour_, 0, 99), Clamp(min_, 0, 99),
                  Clamp(sec_, 0, 99));
}

void OCalendarTime::RFC2822(char* str) const {
    static const char* const kDays[7] = {"Sun", "Mon", "Tue", "Wed", "Thu", "Fri", "Sat"};
    static const char* const kMonths[12] = {"Jan", "Feb", "Mar", "Apr", "May", "Jun",
                                            "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};
    if (str == NULL) return;
    int dow = dow_;
    if (ProperDate())
        dow = openr::DayOfWeek(openr::DaysFromCivil(otimeSTART_YEAR + year_, month_, day_));
    const char* day_name = (dow >= 0 && dow < 7) ? kDays[dow] : "???";
    const char* month_name = (month_ >= 1 && month_ <= 12) ? kMonths[month_ - 1] : "???";
    // RFC 2822 writes an unknown local offset as -0000.
    const bool unknown = timeDif_ == otimeTIME_DIF_UNDEF;
    const char sign = (unknown || timeDif_ < 0) ? '-' : '+';
    const int hours = unknown ? 0 : (timeDif_ < 0 ? -timeDif_ : timeDif_);
    using openr::Clamp;
    std::snprintf(str, 32, "%.3s, %02d %.3s %04d %02d:%02d:%02d %c%02d00", day_name,
                  Clamp(day_, 0, 99), month_name, Clamp(otimeSTART_YEAR + year_, 0, 9999),
                  Clamp(hour_, 0, 99), Clamp(min_, 0, 99), Clamp(sec_, 0, 99), sign,
                  Clamp(hours, 0, 99));
}

namespace OPENR {

OStatus SetTime(const OTime& time) { return Unsupported("OPENR::SetTime", oNOT_SUPPORTED); }

OStatus GetTime(OTime* time) {
    if (time == NULL) return oINVALID_ARG;
    const time_t now = std::time(NULL);
    return time->Set(now - openr::kUnixSecondsAt2000, openr::HostTimeDifference(now));
}

OStatus SetTimeDifference(sbyte timeDifference) {
    return Unsupported("OPENR::SetTimeDifference", oNOT_SUPPORTED);
}

OStatus GetTimeDifference(sbyte* timeDifference) {
    if (timeDifference == NULL) return oINVALID_ARG;
    *timeDifference = openr::HostTimeDifference(std::time(NULL));
    return oSUCCESS;
}

}  // namespace OPENR
