// libERA201D1: the ERA-201D1 card's driver API, answered from the robot's WLAN
// settings (see ERA201D1.h for what each call reports and why).
#include <ERA201D1.h>
#include <OPENR/OSyslog.h>

#include <cstring>
#include <string>

#include "aperios/first_time.h"
#include "net/process_net.h"

namespace era201d1_emu {
namespace {

// The card has one port.
const uint32 PORT = 0;

// The 802.11 thresholds that switch RTS/CTS and fragmentation off.
const uint32 RTS_OFF = 2347;
const uint32 FRAGMENTATION_OFF = 2346;

// The settings, or nullptr after one warning per call that found none.
const openr::net::NetConfig* Settings(const char* call) {
    const openr::net::NetConfig* config = openr::net::ProcessNetConfig();
    if (config != nullptr) return config;
    static aperios::FirstTime first;
    if (first(call)) {
        osyslog(osyslogWARNING, "%s: no WLAN settings (no network in this process)", call);
    }
    return nullptr;
}

// Copies text into a terminated field of size bytes, cut to fit.
void CopyField(char* field, std::size_t size, const std::string& text) {
    std::size_t n = text.size() < size - 1 ? text.size() : size - 1;
    std::memcpy(field, text.data(), n);
    std::memset(field + n, 0, size - n);
}

}  // namespace
}  // namespace era201d1_emu

using era201d1_emu::Settings;

extern "C" {

EtherStatus ERA201D1_GetMACAddress(EtherDriverGetMACAddressMsg* msg) {
    if (msg == nullptr) return ETHER_INVALID_ATTR;
    msg->port = era201d1_emu::PORT;
    const openr::net::NetConfig* config = Settings("ERA201D1_GetMACAddress");
    if (config == nullptr) return msg->status = ETHER_NO_DEVICE;
    const openr::net::Ip4 ip = config->address;
    msg->address =
        EtherMACAddress(0x02, 0x00, static_cast<byte>(ip >> 24), static_cast<byte>(ip >> 16),
                        static_cast<byte>(ip >> 8), static_cast<byte>(ip));
    return msg->status = ETHER_OK;
}

EtherStatus ERA201D1_GetEtherStatistics(EtherDriverGetStatisticsMsg* msg) {
    if (msg == nullptr) return ETHER_INVALID_ATTR;
    msg->port = era201d1_emu::PORT;
    if (Settings("ERA201D1_GetEtherStatistics") == nullptr) return msg->status = ETHER_NO_DEVICE;
    std::memset(&msg->statistics, 0, sizeof(msg->statistics));
    return msg->status = ETHER_OK;
}

EtherStatus ERA201D1_GetWLANSettings(EtherDriverGetWLANSettingsMsg* msg) {
    if (msg == nullptr) return ETHER_INVALID_ATTR;
    msg->port = era201d1_emu::PORT;
    const openr::net::NetConfig* config = Settings("ERA201D1_GetWLANSettings");
    if (config == nullptr) return msg->status = ETHER_NO_DEVICE;
    msg->mode = config->ap_mode == 0 ? ETHER_WLAN_MODE_ADHOC : ETHER_WLAN_MODE_AP;
    era201d1_emu::CopyField(msg->essid, sizeof(msg->essid), config->essid);
    era201d1_emu::CopyField(msg->stationName, sizeof(msg->stationName), config->hostname);
    msg->channel = static_cast<uint32>(config->channel);
    msg->encryption = config->wep_enable ? ETHER_WLAN_ENC_WEP : ETHER_WLAN_ENC_OFF;
    msg->rate = ETHER_WLAN_RATE_11MB;
    msg->rts = era201d1_emu::RTS_OFF;
    msg->fragmentation = era201d1_emu::FRAGMENTATION_OFF;
    msg->sensitivity = ETHER_WLAN_DENSITY_LOW;
    return msg->status = ETHER_OK;
}

EtherStatus ERA201D1_GetWLANStatistics(EtherDriverGetWLANStatisticsMsg* msg) {
    if (msg == nullptr) return ETHER_INVALID_ATTR;
    msg->port = era201d1_emu::PORT;
    if (Settings("ERA201D1_GetWLANStatistics") == nullptr) return msg->status = ETHER_NO_DEVICE;
    msg->statistics.link = 100;
    msg->statistics.signal = 100;
    msg->statistics.noise = 0;
    msg->statistics.invalidIDCount = 0;
    msg->statistics.invalidEncCount = 0;
    msg->statistics.invalidMiscCount = 0;
    return msg->status = ETHER_OK;
}

}  // extern "C"
