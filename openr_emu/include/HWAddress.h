// HWAddress.h: a network interface's hardware address, as the AIBO's stack
// passes it (the only kind is the Ethernet MAC address).
//
// The out-of-line members are in libInternet (link with -lInternet, as Sony's
// network samples do). The layout is the robot's: the type, the length, then
// HWADDRESS_MAX_LEN bytes of content, 40 bytes in all.
#ifndef _HWAddress_h_DEFINED
#define _HWAddress_h_DEFINED

#include <antIOStream.h>
#include <antTypes.h>

#define HWADDRESS_MAX_LEN 32

enum HWAddressType { HWADDRESS_INVALID, HWADDRESS_MAC };

struct HWAddress {
    HWAddress() : hwType(HWADDRESS_INVALID), hwLen(0) {}
    HWAddress(const HWAddress& _address);
    /* A MAC address takes the first 6 bytes of _content; any other type gives
     * the invalid address. */
    HWAddress(HWAddressType _type, const byte* _content);

    HWAddress& operator=(const HWAddress& _hw);

    /* Equal when type, length and content are. */
    boolean operator==(const HWAddress& _hw) const;

    /* A MAC address as six hex pairs joined by colons; anything else as
     * "UNKNOWN". */
    OSTREAM& print(OSTREAM& os) const;

    void Init(void) {
        hwType = HWADDRESS_INVALID;
        hwLen = 0;
    }

    void GetContent(int32& len, byte*& content) {
        len = hwLen;
        content = hwContent;
    }
    void ToByte(byte* _dest) {
        for (int32 i = 0; i < hwLen; i++) _dest[i] = hwContent[i];
    }

private:
    HWAddressType hwType;
    int32 hwLen;
    byte hwContent[HWADDRESS_MAX_LEN];
};

inline OSTREAM& operator<<(OSTREAM& os, const HWAddress& addr) { return addr.print(os); }

#endif
