#include <stdlib.h>
#include <string.h>
#include <stdexcept>
#include <MCOOP.h>
#include <OPENR/OSyslog.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/core_macro.h>
#include "Crasher.h"

OStatus Crasher::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    return oSUCCESS;
}

OStatus Crasher::DoStart(const OSystemEvent& event)
{
    ODesignDataID id;
    byte* data;
    size_t size;
    strcpy(mode_, "none");
    if (OPENR::FindDesignData("CRASH_MODE", &id, &data, &size) == oSUCCESS) {
        size_t n = size < sizeof(mode_) - 1 ? size : sizeof(mode_) - 1;
        memcpy(mode_, data, n);
        mode_[n] = 0;
        char* newline = strchr(mode_, '\n');
        if (newline) *newline = 0;
        OPENR::DeleteDesignData(id);
    }
    OSYSPRINT(("Crasher: will %s\n", mode_));
    TimeEventInfoWithRelativeTime in100ms(RelativeTime(0, 100));
    EventID event_id;
    SetTimeEvent(&in100ms, myOID_, Extra_Entry[entryBoom], 0, 0, &event_id);
    return oSUCCESS;
}

static int* volatile nowhere = 0;
// Through volatiles, so that the compiler cannot fold the operations away.
static volatile float zero = 0.0f;
static volatile float huge = 1.0e10f;
static volatile float tiny = 1.0e-39f;  // a denormalized float
static volatile float big = 3.0e38f;
static volatile float minus_five = -5.0f;
static volatile float forty_thousand = 40000.0f;
static volatile float result;
static volatile int converted;

void Crasher::Boom(void* msg)
{
    if (strcmp(mode_, "segv") == 0) *nowhere = 1;
    if (strcmp(mode_, "abort") == 0) abort();
    if (strcmp(mode_, "throw") == 0) throw std::runtime_error("thrown on purpose");
    if (strcmp(mode_, "exit2") == 0) exit(2);
    // Floating-point faults, as the robot's FPU takes them (aperios/fpu.h): a denormalized
    // operand, a NaN operand and a conversion out of range trap (fpu-denormal, fpu-nan-use,
    // fpu-convert); making a NaN and comparing it (fpu-nan), conversions C leaves undefined
    // but the robot's FPU converts (fpu-convert-ok), overflow and division by zero (fpu-inf)
    // go on.
    if (strcmp(mode_, "fpu-nan") == 0) {
        result = zero / zero;
        float made = result;
        OSYSPRINT(("Crasher: 0/0 is %s\n", made != made ? "not a number" : "?"));
    }
    if (strcmp(mode_, "fpu-nan-use") == 0) {
        result = zero / zero;
        result = result * 3.0f;
    }
    if (strcmp(mode_, "fpu-convert") == 0) converted = (int)huge;
    if (strcmp(mode_, "fpu-convert-ok") == 0) {
        unsigned int u = (unsigned int)minus_five;
        short s = (short)forty_thousand;
        long long ll = (long long)huge;
        OSYSPRINT(("Crasher: converted %u %d %lld\n", u, (int)s, ll));
    }
    if (strcmp(mode_, "fpu-denormal") == 0) result = tiny * 3.0f;
    if (strcmp(mode_, "fpu-inf") == 0) {
        result = big * big;
        OSYSPRINT(("Crasher: overflow gives %s\n", result > big ? "inf" : "?"));
        result = 1.0f / zero;
        OSYSPRINT(("Crasher: 1/0 gives %s\n", result > big ? "inf" : "?"));
    }
    if (strcmp(mode_, "spin") == 0) {
        // A handler that never returns; volatile, so that the loop is not optimised away.
        volatile unsigned long turns = 0;
        for (;;) ++turns;
    }
    OSYSPRINT(("Crasher: survived\n"));
}
