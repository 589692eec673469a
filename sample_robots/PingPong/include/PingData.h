// PingData: what Pinger sends its two observers, in a shared region.
#ifndef PingData_h_DEFINED
#define PingData_h_DEFINED

#include <Types.h>

struct PingData {
    longword round;       // 1, 2, 3, ...
    longword region;      // which of Pinger's regions carries it
    char text[24];
};

const longword PING_ROUNDS = 5;

#endif
