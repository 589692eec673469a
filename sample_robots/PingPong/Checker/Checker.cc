#include <OPENR/OSyslog.h>
#include <OPENR/core_macro.h>
#include "Checker.h"
#include "PingData.h"

Checker::Checker() : previous_(0) {}

OStatus Checker::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    return oSUCCESS;
}

OStatus Checker::DoStart(const OSystemEvent& event)
{
    ENABLE_ALL_SUBJECT;
    ASSERT_READY_TO_ALL_OBSERVER;
    return oSUCCESS;
}

OStatus Checker::DoStop(const OSystemEvent& event)
{
    DISABLE_ALL_SUBJECT;
    DEASSERT_READY_TO_ALL_OBSERVER;
    if (previous_ != 0) previous_->RemoveReference();
    previous_ = 0;
    return oSUCCESS;
}

OStatus Checker::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

void Checker::Notify(const ONotifyEvent& event)
{
    const PingData* ping = (const PingData*)event.Data(0);
    if (previous_ != 0) {
        const PingData* last = (const PingData*)previous_->Base();
        OSYSPRINT(("Checker: round %u after %u: %s\n", ping->round, last->round,
                   ping->round == last->round + 1 ? "in order" : "OUT OF ORDER"));
        previous_->RemoveReference();
    } else {
        OSYSPRINT(("Checker: first round %u\n", ping->round));
    }
    previous_ = event.RCData(0);
    previous_->AddReference();
    observer[event.ObsIndex()]->AssertReady();
}
