// IPv4Types.h: the error codes of the AIBO's IPv4 protocol layer, with the
// address types they come with. The values are the robot's; operator<< (in
// libInternet) writes a code's name, e.g. IPV4_CONNECTION_RESET.
#ifndef _IPv4Types_h_DEFINED
#define _IPv4Types_h_DEFINED

#include <HWAddress.h>
#include <IPAddress.h>
#include <Internet.h>
#include <antIOStream.h>
#include <antTypes.h>

enum IPv4Error {
    IPV4_SUCCESS = 0,
    IPV4_FAIL = 1,

    IPV4_NOMEMORY = 2,

    IPV4_ADDRESSINUSE = 3,
    IPV4_ADDRESSERROR = 4,

    IPV4_INVALID_REQUEST = 5,

    IPV4_CONNECTION_CLOSED = 6,
    IPV4_CONNECTION_BUSY = 7,
    IPV4_CONNECTION_RESET = 8,
    IPV4_CONNECTION_TIMEOUT = 9,

    IPV4_NETWORK_UNREACHABLE = 10,
    IPV4_HOST_UNREACHABLE = 11,
    IPV4_PROTOCOL_UNREACHABLE = 12,
    IPV4_PORT_UNREACHABLE = 13,
    IPV4_MESSAGE_TOO_LONG = 14,
    IPV4_TIME_EXCEEDED = 15,
    IPV4_TTL_EXCEEDED = 16
};

/* Writes the code's name, or "Unknown IPv4Error: N". */
OSTREAM& operator<<(OSTREAM& os, const IPv4Error error);

#endif
