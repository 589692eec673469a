// WLANDriverMsg.h: the wireless side of the AIBO's network driver (the
// ERA-201D1 card): its modes, encryption, rates and sensitivities, its
// statistics, and the messages that read or set them.
//
// The emulator answers EtherDriverGetWLANSettingsMsg and
// EtherDriverGetWLANStatisticsMsg through libERA201D1 (ERA201D1.h) from the
// memory stick's WLANCONF.TXT; the Set messages are declared for programs that
// name them, and no object serves them (the settings come from the file, as
// they do at the robot's boot). Every structure has the robot's size and
// offsets: the enums and uint32 are 32 bits, the char arrays unpadded.
#ifndef WLANDriverMsg_h_DEFINED
#define WLANDriverMsg_h_DEFINED

#include <EtherTypes.h>
#include <Types.h>

/* APMODE=0 in WLANCONF.TXT is ad hoc (demo) mode; 1 (and 2, automatic, on a
 * network with an access point) is the access point's. */
enum EtherWLANMode { ETHER_WLAN_MODE_ADHOC = 0, ETHER_WLAN_MODE_AP };

enum EtherWLANEncryption { ETHER_WLAN_ENC_OFF = 0, ETHER_WLAN_ENC_WEP };

enum EtherWLANRate {
    ETHER_WLAN_RATE_1MB = 0,
    ETHER_WLAN_RATE_2MB,
    ETHER_WLAN_RATE_5_5MB,
    ETHER_WLAN_RATE_11MB,
    ETHER_WLAN_RATE_AUTO
};

enum EtherWLANSensitivity {
    ETHER_WLAN_DENSITY_LOW = 0,
    ETHER_WLAN_DENSITY_MED,
    ETHER_WLAN_DENSITY_HIGH
};

/* link, signal and noise are percentages of their maximum; the counts are of
 * frames dropped for a wrong network id, a wrong key, or anything else. */
struct EtherWLANStatistics {
    uint8 link;
    uint8 signal;
    uint8 noise;
    uint32 invalidIDCount;
    uint32 invalidEncCount;
    uint32 invalidMiscCount;
};

#define ETHER_WLAN_ESSID_MAX 32
#define ETHER_WLAN_STATIONNAME_MAX 32
#define ETHER_WLAN_ENC_MAX 5
#define ETHER_WLAN_ENC_128_MAX 13

/* essid and stationName hold up to 32 characters and their terminating '\0'. */
struct EtherDriverGetWLANSettingsMsg {
    uint32 port;
    EtherWLANMode mode;
    char essid[ETHER_WLAN_ESSID_MAX + 1];
    char stationName[ETHER_WLAN_STATIONNAME_MAX + 1];
    uint32 channel;
    EtherWLANEncryption encryption;
    EtherWLANRate rate;
    uint32 rts;
    uint32 fragmentation;
    EtherWLANSensitivity sensitivity;
    EtherStatus status;
};

struct EtherDriverSetWLANModeMsg {
    uint32 port;
    EtherWLANMode mode;
    EtherStatus status;
};

/* The Set messages carry their strings unterminated, with a length. */
struct EtherDriverSetWLANESSIDMsg {
    uint32 port;
    char essid[ETHER_WLAN_ESSID_MAX];
    uint32 length;
    EtherStatus status;
};

struct EtherDriverSetWLANStationNameMsg {
    uint32 port;
    char stationName[ETHER_WLAN_STATIONNAME_MAX];
    uint32 length;
    EtherStatus status;
};

struct EtherDriverSetWLANChannelMsg {
    uint32 port;
    uint32 channel;
    EtherStatus status;
};

struct EtherDriverSetWLANEncryptionMsg {
    uint32 port;
    EtherWLANEncryption type;
    char key[ETHER_WLAN_ENC_MAX];
    EtherStatus status;
};

struct EtherDriverSetWLANEncryption128Msg {
    uint32 port;
    EtherWLANEncryption type;
    char key[ETHER_WLAN_ENC_128_MAX];
    EtherStatus status;
};

struct EtherDriverSetWLANRateMsg {
    uint32 port;
    EtherWLANRate rate;
    EtherStatus status;
};

struct EtherDriverSetWLANMediumReservationMsg {
    uint32 port;
    uint32 threshold;
    EtherStatus status;
};

struct EtherDriverSetWLANFragmentationMsg {
    uint32 port;
    uint32 threshold;
    EtherStatus status;
};

struct EtherDriverSetWLANSensitivityMsg {
    uint32 port;
    EtherWLANSensitivity sensitivity;
    EtherStatus status;
};

struct EtherDriverGetWLANStatisticsMsg {
    uint32 port;
    EtherWLANStatistics statistics;
    EtherStatus status;
};

#endif
