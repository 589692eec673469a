#include <OPENR/OSyslog.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/core_macro.h>
#include "RtSubject.h"

OStatus RtSubject::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    region_ = new RCRegion(64);
    ODesignDataID id;
    byte* data;
    size_t size;
    if (OPENR::FindDesignData("RT_COPY", &id, &data, &size) == oSUCCESS) {
        copy_ = true;
        OPENR::DeleteDesignData(id);
    }
    return oSUCCESS;
}

OStatus RtSubject::DoStart(const OSystemEvent& event)
{
    subject[sbjOut]->SetData(region_);
    subject[sbjOut]->NotifyObservers();
    return oSUCCESS;
}

OStatus RtSubject::DoStop(const OSystemEvent& event)
{
    OSYSPRINT(("RtSubject: %lu round trips\n", count_));
    return oSUCCESS;
}

void RtSubject::Ready(const OReadyEvent& event)
{
    if (!event.IsAssert()) return;
    count_++;
    if (copy_) {
        char payload[64] = {0};
        subject[sbjOut]->SetData(payload, sizeof(payload));
    } else {
        subject[sbjOut]->SetData(region_);
    }
    subject[sbjOut]->NotifyObservers();
}
