#include <OPENR/OSyslog.h>
#include <OPENR/core_macro.h>
#include "Judge.h"
#include "Report.h"

Judge::Judge() : scoutFrame_(0), agreed_(0), disagreed_(0)
{
}

OStatus Judge::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    return oSUCCESS;
}

OStatus Judge::DoStart(const OSystemEvent& event)
{
    ENABLE_ALL_SUBJECT;
    ASSERT_READY_TO_ALL_OBSERVER;
    return oSUCCESS;
}

OStatus Judge::DoStop(const OSystemEvent& event)
{
    DISABLE_ALL_SUBJECT;
    DEASSERT_READY_TO_ALL_OBSERVER;
    OSYSPRINT(("Judge: %d vectors agreed, %d disagreed\n", agreed_, disagreed_));
    return oSUCCESS;
}

OStatus Judge::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

void Judge::Notify(const ONotifyEvent& event)
{
    const Report* report = (const Report*)event.Data(0);
    if (report->from == REPORT_SCOUT) {
        scoutFrame_ = report->frame;
    } else if (scoutFrame_ == report->frame) {
        agreed_++;
    } else {
        // The bug: Keeper's report came first, and Scout's is of the vector before.
        disagreed_++;
        OSYSPRINT(("Judge: Keeper reports frame %lu but Scout frame %lu\n",
                   (unsigned long)report->frame, (unsigned long)scoutFrame_));
    }
    observer[event.ObsIndex()]->AssertReady();
}
