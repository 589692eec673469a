#include <OPENR/OSyslog.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/core_macro.h>
#include "Crawl.h"

OStatus Crawl::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    return legs_.Open();
}

OStatus Crawl::DoStart(const OSystemEvent& event)
{
    legs_.EnableGains();
    SendNext();
    SendNext();
    subject[sbjMove]->NotifyObservers();
    ENABLE_ALL_SUBJECT;
    ASSERT_READY_TO_ALL_OBSERVER;
    return oSUCCESS;
}

OStatus Crawl::DoStop(const OSystemEvent& event)
{
    DISABLE_ALL_SUBJECT;
    DEASSERT_READY_TO_ALL_OBSERVER;
    OSYSPRINT(("Crawl: %d frames\n", legs_.Frames()));
    return oSUCCESS;
}

OStatus Crawl::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

void Crawl::SendNext()
{
    RCRegion* region = legs_.Next(CRAWL_GAIT);
    if (region != 0) subject[sbjMove]->SetData(region);
}

void Crawl::Ready(const OReadyEvent& event)
{
    if (!event.IsAssert()) return;
    SendNext();
    subject[sbjMove]->NotifyObservers();
}
