// The Turn sample's gait, apart from its object so that tests can
// predict from the same numbers what it should do.
#ifndef TurnGait_h_DEFINED
#define TurnGait_h_DEFINED

#include "FourBeatGait.h"

// Swing order left hind, right hind, right fore, left fore: Crawl's order,
// with the left legs stepping back, leaves the body origin outside the
// three standing paws when the left hind leg lifts, and the body tips onto
// it. Steps in Leg order (left fore, left hind, right fore, right hind), 6
// degrees; 64 ms per key pose, half a second to ease into the first one.
static const FourBeatGait TURN_GAIT = {{1, 3, 2, 0},
    {-6.0, -6.0, 6.0, 6.0}, {6.0, -6.0, -6.0, 6.0}, 15.0, 20.0, 70.0, 8, 64};

#endif
