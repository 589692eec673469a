// What Sony's libInternet adds to the stack's address types: HWAddress's
// members and the names of the IPv4 error codes. They live in libantMCOOP
// next to IPAddress; the SDK root's libInternet is a link script that names
// libantMCOOP, so that -lInternet, -lantMCOOP or both resolve every address
// symbol (see CMakeLists.txt).
#include <HWAddress.h>
#include <IPv4Types.h>

#include <cstdio>
#include <cstring>

HWAddress::HWAddress(const HWAddress& _address) : HWAddress() { *this = _address; }

HWAddress::HWAddress(HWAddressType _type, const byte* _content) : HWAddress() {
    if (_type == HWADDRESS_MAC && _content != nullptr) {
        hwType = HWADDRESS_MAC;
        hwLen = 6;
        std::memcpy(hwContent, _content, 6);
    }
}

HWAddress& HWAddress::operator=(const HWAddress& _hw) {
    hwType = _hw.hwType;
    hwLen = _hw.hwLen;
    std::memcpy(hwContent, _hw.hwContent, sizeof(hwContent));
    return *this;
}

boolean HWAddress::operator==(const HWAddress& _hw) const {
    return hwType == _hw.hwType && hwLen == _hw.hwLen &&
           std::memcmp(hwContent, _hw.hwContent, static_cast<std::size_t>(hwLen)) == 0;
}

OSTREAM& HWAddress::print(OSTREAM& os) const {
    if (hwType != HWADDRESS_MAC) return os << "UNKNOWN";
    char text[3 * HWADDRESS_MAX_LEN];
    char* end = text;
    for (int32 i = 0; i < hwLen; i++) {
        end += std::snprintf(end, 4, i == 0 ? "%02x" : ":%02x", hwContent[i]);
    }
    return os << text;
}

OSTREAM& operator<<(OSTREAM& os, const IPv4Error error) {
    static const char* const names[] = {
        "IPV4_SUCCESS",
        "IPV4_FAIL",
        "IPV4_NOMEMORY",
        "IPV4_ADDRESSINUSE",
        "IPV4_ADDRESSERROR",
        "IPV4_INVALID_REQUEST",
        "IPV4_CONNECTION_CLOSED",
        "IPV4_CONNECTION_BUSY",
        "IPV4_CONNECTION_RESET",
        "IPV4_CONNECTION_TIMEOUT",
        "IPV4_NETWORK_UNREACHABLE",
        "IPV4_HOST_UNREACHABLE",
        "IPV4_PROTOCOL_UNREACHABLE",
        "IPV4_PORT_UNREACHABLE",
        "IPV4_MESSAGE_TOO_LONG",
        "IPV4_TIME_EXCEEDED",
        "IPV4_TTL_EXCEEDED",
    };
    const int value = static_cast<int>(error);
    if (value >= 0 && value < static_cast<int>(sizeof(names) / sizeof(names[0]))) {
        return os << names[value];
    }
    return os << "Unknown IPv4Error: " << value;
}
