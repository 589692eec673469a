#include <string.h>
#include <OPENR/OSyslog.h>
#include <OPENR/core_macro.h>
#include <HWAddress.h>
#include <IPv4Types.h>
#include <ant.h>
#include <sstream>
#include "WlanInfo.h"
#include "entry.h"

static const char* ModeName(EtherWLANMode mode)
{
    return mode == ETHER_WLAN_MODE_ADHOC ? "adhoc" : "ap";
}

OStatus WlanInfo::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    return oSUCCESS;
}

OStatus WlanInfo::DoStart(const OSystemEvent& event)
{
    EtherDriverGetMACAddressMsg mac;
    EtherStatus status = ERA201D1_GetMACAddress(&mac);
    if (status == ETHER_OK) {
        // Printed through HWAddress, which comes from libInternet.
        HWAddress hw(HWADDRESS_MAC, mac.address.octet);
        std::ostringstream text;
        text << hw;
        OSYSPRINT(("mac %s\n", text.str().c_str()));
    } else {
        OSYSPRINT(("mac failed %d\n", status));
    }

    EtherDriverGetWLANSettingsMsg settings;
    status = ERA201D1_GetWLANSettings(&settings);
    if (status == ETHER_OK) {
        OSYSPRINT(("wlan essid=%s station=%s mode=%s channel=%u wep=%d\n",
                   settings.essid, settings.stationName, ModeName(settings.mode),
                   (unsigned)settings.channel, settings.encryption == ETHER_WLAN_ENC_WEP));
    } else {
        OSYSPRINT(("wlan failed %d\n", status));
    }

    EtherDriverGetWLANStatisticsMsg wlan;
    EtherDriverGetStatisticsMsg ether;
    if (ERA201D1_GetWLANStatistics(&wlan) == ETHER_OK &&
        ERA201D1_GetEtherStatistics(&ether) == ETHER_OK) {
        OSYSPRINT(("stats link=%d signal=%d noise=%d fcs=%u\n", wlan.statistics.link,
                   wlan.statistics.signal, wlan.statistics.noise,
                   (unsigned)ether.statistics.fcsErrorCount));
    }

    antStackRef ipstack = antStackRef("IPStack");
    antEnvInitGetParamMsg ip("ETHER_IP");
    ip.Call(ipstack, sizeof(ip));
    if (ip.error == ANT_SUCCESS) OSYSPRINT(("ip %s\n", ip.value.str));
    return oSUCCESS;
}

OStatus WlanInfo::DoStop(const OSystemEvent& event)
{
    return oSUCCESS;
}

OStatus WlanInfo::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}
