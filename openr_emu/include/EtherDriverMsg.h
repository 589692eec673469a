// EtherDriverMsg.h: the messages of the AIBO's Ethernet driver API: the
// device's information and mode, its MAC address, its statistics, and the
// client, transmit and receive requests of a program that talks to the
// driver directly.
//
// The emulator answers the four queries that libERA201D1 makes (see
// ERA201D1.h); nothing drives the card frame by frame, so the client,
// transmit and receive messages are declared for programs that name them and
// are served by no object. Every structure without a pointer or size_t member
// has the robot's size and offsets (uint32 and the enums are 32 bits).
#ifndef EtherDriverMsg_h_DEFINED
#define EtherDriverMsg_h_DEFINED

#include <EtherTypes.h>
#include <Types.h>

struct EtherDeviceInfo {
    uint32 nrPorts;
    uint32 capabilities;
};

/* A bit of EtherDeviceInfo::capabilities. */
#define ETHER_CAP_MODE_AUTONEGOTIATION 1

enum EtherDeviceMode {
    ETHER_MODE_10BASET = 0,
    ETHER_MODE_10BASET_FULLDUPLEX,
    ETHER_MODE_100BASETX,
    ETHER_MODE_100BASETX_FULLDUPLEX,
    ETHER_MODE_100BASET4,
    ETHER_MODE_AUTONEGOTIATION
};

/* The link-layer error counters of one port. */
struct EtherStatistics {
    uint32 carrierSenseErrorCount;
    uint32 lateCollisionCount;
    uint32 excessiveCollisionCount;
    uint32 singleCollisionCount;
    uint32 multipleCollisionCount;
    uint32 deferredCount;
    uint32 alignmentErrorCount;
    uint32 fcsErrorCount;
    uint32 frameTooLongCount;
};

typedef uint32 EtherClientHandle;

enum EtherPromiscLevel {
    ETHER_PROMISC_PHYS = 0x01,
    ETHER_PROMISC_RAW = 0x02,
    ETHER_PROMISC_MULTI = 0x04
};

enum EtherTxmitNotificationFlag {
    ETHER_NOTIFY_NEVER = 0x01,
    ETHER_NOTIFY_ONCE = 0x02,
    ETHER_NOTIFY_FREED = 0x04
};

/* What the driver sends a registered client. */
struct EtherDriverTxmitNotificationMsg {
    uint32 frameCount;
    EtherClientHandle client;
    void* cookie;
    EtherStatus status;
};

struct EtherDriverRcvNotificationMsg {
    uint32 frameCount;
    EtherClientHandle client;
    void* cookie;
};

/* The requests. Each answers in its status member. */
struct EtherDriverGetDeviceInfoMsg {
    EtherDeviceInfo deviceInfo;
    EtherStatus status;
};

struct EtherDriverGetMACAddressMsg {
    uint32 port;
    EtherMACAddress address;
    EtherStatus status;
};

struct EtherDriverSetMACAddressMsg {
    uint32 port;
    EtherMACAddress address;
    EtherStatus status;
};

struct EtherDriverGetDeviceModeMsg {
    uint32 port;
    EtherDeviceMode mode;
    EtherStatus status;
};

struct EtherDriverSetDeviceModeMsg {
    uint32 port;
    EtherDeviceMode mode;
    EtherStatus status;
};

struct EtherDriverGetStatisticsMsg {
    uint32 port;
    EtherStatistics statistics;
    EtherStatus status;
};

struct EtherDriverRegisterClientMsg {
    uint32 port;
    OID client;
    Selector txmitNotification;
    Selector rcvNotification;
    void* cookie;
    size_t txmitBufSize;
    size_t rcvBufSize;

    EtherClientHandle clientHandle;
    EtherFrameBufferID bufferID;
    EtherStatus status;
};

struct EtherDriverDeregisterClientMsg {
    EtherClientHandle client;
    EtherStatus status;
};

struct EtherDriverTransmitMsg {
    EtherClientHandle client;
    uint32 nrFrames;
    EtherTxmitNotificationFlag flag;
};

struct EtherDriverStartReceiveMsg {
    EtherClientHandle client;
    EtherProtocolType proto;
    EtherStatus status;
};

struct EtherDriverStopReceiveMsg {
    EtherClientHandle client;
    EtherProtocolType proto;
    EtherStatus status;
};

struct EtherDriverStartReceivePromiscMsg {
    EtherClientHandle client;
    EtherPromiscLevel level;
    EtherStatus status;
};

struct EtherDriverStopReceivePromiscMsg {
    EtherClientHandle client;
    EtherPromiscLevel level;
    EtherProtocolType proto;
    EtherStatus status;
};

struct EtherDriverAddAddressMsg {
    EtherClientHandle client;
    EtherMACAddress address;
    EtherStatus status;
};

struct EtherDriverRemoveAddressMsg {
    EtherClientHandle client;
    EtherMACAddress address;
    EtherStatus status;
};

#endif
