// IPAddress.h: an IPv4 address and port as the AIBO's stack passes them.
//
// The address is held in host byte order: IPAddress(10, 0, 1, 2).Address() is
// 0x0a000102. It stays trivially copyable: programs memcpy address lists.
#ifndef _IPAddress_h_DEFINED
#define _IPAddress_h_DEFINED

#include <Internet.h>
#include <antIOStream.h>
#include <antTypes.h>

struct IPAddress {
    IPAddress() : address(0) {}
    IPAddress(uint32 _address) : address(_address) {}
    IPAddress(int _address) : address((uint32)_address) {}
    IPAddress(byte _b1, byte _b2, byte _b3, byte _b4);
    /* Parses dotted decimal ("10.0.1.2"); anything else gives 0.0.0.0. */
    IPAddress(const char* str);

    boolean operator==(const IPAddress& _ip) const { return address == _ip.address; }
    boolean operator!=(const IPAddress& _ip) const { return address != _ip.address; }
    boolean operator<(const IPAddress& _ip) const { return address < _ip.address; }
    boolean operator<(const uint32 _address) const { return address < _address; }
    IPAddress operator&(const IPAddress& _ip) const { return IPAddress(address & _ip.address); }
    IPAddress operator^(const IPAddress& _ip) const { return IPAddress(address ^ _ip.address); }

    boolean InMulticast() const { return (address & 0xf0000000u) == 0xe0000000u; }
    boolean InBroadcast() const { return address == 0xffffffffu; }
    boolean InLoop() const { return (address & 0xff000000u) == 0x7f000000u; }
    boolean AllHostsGroup() const { return address == 0xe0000001u; }

    uint32 Address() const { return address; }
    /* Writes the address in dotted decimal into buffer, which must hold at
     * least 16 bytes, and returns buffer. */
    char* GetAsString(char* buffer) const;

    /* Writes the address in dotted decimal. */
    OSTREAM& print(OSTREAM& os) const;

private:
    char* intToAscii(char* buffer, int number, bool first = true) const;

    uint32 address;
};

typedef uint16 Port;

extern const IPAddress IP_ADDR_ANY;
extern const IPAddress IP_ADDR_BROADCAST;

#define IP_PORT_ANY 0

inline OSTREAM& operator<<(OSTREAM& os, const IPAddress& addr) { return addr.print(os); }

#endif
