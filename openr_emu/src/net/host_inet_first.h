// Sony's Internet.h defines the IPPROTO_ and IPPORT_ constants as plain
// macros, which break the host's <netinet/in.h> (an enum of the same names)
// when Sony's comes first, and redefine glibc's own macros when it comes
// second. Code that uses both includes the host's socket headers first, then
// this header, then Sony's: the host's declarations are parsed by then, and
// Sony's values (the same numbers) take the names from here on.
#pragma once

#include <netinet/in.h>

#undef IPPROTO_IP
#undef IPPROTO_ICMP
#undef IPPROTO_IGMP
#undef IPPROTO_GGP
#undef IPPROTO_TCP
#undef IPPROTO_EGP
#undef IPPROTO_PUP
#undef IPPROTO_UDP
#undef IPPROTO_IDP
#undef IPPROTO_TP
#undef IPPROTO_EON
#undef IPPROTO_ENCAP
#undef IPPROTO_RAW
#undef IPPROTO_MAX
