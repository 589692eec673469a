#include <OPENR/OSyslog.h>
#include <OPENR/core_macro.h>
#include "GwTalker.h"

OStatus GwTalker::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    return oSUCCESS;
}

OStatus GwTalker::DoStart(const OSystemEvent& event)
{
    ENABLE_ALL_SUBJECT;
    ASSERT_READY_TO_ALL_OBSERVER;
    return oSUCCESS;
}

OStatus GwTalker::DoStop(const OSystemEvent& event)
{
    DISABLE_ALL_SUBJECT;
    DEASSERT_READY_TO_ALL_OBSERVER;
    return oSUCCESS;
}

OStatus GwTalker::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

void GwTalker::Ready(const OReadyEvent& event)
{
    if (!event.IsAssert()) return;
    ++count_;
    subject[sbjCount]->SetData(&count_, sizeof(count_));
    subject[sbjCount]->NotifyObservers();
    OSYSPRINT(("GwTalker: sent %d\n", count_));
}
