#include <OPENR/core_macro.h>
#include "Keeper.h"
#include "Report.h"

OStatus Keeper::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    return oSUCCESS;
}

OStatus Keeper::DoStart(const OSystemEvent& event)
{
    ENABLE_ALL_SUBJECT;
    ASSERT_READY_TO_ALL_OBSERVER;
    return oSUCCESS;
}

OStatus Keeper::DoStop(const OSystemEvent& event)
{
    DISABLE_ALL_SUBJECT;
    DEASSERT_READY_TO_ALL_OBSERVER;
    return oSUCCESS;
}

OStatus Keeper::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

void Keeper::Notify(const ONotifyEvent& event)
{
    OSensorFrameVectorData* sensors = (OSensorFrameVectorData*)event.Data(0);
    Report report;
    report.from = REPORT_KEEPER;
    report.frame = sensors->GetInfo(0)->frameNumber;
    subject[sbjReport]->SetData(&report, sizeof(report));
    subject[sbjReport]->NotifyObservers();
    observer[event.ObsIndex()]->AssertReady();
}
