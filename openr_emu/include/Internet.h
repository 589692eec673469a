// Internet.h: IP protocol numbers and port ranges, as the AIBO's stack names them.
#ifndef Internet_h_DEFINED
#define Internet_h_DEFINED

#include <Types.h>

#define IPPROTO_IP 0
#define IPPROTO_ICMP 1
#define IPPROTO_IGMP 2
#define IPPROTO_GGP 3
#define IPPROTO_TCP 6
#define IPPROTO_EGP 8
#define IPPROTO_PUP 12
#define IPPROTO_UDP 17
#define IPPROTO_IDP 22
#define IPPROTO_TP 29
#define IPPROTO_EON 80
#define IPPROTO_ENCAP 98
#define IPPROTO_RAW 255
#define IPPROTO_MAX 256

typedef uint16 Protocol;

#define IPPORT_RESERVED 1024
#define IPPORT_USERRESERVED 5000

#endif
