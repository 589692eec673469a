#include <OPENR/OSyslog.h>
#include <OPENR/core_macro.h>
#include "GwListener.h"

OStatus GwListener::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    return oSUCCESS;
}

OStatus GwListener::DoStart(const OSystemEvent& event)
{
    ENABLE_ALL_SUBJECT;
    ASSERT_READY_TO_ALL_OBSERVER;
    return oSUCCESS;
}

OStatus GwListener::DoStop(const OSystemEvent& event)
{
    DISABLE_ALL_SUBJECT;
    DEASSERT_READY_TO_ALL_OBSERVER;
    return oSUCCESS;
}

OStatus GwListener::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

void GwListener::Notify(const ONotifyEvent& event)
{
    const int* value = (const int*)event.Data(0);
    ++heard_;
    OSYSPRINT(("GwListener: heard %d\n", *value));
    if (heard_ < GWLISTENER_WANTED) observer[event.ObsIndex()]->AssertReady(event.SenderID());
}
