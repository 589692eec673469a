#include <stdio.h>
#include <string.h>
#include <MCOOP.h>
#include <OPENR/OSyslog.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/core_macro.h>
#include "Ticker.h"

Ticker::Ticker() : ticks_(0) {}

OStatus Ticker::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    return oSUCCESS;
}

OStatus Ticker::DoStart(const OSystemEvent& event)
{
    ODesignDataID id;
    byte* data;
    size_t size;
    if (OPENR::FindDesignData("GREETING", &id, &data, &size) == oSUCCESS) {
        OSYSPRINT(("Ticker: design data GREETING is %d bytes: %.*s", (int)size, (int)size,
                   (const char*)data));
        OPENR::DeleteDesignData(id);
    } else {
        OSYSPRINT(("Ticker: no design data GREETING\n"));
    }

    // The memory stick is FAT: names match whatever their case.
    FILE* fp = fopen("/ms/open-r/mw/data/p/greeting.txt", "r");
    if (fp != 0) {
        char line[64];
        if (fgets(line, sizeof(line), fp) != 0) OSYSPRINT(("Ticker: fopen read: %s", line));
        fclose(fp);
    } else {
        OSYSPRINT(("Ticker: fopen failed\n"));
    }

    TimeEventInfoWithRelativeTime every250ms(RelativeTime(0, 250), RelativeTime(0, 250));
    SetTimeEvent(&every250ms, myOID_, Extra_Entry[entryTick], 0, 0, &tickEvent_);
    return oSUCCESS;
}

OStatus Ticker::DoStop(const OSystemEvent& event)
{
    OSYSPRINT(("Ticker: %d ticks\n", ticks_));
    return oSUCCESS;
}

OStatus Ticker::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

void Ticker::Tick(void* msg)
{
    SystemTime now;
    GetSystemTime(&now);
    ticks_++;
    OSYSPRINT(("Ticker: tick %d at %u.%06u s\n", ticks_, now.seconds, now.useconds));
    if (ticks_ == TICKER_TICKS) {
        CancelEvent(tickEvent_);
        OSYSPRINT(("Ticker: cancelled the time event\n"));
    }
}
