// values.cpp: the out-of-line members of the SDK's value classes: the joint command values,
// OFbkImage (a layer's band in an image vector), OPowerStatus and OBootCondition.
#include <OPENR/OPENRAPI.h>

#include <OPENR/OFbkImage.h>
#include <OPENR/OSyslog.h>

#include <cstring>

namespace openr {
namespace {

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

}  // namespace
}  // namespace openr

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

