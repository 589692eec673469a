// The Crawl sample's gait, apart from its object so that tests can
// predict from the same numbers what it should do.
#ifndef CrawlGait_h_DEFINED
#define CrawlGait_h_DEFINED

#include "FourBeatGait.h"

// The walk: 8 degrees of J1 a step on every leg, no J2, 64 ms per key pose,
// half a second to ease into the first one.
static const FourBeatGait CRAWL_GAIT = {{1, 0, 3, 2},
    {8.0, 8.0, 8.0, 8.0}, {0.0, 0.0, 0.0, 0.0}, 0.0, 20.0, 70.0, 8, 64};

#endif
