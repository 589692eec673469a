// What Scout and Keeper tell Judge once per sensor vector: who, and the
// number of the vector's first 8 ms frame.
#ifndef Report_h_DEFINED
#define Report_h_DEFINED

#include <Types.h>

const int REPORT_SCOUT = 1;
const int REPORT_KEEPER = 2;

struct Report {
    int from;
    longword frame;
};

#endif
