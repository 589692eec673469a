#include <OPENR/core_macro.h>
#include "RtObserver.h"

OStatus RtObserver::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    return oSUCCESS;
}

OStatus RtObserver::DoStart(const OSystemEvent& event)
{
    ASSERT_READY_TO_ALL_OBSERVER;
    return oSUCCESS;
}

void RtObserver::Notify(const ONotifyEvent& event)
{
    observer[event.ObsIndex()]->AssertReady();
}
