#include <OPENR/OSyslog.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/core_macro.h>
#include "Tumble.h"

OStatus Tumble::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    return legs_.Open();
}

OStatus Tumble::DoStart(const OSystemEvent& event)
{
    legs_.EnableGains();
    SendNext();
    SendNext();
    subject[sbjMove]->NotifyObservers();
    ENABLE_ALL_SUBJECT;
    ASSERT_READY_TO_ALL_OBSERVER;
    return oSUCCESS;
}

OStatus Tumble::DoStop(const OSystemEvent& event)
{
    DISABLE_ALL_SUBJECT;
    DEASSERT_READY_TO_ALL_OBSERVER;
    OSYSPRINT(("Tumble: %d frames\n", legs_.Frames()));
    return oSUCCESS;
}

OStatus Tumble::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

void Tumble::SendNext()
{
    RCRegion* region = legs_.NextOf(TumbleTargets);
    if (region != 0) subject[sbjMove]->SetData(region);
}

void Tumble::Ready(const OReadyEvent& event)
{
    if (!event.IsAssert()) return;
    SendNext();
    subject[sbjMove]->NotifyObservers();
}
