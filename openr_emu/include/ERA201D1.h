// ERA201D1.h: the driver API of the ERA-201D1, the ERS-210's wireless LAN
// card: its MAC address, its Ethernet and wireless statistics and its
// wireless settings (link with -lERA201D1).
//
// On the robot each call asks the card's driver object. The emulator has no
// card: the calls answer from the robot's WLAN settings, the same ones the
// IPStack object uses (the memory stick's /MS/OPEN-R/SYSTEM/CONF/WLANCONF.TXT,
// or WLANDFLT.TXT when there is none). Each call fills the message, sets its
// status and returns the same status; port is set to 0, the card's only port.
//
//   ERA201D1_GetMACAddress    02:00:a:b:c:d for ETHER_IP a.b.c.d: a locally
//                             administered unicast address, stable per robot
//                             and different for robots with different
//                             addresses (10.0.1.100 gives 02:00:0a:00:01:64).
//   ERA201D1_GetEtherStatistics
//                             all counters 0: the emulated network is the
//                             host's sockets, with no medium to collide on or
//                             corrupt frames.
//   ERA201D1_GetWLANSettings  mode ETHER_WLAN_MODE_ADHOC for APMODE=0,
//                             ETHER_WLAN_MODE_AP for 1 and 2 (automatic mode
//                             finds the access point); essid ESSID and
//                             stationName HOSTNAME, each cut to 32
//                             characters; channel CHANNEL; encryption
//                             ETHER_WLAN_ENC_WEP when WEPENABLE=1; rate
//                             ETHER_WLAN_RATE_11MB (the card's 802.11b rate);
//                             rts 2347 and fragmentation 2346 (the 802.11
//                             values for "off": frames are never split or
//                             reserved for); sensitivity ETHER_WLAN_DENSITY_LOW.
//                             Missing keys take WLANDFLT.TXT's values
//                             (APMODE=2, CHANNEL=3, WEPENABLE=1).
//   ERA201D1_GetWLANStatistics
//                             link 100, signal 100, noise 0: the host's
//                             network never loses the emulated link; the
//                             three drop counts 0, since no frame with a
//                             wrong network id or key can reach the robot.
//
// In a process with no network settings (no runner set them) every call
// returns ETHER_NO_DEVICE and logs one warning; a null message gives
// ETHER_INVALID_ATTR.
#ifndef _EAR201D1_h_DEFINED
#define _EAR201D1_h_DEFINED

#include <EtherDriverMsg.h>
#include <WLANDriverMsg.h>

#ifdef __cplusplus
extern "C" {
#endif
EtherStatus ERA201D1_GetMACAddress(EtherDriverGetMACAddressMsg* msg);
EtherStatus ERA201D1_GetEtherStatistics(EtherDriverGetStatisticsMsg* msg);
EtherStatus ERA201D1_GetWLANSettings(EtherDriverGetWLANSettingsMsg* msg);
EtherStatus ERA201D1_GetWLANStatistics(EtherDriverGetWLANStatisticsMsg* msg);
#ifdef __cplusplus
}
#endif

#endif
