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

void Crasher::Boom(void* msg)
{
    if (strcmp(mode_, "segv") == 0) *nowhere = 1;
    if (strcmp(mode_, "abort") == 0) abort();
    if (strcmp(mode_, "throw") == 0) throw std::runtime_error("thrown on purpose");
    if (strcmp(mode_, "exit2") == 0) exit(2);
    if (strcmp(mode_, "spin") == 0) {
        // A handler that never returns; volatile, so that the loop is not optimised away.
        volatile unsigned long turns = 0;
        for (;;) ++turns;
    }
    OSYSPRINT(("Crasher: survived\n"));
}
