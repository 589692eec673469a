// openrapi.cpp: the OPENR:: system calls (OPENRAPI.h) and the out-of-line
// members of the SDK's value classes: OFbkImage, OPowerStatus, OBootCondition,
// OTime, OCalendarTime, the command values, and the ODataArchive:: calls.
//
// Opening and closing primitives works against the ERS-210 primitive table
// (src/body/ers210_primitives.h), and command vectors are laid out in the
// kernel's shared memory regions; the body, camera, sound and power calls
// reach the virtual ERS-210 (src/body, src/camera, src/sound). The
// calls not emulated (ODataArchive, the sync keys, ControlPrimitive's
// unknown requests) go through openr::Unsupported(), which logs one warning
// per call the first time it is made and returns the status OPENRAPI.h
// documents for that call. FindDesignData and DeleteDesignData live in
// designdata.cpp.
#include <OPENR/OPENRAPI.h>

#include <OPENR/OCalendarTime.h>
#include <OPENR/ODataArchive.h>
#include <OPENR/OFbkImage.h>
#include <OPENR/OSyslog.h>
#include <OPENR/OTime.h>

#include <MCOOP.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <map>
#include <mutex>
#include <string>

#include "aperios/first_time.h"
#include "aperios/kernel.h"

#include "../body/ers210_primitives.h"
#include "../body/joints.h"
#include "../body/sensors.h"
#include "../body/power.h"
#include "../camera/camera_settings.h"
#include "../camera/cdt_state.h"

namespace openr {
namespace {

// Logs "<call> is not emulated yet" the first time call is made, and returns
// status. Every call the emulator does not provide yet goes through here.
OStatus Unsupported(const char* call, OStatus status) {
    static aperios::FirstTime first;
    if (first(call)) osyslog(osyslogWARNING, "%s is not emulated yet", call);
    return status;
}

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

// How many bands a camera layer has per row: 6 (YCrCb + HPF), 3 (YCrCb),
// 1 (CDT), or 0 when that cannot be told. The type decides; a layer of unknown
// type is judged by its size.
int BandsOfLayer(const OFbkImageInfo& info) {
    if (info.type == odataFBK_YCrCb_HPF) return 6;
    if (info.type == odataFBK_YCrCb) return 3;
    if (info.type == odataFBK_CDT) return 1;
    const unsigned long pixels = (unsigned long)info.width * info.height;
    if (pixels == 0 || info.dataSize % pixels != 0) return 0;
    const unsigned long bands = info.dataSize / pixels;
    return (bands == 1 || bands == 3 || bands == 6) ? (int)bands : 0;
}

// Which band of a row a YCrCb band is, or -1.
int BandIndex(OFbkImageBand band) {
    switch (band) {
        case ofbkimageBAND_Y:
            return 0;
        case ofbkimageBAND_Cr:
            return 1;
        case ofbkimageBAND_Cb:
            return 2;
        case ofbkimageBAND_Y_LH:
            return 3;
        case ofbkimageBAND_Y_HL:
            return 4;
        case ofbkimageBAND_Y_HH:
            return 5;
        default:
            return -1;
    }
}

// The joint gain setters: no joint's ID can be valid yet, and "every opened
// joint" (oprimitiveID_UNDEF) is not supported yet.
void ClearGains(word* pg, word* ig, word* dg, word* ps, word* is, word* ds) {
    word* gains[6] = {pg, ig, dg, ps, is, ds};
    for (int n = 0; n < 6; ++n) {
        if (gains[n] != NULL) *gains[n] = 0;
    }
}

}  // namespace
}  // namespace openr

using openr::Unsupported;

// ---------------------------------------------------------------------------
// Command values
// ---------------------------------------------------------------------------
void OJointCommandValue::Set(slongword val, byte kp, byte ki, byte kd) {
    value = val;
    p = kp;
    i = ki;
    d = kd;
}

void ORawJointCommandValue::Set(word sig, byte kp, byte ki, byte kd) {
    signal = sig;
    p = kp;
    i = ki;
    d = kd;
}

// ---------------------------------------------------------------------------
// OFbkImage
// ---------------------------------------------------------------------------
OFbkImage::OFbkImage(OFbkImageInfo* info, byte* data, OFbkImageBand band)
    : image_(0), width_(0), height_(0), skip_(0) {
    if (info == NULL || data == NULL || info->width == 0 || info->height == 0) return;
    const int bands = openr::BandsOfLayer(*info);
    const int width = (int)info->width;
    const int height = (int)info->height;
    const unsigned long needed = (unsigned long)bands * info->width * info->height;
    if (bands == 0 || (info->dataSize != 0 && info->dataSize < needed)) return;

    int index;
    if (bands == 1) {
        if (band != ofbkimageBAND_CDT) return;
        index = 0;
    } else {
        index = openr::BandIndex(band);
        if (index < 0 || index >= bands) return;
    }
    image_ = data + index * width;
    width_ = width;
    height_ = height;
    skip_ = (bands - 1) * width;
}

OFbkImage::~OFbkImage() {}

OFbkImage& OFbkImage::operator=(const OFbkImage& fbk_image) {
    image_ = fbk_image.image_;
    width_ = fbk_image.width_;
    height_ = fbk_image.height_;
    skip_ = fbk_image.skip_;
    return *this;
}

longword OFbkImage::GetTagInfo() {
    if (image_ == 0) return 0;
    const byte* tag = image_ + (width_ + skip_) * (height_ - 1);
    return (longword)tag[0] | ((longword)tag[1] << 8) | ((longword)tag[2] << 16) |
           ((longword)tag[3] << 24);
}

// ---------------------------------------------------------------------------
// OPowerStatus and OBootCondition
// ---------------------------------------------------------------------------
OPowerStatus::OPowerStatus()
    : robotStatus(0), batteryStatus(0), remainingCapacity(0), temperature(0),
      fullyChargedCapacity(0), voltage(0), current(0), timeDif(0), volume(0) {}

OPowerStatus::OPowerStatus(longword rs, word bs, word rc, word tmpr, word fc, word vlt, word crnt,
                           sbyte td, byte vlm)
    : robotStatus(rs), batteryStatus(bs), remainingCapacity(rc), temperature(tmpr),
      fullyChargedCapacity(fc), voltage(vlt), current((sword)crnt), timeDif(td), volume(vlm) {}

OPowerStatus::OPowerStatus(const OPowerStatus& ps)
    : robotStatus(ps.robotStatus), batteryStatus(ps.batteryStatus),
      remainingCapacity(ps.remainingCapacity), temperature(ps.temperature),
      fullyChargedCapacity(ps.fullyChargedCapacity), voltage(ps.voltage), current(ps.current),
      timeDif(ps.timeDif), volume(ps.volume) {}

void OPowerStatus::Set(longword rs, word bs, word rc, word tp, sbyte td, byte v) {
    robotStatus = rs;
    batteryStatus = bs;
    remainingCapacity = rc;
    temperature = tp;
    timeDif = td;
    volume = v;
}

OPowerStatus& OPowerStatus::operator=(const OPowerStatus& ps) {
    robotStatus = ps.robotStatus;
    batteryStatus = ps.batteryStatus;
    remainingCapacity = ps.remainingCapacity;
    temperature = ps.temperature;
    fullyChargedCapacity = ps.fullyChargedCapacity;
    voltage = ps.voltage;
    current = ps.current;
    timeDif = ps.timeDif;
    volume = ps.volume;
    return *this;
}

void OPowerStatus::Print() const {
    osysprint("[OPowerStatus]\n");
    osysprint("  robotStatus          : 0x%08x\n", robotStatus);
    osysprint("  batteryStatus        : 0x%04x\n", (unsigned)batteryStatus);
    osysprint("  remainingCapacity    : %u %%\n", (unsigned)remainingCapacity);
    osysprint("  temperature          : %u (0.1 K)\n", (unsigned)temperature);
    osysprint("  fullyChargedCapacity : %u mAh\n", (unsigned)fullyChargedCapacity);
    osysprint("  voltage              : %u mV\n", (unsigned)voltage);
    osysprint("  current              : %d mA\n", (int)current);
    osysprint("  timeDif              : %d\n", (int)timeDif);
    osysprint("  volume               : %u\n", (unsigned)volume);
}

void OPowerStatus::PrintDetail() const {
    struct Bit {
        longword mask;
        const char* name;
    };
    static const Bit kRobotBits[] = {
        {orsbPAUSE, "PAUSE"},
        {orsbMOTOR_POWER, "MOTOR_POWER"},
        {orsbVIBRATION_DETECT, "VIBRATION_DETECT"},
        {orsbEX_PORT_CONNECTED, "EX_PORT_CONNECTED"},
        {orsbSTATION_CONNECTED, "STATION_CONNECTED"},
        {orsbEX_POWER_CONNECTED, "EX_POWER_CONNECTED"},
        {orsbBATTERY_CONNECTED, "BATTERY_CONNECTED"},
        {orsbBATTERY_CHARGING, "BATTERY_CHARGING"},
        {orsbBATTERY_CAPACITY_FULL, "BATTERY_CAPACITY_FULL"},
        {orsbBATTERY_CAPACITY_LOW, "BATTERY_CAPACITY_LOW"},
        {orsbBATTERY_OVER_CURRENT, "BATTERY_OVER_CURRENT"},
        {orsbBATTERY_OVER_TEMP_DISCHARGING, "BATTERY_OVER_TEMP_DISCHARGING"},
        {orsbBATTERY_OVER_TEMP_CHARGING, "BATTERY_OVER_TEMP_CHARGING"},
        {orsbBATTERY_ERROR_OF_CHARGING, "BATTERY_ERROR_OF_CHARGING"},
        {orsbERROR_OF_PLUNGER, "ERROR_OF_PLUNGER"},
        {orsbOPEN_R_POWER_GOOD, "OPEN_R_POWER_GOOD"},
        {orsbERROR_OF_FAN, "ERROR_OF_FAN"},
        {orsbDATA_STREAM_FROM_STATION, "DATA_STREAM_FROM_STATION"},
        {orsbREGISTER_UPDATED_BY_STATION, "REGISTER_UPDATED_BY_STATION"},
        {orsbRTC_ERROR, "RTC_ERROR"},
        {orsbRTC_OVERFLOW, "RTC_OVERFLOW"},
        {orsbRTC_RESET, "RTC_RESET"},
        {orsbRTC_SET, "RTC_SET"},
        {orsbSPECIAL_MODE, "SPECIAL_MODE"},
        {orsbBMN_DEBUG_MODE, "BMN_DEBUG_MODE"},
        {orsbCHARGER_STATUS, "CHARGER_STATUS"},
        {orsbPLUNGER, "PLUNGER"},
        {orsbSUSPENDED, "SUSPENDED"},
        {orsbSPECIAL_DATA_READ_REQ, "SPECIAL_DATA_READ_REQ"},
    };
    static const Bit kBatteryBits[] = {
        {obsbFULLY_DISCHARGED, "FULLY_DISCHARGED"},
        {obsbFULLY_CHARGED, "FULLY_CHARGED"},
        {obsbDISCHARGING, "DISCHARGING"},
        {obsbINITIALIZED, "INITIALIZED"},
        {obsbREMAINING_TIME_ALARM, "REMAINING_TIME_ALARM"},
        {obsbREMAINING_CAPACITY_ALARM, "REMAINING_CAPACITY_ALARM"},
        {obsbTERMINATED_DISCHARGING_ALARM, "TERMINATED_DISCHARGING_ALARM"},
        {obsbOVER_TEMP_ALARM, "OVER_TEMP_ALARM"},
        {obsbTERMINATED_CHARGING_ALARM, "TERMINATED_CHARGING_ALARM"},
        {obsbOVER_CHARGED_ALARM, "OVER_CHARGED_ALARM"},
    };
    Print();
    osysprint("[robotStatus]\n");
    for (size_t n = 0; n < sizeof(kRobotBits) / sizeof(kRobotBits[0]); ++n) {
        if (robotStatus & kRobotBits[n].mask) osysprint("  %s\n", kRobotBits[n].name);
    }
    osysprint("[batteryStatus] error code %u\n", (unsigned)(batteryStatus & obsbERROR_CODE_MASK));
    for (size_t n = 0; n < sizeof(kBatteryBits) / sizeof(kBatteryBits[0]); ++n) {
        if (batteryStatus & kBatteryBits[n].mask) osysprint("  %s\n", kBatteryBits[n].name);
    }
}

OBootCondition::OBootCondition()
    : bitmap(0), bootTime(0), bootTimeType(obcbttRELATIVE), vibrationLevel(0) {}

OBootCondition::OBootCondition(word bm)
    : bitmap(bm), bootTime(0), bootTimeType(obcbttRELATIVE), vibrationLevel(0) {}

OBootCondition::OBootCondition(word bm, time_t bt, longword btt)
    : bitmap(bm), bootTime(bt), bootTimeType(btt), vibrationLevel(0) {}

OBootCondition::OBootCondition(word bm, time_t bt, longword btt, byte vl)
    : bitmap(bm), bootTime(bt), bootTimeType(btt), vibrationLevel(vl) {}

OBootCondition::OBootCondition(const OBootCondition& bc)
    : bitmap(bc.bitmap), bootTime(bc.bootTime), bootTimeType(bc.bootTimeType),
      vibrationLevel(bc.vibrationLevel) {}

OBootCondition& OBootCondition::operator=(const OBootCondition& bc) {
    bitmap = bc.bitmap;
    bootTime = bc.bootTime;
    bootTimeType = bc.bootTimeType;
    vibrationLevel = bc.vibrationLevel;
    return *this;
}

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

// ---------------------------------------------------------------------------
// ODataArchive
// ---------------------------------------------------------------------------
namespace ODataArchive {

OStatus Load(char* path, ODataArchiveID* odaID) {
    if (odaID != NULL) *odaID = odaID_UNDEF;
    return Unsupported("ODataArchive::Load", oNOT_SUPPORTED);
}

OStatus New(MemoryRegionID memID, void* oda, ODataArchiveID* odaID) {
    if (odaID != NULL) *odaID = odaID_UNDEF;
    return Unsupported("ODataArchive::New", oNOT_SUPPORTED);
}

OStatus Delete(ODataArchiveID odaID) { return Unsupported("ODataArchive::Delete", oNOT_SUPPORTED); }

int Find(ODataArchiveID odaID, char* name) {
    Unsupported("ODataArchive::Find", oNOT_SUPPORTED);
    return -1;
}

int Find(ODataArchiveID odaID, ODataArchiveMagic magic, char* name) {
    Unsupported("ODataArchive::Find", oNOT_SUPPORTED);
    return -1;
}

int GetNumFiles(ODataArchiveID odaID) {
    Unsupported("ODataArchive::GetNumFiles", oNOT_SUPPORTED);
    return -1;
}

MemoryRegionID GetMemoryRegionID(ODataArchiveID odaID) {
    Unsupported("ODataArchive::GetMemoryRegionID", oNOT_SUPPORTED);
    return 0;
}

ODataArchiveMagic GetMagic(ODataArchiveID odaID, int index) {
    Unsupported("ODataArchive::GetMagic", oNOT_SUPPORTED);
    return odamagicUNDEF;
}

char* GetName(ODataArchiveID odaID, int index) {
    Unsupported("ODataArchive::GetName", oNOT_SUPPORTED);
    return NULL;
}

int GetSize(ODataArchiveID odaID, int index) {
    Unsupported("ODataArchive::GetSize", oNOT_SUPPORTED);
    return -1;
}

byte* GetData(ODataArchiveID odaID, int index) {
    Unsupported("ODataArchive::GetData", oNOT_SUPPORTED);
    return NULL;
}

int GetOffset(ODataArchiveID odaID, int index) {
    Unsupported("ODataArchive::GetOffset", oNOT_SUPPORTED);
    return -1;
}

OStatus SetData(ODataArchiveID odaID, int index, byte* data) {
    return Unsupported("ODataArchive::SetData", oNOT_SUPPORTED);
}

OStatus Save(ODataArchiveID odaID, char* path) {
    return Unsupported("ODataArchive::Save", oNOT_SUPPORTED);
}

}  // namespace ODataArchive

// ---------------------------------------------------------------------------
// Primitives and command vectors
// ---------------------------------------------------------------------------
namespace openr {
namespace {

// Which ERS-210 primitives the robot's objects have opened. One for the
// process: every object of a run shares it, as they share OVirtualRobotComm
// on the robot, so an ID means the same primitive to all of them.
body::PrimitiveRegistry& Primitives() {
    static body::PrimitiveRegistry registry(body::Ers210Primitives());
    return registry;
}

// A joint call on one opened Joint2 primitive, or, for oprimitiveID_UNDEF,
// on every Joint2 primitive the objects have opened (Level2 §5, the gain calls).
template <class Call>
OStatus ForJoints(OPrimitiveID id, Call call) {
    body::Joints& joints = body::ProcessJoints();
    if (id != oprimitiveID_UNDEF) {
        if (!Primitives().IsOpen(id) || !joints.IsJoint(id)) return oINVALID_PRIMITIVE_ID;
        return call(joints, id);
    }
    OStatus result = oSUCCESS;
    const body::PrimitiveTable& table = Primitives().Table();
    for (size_t i = 0; i < table.size; ++i) {
        OPrimitiveID each = body::PrimitiveIDOfIndex(i);
        if (!Primitives().IsOpen(each) || !joints.IsJoint(each)) continue;
        OStatus s = call(joints, each);
        if (s != oSUCCESS) result = s;
    }
    return result;
}

// More command elements than any program needs: the ERS-210 has 31 primitives
// that take commands (Joint2, Joint3, LED2). The cap keeps a garbage count
// from wrapping the 32-bit totalSize; asking past it fails as an allocation
// the robot could not make would.
const size_t MAX_COMMAND_VECTOR_DATA = 1024;

// The regions one New...VectorData call made, each with the base it was
// given, so that its Delete... call frees nothing else: not a region some
// other call made, nor one the kernel has already dropped (same ID, other
// base). One set per kind of vector.
class VectorRegions {
public:
    void Add(MemoryRegionID mem_id, void* base) {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_bases[mem_id] = base;
    }
    // Removes mem_id and tells whether it was one of these vectors still at base.
    bool Remove(MemoryRegionID mem_id, void* base) {
        std::lock_guard<std::mutex> lock(m_mutex);
        auto it = m_bases.find(mem_id);
        if (it == m_bases.end()) return false;
        const bool same = it->second == base;
        m_bases.erase(it);
        return same;
    }
    // The base mem_id was made at, or NULL when it is not one of these vectors.
    void* Find(MemoryRegionID mem_id) {
        std::lock_guard<std::mutex> lock(m_mutex);
        auto it = m_bases.find(mem_id);
        return it == m_bases.end() ? NULL : it->second;
    }

private:
    std::mutex m_mutex;
    std::map<MemoryRegionID, void*> m_bases;
};

VectorRegions& CommandVectors() {
    static VectorRegions regions;
    return regions;
}

VectorRegions& CdtVectors() {
    static VectorRegions regions;
    return regions;
}

// The index (0..7) of a channel that names exactly one ocdtCHANNELk, or -1.
int CdtChannelIndex(OCdtChannel channel) {
    for (int k = 0; k < ocdtNUM_CHANNELS; ++k) {
        if (channel == ((OCdtChannel)1 << k)) return k;
    }
    return -1;
}

// Fills the header and the info records of a fresh command vector of
// num_commands elements: header, OCommandInfo info[num_commands], then
// OCommandData data[num_commands] (ODataFormats.h, Level2 §4.2).
void InitCommandVector(OCommandVectorData* vec, MemoryRegionID mem_id, size_t num_commands,
                       size_t total_size) {
    ODataVectorInfo& header = vec->vectorInfo;
    header.memRegionID = mem_id;
    header.physAddr = 0;  // Level2 §4.1: set only for image and sound vectors
    header.offset = 0;
    header.totalSize = (longword)total_size;
    header.type = odataCOMMAND_VECTOR;
    header.infoOffset = (longword)offsetof(OCommandVectorData, info);
    // The manual leaves infoSize undefined; one record's size lets
    // infoOffset + n * infoSize find record n, which is how the SDK's older
    // 32-byte header (SharedMemoryHeader.h, Init(..., iOffset, iSize, ...)) read.
    header.infoSize = (longword)sizeof(OCommandInfo);
    header.maxNumData = (longword)num_commands;
    header.numData = 0;  // Level2 p.68: "vectorInfo.numData is initialized to 0"
    header.syncKey = ovrsynckeyUNDEF;
    header.wait = 0;
    header.optOffset = 0;
    header.optSize = 0;
    const size_t data_offset =
        offsetof(OCommandVectorData, info) + num_commands * sizeof(OCommandInfo);
    for (size_t n = 0; n < num_commands; ++n) {
        OCommandInfo* info = vec->GetInfo((int)n);
        info->type = odataUNDEF;
        info->primitiveID = oprimitiveID_UNDEF;
        info->frameNumber = 0;
        info->numFrames = 0;
        info->frameSize = (longword)sizeof(OCommandValue);
        info->dataOffset = (longword)(data_offset + n * sizeof(OCommandData));
        info->dataSize = (longword)sizeof(OCommandData);
    }
}

// The speaker's and the mic's settings (Model Information §3.2, §4.1.5). They
// are kept and read back, but change no sound: the speaker plays each
// vector in the format its OSoundInfo names, and the mic has no direction
// or level control to model.
struct SoundSettings {
    std::mutex mutex;
    OSpeakerSoundType sound_type = ospksndMONO8K8B;  // the default
    longword volume = ospkvol10dB;
    bool muted = false;
};

SoundSettings& Sound() {
    static SoundSettings settings;
    return settings;
}

// ControlPrimitive for the speaker and the mic; false when primitive_id is
// neither (the caller goes on), else true with *status set.
bool ControlSound(OPrimitiveID primitive_id, OPrimitiveRequest request, void* param,
                  size_t param_size, void* result, size_t result_size, OStatus* status) {
    const body::PrimitiveTable table = body::Ers210Primitives();
    const int index = body::IndexOfPrimitiveID(table, primitive_id);
    if (index < 0) return false;
    const OPrimitiveType type = table[index].type;
    if (type != oprimitiveSPEAKER && type != oprimitiveMIC) return false;
    if (!Primitives().IsOpen(primitive_id)) {
        *status = oINVALID_PRIMITIVE_ID;
        return true;
    }
    SoundSettings& sound = Sound();
    std::lock_guard<std::mutex> lock(sound.mutex);
    *status = oSUCCESS;
    if (type == oprimitiveMIC) {
        if (request != oprmreqMIC_UNI && request != oprmreqMIC_OMNI &&
            request != oprmreqMIC_ALC_ON && request != oprmreqMIC_ALC_OFF) {
            *status = oINVALID_ARG;
        }
        return true;
    }
    if (request == oprmreqSPEAKER_MUTE_ON || request == oprmreqSPEAKER_MUTE_OFF) {
        sound.muted = request == oprmreqSPEAKER_MUTE_ON;
    } else if (request == oprmreqSPEAKER_SET_VOLUME) {
        const OPrimitiveControl_SpeakerVolume* v =
            static_cast<const OPrimitiveControl_SpeakerVolume*>(param);
        // 0x8000 (silent) .. 0xf600 (-10 dB, the loudest), Model Information §3.2.
        if (v == NULL || param_size < sizeof(*v) || v->volume < ospkvolinfdB ||
            v->volume > ospkvol10dB) {
            *status = oINVALID_ARG;
        } else {
            sound.volume = v->volume;
        }
    } else if (request == oprmreqSPEAKER_SET_SOUND_TYPE) {
        const OPrimitiveControl_SpeakerSoundType* t =
            static_cast<const OPrimitiveControl_SpeakerSoundType*>(param);
        // The ERS-210's two types; the others are reserved.
        if (t == NULL || param_size < sizeof(*t) ||
            (t->type != ospksndMONO8K8B && t->type != ospksndMONO16K16B)) {
            *status = oINVALID_ARG;
        } else {
            sound.sound_type = t->type;
        }
    } else if (request == oprmreqSPEAKER_GET_SOUND_TYPE) {
        OPrimitiveControl_SpeakerSoundType* t = static_cast<OPrimitiveControl_SpeakerSoundType*>(
            result != NULL ? result : param);
        const size_t size = result != NULL ? result_size : param_size;
        if (t == NULL || size < sizeof(*t)) {
            *status = oINVALID_ARG;
        } else {
            t->type = sound.sound_type;
        }
    } else {
        *status = oINVALID_ARG;  // the MIDI requests: the ERS-210 plays PCM only
    }
    return true;
}

// Sound vectors are kept apart from command vectors: each Delete call frees
// only what its own New call made.
VectorRegions& SoundVectors() {
    static VectorRegions regions;
    return regions;
}

// The same cap for sound vectors: the ERS-210 plays one speaker, and Sony's
// samples use one element of 256 or 1024 bytes.
const size_t MAX_SOUND_VECTOR_DATA = 1024;
const size_t MAX_SOUND_DATA_SIZE = 1 << 20;

// Fills the header and the info records of a fresh sound vector: header,
// OSoundInfo info[num_sounds], then num_sounds buffers of data_size bytes
// (Level2 §4.3.1). The format fields stay zero (osoundformatUNDEF) for the
// program to fill, as Sony's SoundPlay does for every buffer it sends.
void InitSoundVector(OSoundVectorData* vec, MemoryRegionID mem_id, size_t num_sounds,
                     size_t data_size, size_t total_size) {
    std::memset(vec, 0, total_size);
    ODataVectorInfo& header = vec->vectorInfo;
    header.memRegionID = mem_id;
    // Level2 §4.1: the shared memory's physical address for sound vectors;
    // the host has none, so the address's low 32 bits stand in for it.
    header.physAddr = (longword)(std::uintptr_t)vec;
    header.totalSize = (longword)total_size;
    header.type = odataSOUND_VECTOR;
    header.infoOffset = (longword)offsetof(OSoundVectorData, info);
    header.infoSize = (longword)sizeof(OSoundInfo);
    header.maxNumData = (longword)num_sounds;
    header.numData = 0;  // Level2 p.69: "vectorInfo.numData is initialized to 0"
    header.syncKey = ovrsynckeyUNDEF;
    const size_t data_offset = offsetof(OSoundVectorData, info) + num_sounds * sizeof(OSoundInfo);
    for (size_t n = 0; n < num_sounds; ++n) {
        OSoundInfo* info = vec->GetInfo((int)n);
        info->type = odataSOUND;
        info->primitiveID = oprimitiveID_UNDEF;
        info->dataOffset = (longword)(data_offset + n * data_size);
        info->maxDataSize = (longword)data_size;
    }
}

}  // namespace
}  // namespace openr

// ---------------------------------------------------------------------------
// OPENR:: calls
// ---------------------------------------------------------------------------
namespace OPENR {

OStatus OpenPrimitive(const char* locator, OPrimitiveID* primitiveID) {
    if (primitiveID == NULL) return oINVALID_ARG;
    *primitiveID = oprimitiveID_UNDEF;
    if (locator == NULL) return oINVALID_ARG;
    const OPrimitiveID id = openr::Primitives().Open(locator);
    if (id == oprimitiveID_UNDEF) return oNOT_FOUND;
    *primitiveID = id;
    return oSUCCESS;
}

OStatus ClosePrimitive(OPrimitiveID primitiveID) {
    return openr::Primitives().Close(primitiveID) ? oSUCCESS : oINVALID_PRIMITIVE_ID;
}

OStatus ControlPrimitive(OPrimitiveID primitiveID, OPrimitiveRequest request, void* param,
                         size_t paramSize, void* result, size_t resultSize) {
    if (!openr::Primitives().IsOpen(primitiveID)) return oINVALID_PRIMITIVE_ID;
    int index = openr::body::IndexOfPrimitiveID(openr::body::Ers210Primitives(), primitiveID);
    if (request >= oprmreqCAM_BASE && request < oprmreqBT_BASE) {
        if (std::strcmp(openr::body::Ers210Primitives()[index].locator,
                        "PRM:/r1/c1/c2/c3/i1-FbkImageSensor:F1") != 0) {
            return oINVALID_ARG;
        }
        return openr::image::ProcessCameraSettings().Control(request, param, paramSize);
    }
    OStatus status = oSUCCESS;
    if (openr::ControlSound(primitiveID, request, param, paramSize, result, resultSize, &status))
        return status;
    return Unsupported("OPENR::ControlPrimitive", oINVALID_ARG);
}

OStatus NewCommandVectorData(size_t numCommands, MemoryRegionID* memID,
                             OCommandVectorData** baseAddr) {
    if (memID == NULL || baseAddr == NULL) return oINVALID_ARG;
    *memID = 0;
    *baseAddr = NULL;
    // The manual names no error for an empty vector; there is nothing to
    // command with one, so it is a bad argument rather than a success.
    if (numCommands == 0) return oINVALID_ARG;
    if (numCommands > openr::MAX_COMMAND_VECTOR_DATA) return oNO_MEMORY;
    const size_t total_size = offsetof(OCommandVectorData, info) +
                              numCommands * (sizeof(OCommandInfo) + sizeof(OCommandData));
    MemoryRegionID mem_id = 0;
    void* base = NULL;
    if (NewSharedMemoryRegion(total_size, MEMPROTINFO_RW, &mem_id, &base) != sSUCCESS ||
        base == NULL) {
        return oNO_MEMORY;
    }
    OCommandVectorData* vec = static_cast<OCommandVectorData*>(base);
    openr::InitCommandVector(vec, mem_id, numCommands, total_size);
    openr::CommandVectors().Add(mem_id, base);
    *memID = mem_id;
    *baseAddr = vec;
    return oSUCCESS;
}

OStatus DeleteCommandVectorData(MemoryRegionID memID) {
    void* base = NULL;
    if (AttachMemoryRegion(memID, MEMPROTINFO_RW, &base) != sSUCCESS) base = NULL;
    if (!openr::CommandVectors().Remove(memID, base) || base == NULL) return oFAIL;
    return DeleteSharedMemoryRegion(memID) == sSUCCESS ? oSUCCESS : oFAIL;
}

OStatus NewSoundVectorData(size_t numSounds, size_t dataSize, MemoryRegionID* memID,
                           OSoundVectorData** baseAddr) {
    if (memID == NULL || baseAddr == NULL) return oINVALID_ARG;
    *memID = 0;
    *baseAddr = NULL;
    if (numSounds == 0) return oINVALID_ARG;
    if (numSounds > openr::MAX_SOUND_VECTOR_DATA || dataSize > openr::MAX_SOUND_DATA_SIZE)
        return oNO_MEMORY;
    const size_t total_size =
        offsetof(OSoundVectorData, info) + numSounds * (sizeof(OSoundInfo) + dataSize);
    MemoryRegionID mem_id = 0;
    void* base = NULL;
    if (NewSharedMemoryRegion(total_size, MEMPROTINFO_RW, &mem_id, &base) != sSUCCESS ||
        base == NULL) {
        return oNO_MEMORY;
    }
    OSoundVectorData* vec = static_cast<OSoundVectorData*>(base);
    openr::InitSoundVector(vec, mem_id, numSounds, dataSize, total_size);
    openr::SoundVectors().Add(mem_id, base);
    *memID = mem_id;
    *baseAddr = vec;
    return oSUCCESS;
}

OStatus DeleteSoundVectorData(MemoryRegionID memID) {
    void* base = NULL;
    if (AttachMemoryRegion(memID, MEMPROTINFO_RW, &base) != sSUCCESS) base = NULL;
    if (!openr::SoundVectors().Remove(memID, base) || base == NULL) return oINVALID_ARG;
    return DeleteSharedMemoryRegion(memID) == sSUCCESS ? oSUCCESS : oFAIL;
}

OStatus EnableJointGain(OPrimitiveID primitiveID) {
    return openr::ForJoints(primitiveID, [](openr::body::Joints& j, OPrimitiveID id) {
        return j.Enable(id);
    });
}

OStatus DisableJointGain(OPrimitiveID primitiveID) {
    return openr::ForJoints(primitiveID, [](openr::body::Joints& j, OPrimitiveID id) {
        return j.Disable(id);
    });
}

OStatus SetJointGain(OPrimitiveID primitiveID, word pg, word ig, word dg, word ps, word is,
                     word ds) {
    openr::body::JointGains gains{pg, ig, dg, ps, is, ds};
    return openr::ForJoints(primitiveID, [&](openr::body::Joints& j, OPrimitiveID id) {
        return j.SetGain(id, gains);
    });
}

OStatus RegisterDefaultJointGain(OPrimitiveID primitiveID, word pg, word ig, word dg, word ps,
                                 word is, word ds) {
    openr::body::JointGains gains{pg, ig, dg, ps, is, ds};
    return openr::ForJoints(primitiveID, [&](openr::body::Joints& j, OPrimitiveID id) {
        return j.RegisterDefault(id, gains);
    });
}

namespace {

OStatus ReadGains(OStatus status, const openr::body::JointGains& g, word* pg, word* ig, word* dg,
                  word* ps, word* is, word* ds) {
    openr::ClearGains(pg, ig, dg, ps, is, ds);
    if (status != oSUCCESS) return status;
    const word values[6] = {g.p, g.i, g.d, g.p_shift, g.i_shift, g.d_shift};
    word* out[6] = {pg, ig, dg, ps, is, ds};
    for (int n = 0; n < 6; ++n) {
        if (out[n] != NULL) *out[n] = values[n];
    }
    return oSUCCESS;
}

}  // namespace

OStatus GetJointGain(OPrimitiveID primitiveID, word* pg, word* ig, word* dg, word* ps, word* is,
                     word* ds) {
    openr::body::JointGains g{};
    OStatus status = oINVALID_PRIMITIVE_ID;
    if (openr::Primitives().IsOpen(primitiveID)) {
        status = openr::body::ProcessJoints().GetGain(primitiveID, &g);
    }
    return ReadGains(status, g, pg, ig, dg, ps, is, ds);
}

OStatus GetDefaultJointGain(OPrimitiveID primitiveID, word* pg, word* ig, word* dg, word* ps,
                            word* is, word* ds) {
    openr::body::JointGains g{};
    OStatus status = openr::body::ProcessJoints().GetDefault(primitiveID, &g);
    return ReadGains(status, g, pg, ig, dg, ps, is, ds);
}

OStatus SetDefaultJointGain(OPrimitiveID primitiveID) {
    return openr::ForJoints(primitiveID, [](openr::body::Joints& j, OPrimitiveID id) {
        return j.SetDefault(id);
    });
}

OStatus GetJointValue(OPrimitiveID primitiveID, OJointValue* value) {
    if (value == NULL) return oINVALID_ARG;
    *value = OJointValue(0, 0, 0, 0, 0);
    value->padding[0] = 0;
    if (!openr::Primitives().IsOpen(primitiveID)) return oINVALID_PRIMITIVE_ID;
    return openr::body::ProcessJoints().Value(primitiveID, value);
}

OStatus GetSensorValue(OPrimitiveID primitiveID, OSensorValue* value) {
    if (value == NULL) return oINVALID_ARG;
    std::memset(value, 0, sizeof(*value));
    const openr::body::PrimitiveTable& table = openr::Primitives().Table();
    int index = openr::body::IndexOfPrimitiveID(table, primitiveID);
    if (index < 0 || !openr::Primitives().IsOpen(primitiveID) || table[index].sensor_index < 0) {
        return oINVALID_PRIMITIVE_ID;
    }
    openr::body::ReadSensor(table[index], primitiveID, value);
    return oSUCCESS;
}

OStatus NewSyncKey(OVRSyncKey* key) {
    const char* call = "OPENR::NewSyncKey";
    if (key == NULL) return Unsupported(call, oINVALID_ARG);
    *key = ovrsynckeyUNDEF;
    return Unsupported(call, oNOT_SUPPORTED);
}

OStatus CancelSyncKey(OVRSyncKey key) {
    return Unsupported("OPENR::CancelSyncKey", oINVALID_SYNC_KEY);
}

OStatus DivideSyncKey(OVRSyncKey key, OVRSyncKey* key1, OVRSyncKey* key2) {
    const char* call = "OPENR::DivideSyncKey";
    if (key1 == NULL || key2 == NULL) return Unsupported(call, oINVALID_ARG);
    *key1 = ovrsynckeyUNDEF;
    *key2 = ovrsynckeyUNDEF;
    return Unsupported(call, oNOT_SUPPORTED);
}

OStatus NewCdtVectorData(MemoryRegionID* memID, OCdtVectorData** baseAddr) {
    if (memID != NULL) *memID = 0;
    if (baseAddr != NULL) *baseAddr = NULL;
    if (memID == NULL || baseAddr == NULL) return oINVALID_ARG;
    const size_t total_size = sizeof(OCdtVectorData);
    MemoryRegionID mem_id = 0;
    void* base = NULL;
    if (NewSharedMemoryRegion(total_size, MEMPROTINFO_RW, &mem_id, &base) != sSUCCESS ||
        base == NULL) {
        return oNO_MEMORY;
    }
    OCdtVectorData* vec = static_cast<OCdtVectorData*>(base);
    std::memset(vec, 0, total_size);
    ODataVectorInfo& header = vec->vectorInfo;
    header.memRegionID = mem_id;
    header.totalSize = (longword)total_size;
    header.type = odataCDT_VECTOR;
    header.infoOffset = (longword)offsetof(OCdtVectorData, info);
    header.infoSize = (longword)sizeof(OCdtInfo);
    header.maxNumData = ocdtNUM_CHANNELS;
    header.numData = 0;  // Level2 p.69: "vectorInfo.numData is initialized to 0"
    header.syncKey = ovrsynckeyUNDEF;
    for (int n = 0; n < ocdtNUM_CHANNELS; ++n) {
        vec->GetInfo(n)->Init(oprimitiveID_UNDEF, ocdtCHANNEL_UNDEF);
        vec->GetInfo(n)->type = odataUNDEF;  // a record the program has not Init'ed
    }
    openr::CdtVectors().Add(mem_id, base);
    *memID = mem_id;
    *baseAddr = vec;
    return oSUCCESS;
}

OStatus DeleteCdtVectorData(MemoryRegionID memID) {
    void* base = NULL;
    if (AttachMemoryRegion(memID, MEMPROTINFO_RW, &base) != sSUCCESS) base = NULL;
    if (!openr::CdtVectors().Remove(memID, base) || base == NULL) return oFAIL;
    return DeleteSharedMemoryRegion(memID) == sSUCCESS ? oSUCCESS : oFAIL;
}

OStatus SetCdtVectorData(MemoryRegionID memID) {
    // Level2 p.70: oINVALID_ARG for a bad channel, oINVALID_PRIMITIVE_ID, and
    // oINVALID_DATA_TYPE when the type is not odataCDT_VECTOR; every other
    // failure (a region that is no CDT vector, numData past 8) is oFAIL.
    // Nothing is set unless every record is good, so a program never runs
    // with half its tables.
    void* base = NULL;
    if (AttachMemoryRegion(memID, MEMPROTINFO_RW, &base) != sSUCCESS || base == NULL) return oFAIL;
    if (openr::CdtVectors().Find(memID) != base) return oFAIL;
    const OCdtVectorData* vec = static_cast<const OCdtVectorData*>(base);
    if (vec->vectorInfo.type != odataCDT_VECTOR) return oINVALID_DATA_TYPE;
    const longword num_data = vec->vectorInfo.numData;
    if (num_data > (longword)ocdtNUM_CHANNELS) return oFAIL;
    const OPrimitiveID camera_id = openr::image::FbkImageSensorID();
    ::camera::CdtTable table;
    std::uint8_t channels = 0;
    for (longword n = 0; n < num_data; ++n) {
        const OCdtInfo& info = vec->info[n];
        if (info.type != odataCDT) return oINVALID_DATA_TYPE;
        if (info.primitiveID != camera_id || !openr::Primitives().IsOpen(info.primitiveID)) {
            return oINVALID_PRIMITIVE_ID;
        }
        const int channel = openr::CdtChannelIndex(info.channel);
        if (channel < 0) return oINVALID_ARG;
        // Two records for one channel: the later one wins, as it would
        // written to the hardware one after the other.
        for (int segment = 0; segment < ocdtMAX_Y_SEGMENT; ++segment) {
            table.entry[channel][segment] = (std::uint32_t)info.table[segment];
        }
        channels = (std::uint8_t)(channels | (1u << channel));
    }
    if (channels != 0) openr::image::ProcessCdt().Set(table, channels);
    return oSUCCESS;
}

OStatus SetMotorPower(OPower power) {
    openr::body::ProcessPower().SetMotorPower(power == opowerON);
    return oSUCCESS;
}

OStatus Shutdown(const OBootCondition& bootCondition) {
    openr::body::ProcessPower().RequestShutdown(bootCondition);
    return oSUCCESS;
}

OStatus GetBootCondition(OBootCondition* bootCondition) {
    const char* call = "OPENR::GetBootCondition";
    if (bootCondition == NULL) return Unsupported(call, oINVALID_ARG);
    *bootCondition = OBootCondition();
    return Unsupported(call, oNOT_SUPPORTED);
}

OStatus GetPowerStatus(OPowerStatus* powerStatus) {
    if (powerStatus == NULL) return oINVALID_ARG;
    *powerStatus = openr::body::ProcessPower().Status();
    return oSUCCESS;
}

OStatus ObservePowerStatus(const OPowerStatus& notifyStatus, const OServiceEntry& entry) {
    if (!entry.IsValid()) return oINVALID_ARG;
    openr::body::ProcessPower().Observe(notifyStatus, entry);
    return oSUCCESS;
}

OStatus UnobservePowerStatus(const OServiceEntry& entry) {
    if (!entry.IsValid()) return oINVALID_ARG;
    return openr::body::ProcessPower().Unobserve(entry) ? oSUCCESS : oINVALID_ARG;
}

OStatus GetRobotDesign(char* robotDesign) {
    if (robotDesign == NULL) return oINVALID_ARG;
    const aperios::Kernel* k = aperios::ActiveKernel();
    const std::string design = k != nullptr ? k->RobotDesign() : std::string("ERS-210");
    std::snprintf(robotDesign, orobotdesignNAME_MAX + 1, "%s", design.c_str());
    return oSUCCESS;
}

OStatus GetMemoryStickStatus(OMemoryStickStatus* status) {
    const char* call = "OPENR::GetMemoryStickStatus";
    if (status == NULL) return Unsupported(call, oINVALID_ARG);
    *status = omemorystickUNDEF;
    return Unsupported(call, oNOT_SUPPORTED);
}

OStatus Fatal(OFatal fatal) { return Unsupported("OPENR::Fatal", oNOT_SUPPORTED); }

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

// The volume switch under the body: a setting programs read to choose their
// speaker volume (Sony's SoundAgent does). It starts at level 2, the middle
// of the loud half; the speaker itself plays what it is given.
static std::atomic<OVolumeSwitch> g_volume_switch{ovolumeSW2};

OStatus SetVolumeSwitch(OVolumeSwitch volSW) {
    if (volSW > ovolumeSW3) return oFAIL;
    g_volume_switch = volSW;
    return oSUCCESS;
}

OStatus GetVolumeSwitch(OVolumeSwitch* volSW) {
    if (volSW == NULL) return oFAIL;
    *volSW = g_volume_switch;
    return oSUCCESS;
}

OStatus RequireMWInfo(MWIID mwiID) { return Unsupported("OPENR::RequireMWInfo", oNOT_SUPPORTED); }

OStatus CancelMWInfo(MWIID mwiID) { return Unsupported("OPENR::CancelMWInfo", oNOT_SUPPORTED); }

OStatus IsMWInfoRequired(MWIID mwiID, bool* required) {
    const char* call = "OPENR::IsMWInfoRequired";
    if (required == NULL) return Unsupported(call, oINVALID_ARG);
    *required = false;
    return Unsupported(call, oNOT_SUPPORTED);
}

OStatus NewSensorFrameVectorData(size_t numSensors, MemoryRegionID* memID,
                                 OSensorFrameVectorData** baseAddr) {
    const char* call = "OPENR::NewSensorFrameVectorData";
    if (memID == NULL || baseAddr == NULL) return Unsupported(call, oINVALID_ARG);
    *memID = 0;
    *baseAddr = NULL;
    return Unsupported(call, oNOT_SUPPORTED);
}

OStatus DeleteSensorFrameVectorData(MemoryRegionID memID) {
    return Unsupported("OPENR::DeleteSensorFrameVectorData", oNOT_SUPPORTED);
}

OStatus NewFbkImageVectorData(MemoryRegionID* memID, OFbkImageVectorData** baseAddr) {
    const char* call = "OPENR::NewFbkImageVectorData";
    if (memID == NULL || baseAddr == NULL) return Unsupported(call, oINVALID_ARG);
    *memID = 0;
    *baseAddr = NULL;
    return Unsupported(call, oNOT_SUPPORTED);
}

OStatus DeleteFbkImageVectorData(MemoryRegionID memID) {
    return Unsupported("OPENR::DeleteFbkImageVectorData", oNOT_SUPPORTED);
}

}  // namespace OPENR
