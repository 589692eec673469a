#include <MCOOP.h>
#include <OPENR/OSyslog.h>
#include <OPENR/core_macro.h>
#include "Counter.h"
#include "PingData.h"

Counter::Counter() : count_(0) {}

OStatus Counter::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    return oSUCCESS;
}

OStatus Counter::DoStart(const OSystemEvent& event)
{
    ENABLE_ALL_SUBJECT;
    ASSERT_READY_TO_ALL_OBSERVER;
    return oSUCCESS;
}

OStatus Counter::DoStop(const OSystemEvent& event)
{
    DISABLE_ALL_SUBJECT;
    DEASSERT_READY_TO_ALL_OBSERVER;
    OSYSPRINT(("Counter: %d pings\n", count_));
    return oSUCCESS;
}

OStatus Counter::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

void Counter::Notify(const ONotifyEvent& event)
{
    const PingData* ping = (const PingData*)event.Data(0);
    SystemTime now;
    GetSystemTime(&now);
    count_++;
    OSYSPRINT(("Counter: %s (%d data) at %u.%06u s\n", ping->text, event.NumOfData(),
               now.seconds, now.useconds));
    observer[event.ObsIndex()]->AssertReady();
}
