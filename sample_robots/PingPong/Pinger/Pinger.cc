#include <stdio.h>
#include <OPENR/OSyslog.h>
#include <OPENR/core_macro.h>
#include "Pinger.h"
#include "PingData.h"

Pinger::Pinger() : round_(0)
{
    for (int i = 0; i < PINGER_REGIONS; i++) region_[i] = 0;
}

OStatus Pinger::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    for (int i = 0; i < PINGER_REGIONS; i++) region_[i] = new RCRegion(sizeof(PingData));
    return oSUCCESS;
}

// The first ping goes out before any observer has asserted ready: the
// subject keeps it and delivers it when each observer asserts.
OStatus Pinger::DoStart(const OSystemEvent& event)
{
    ENABLE_ALL_SUBJECT;
    ASSERT_READY_TO_ALL_OBSERVER;
    SendPing();
    return oSUCCESS;
}

OStatus Pinger::DoStop(const OSystemEvent& event)
{
    DISABLE_ALL_SUBJECT;
    DEASSERT_READY_TO_ALL_OBSERVER;
    OSYSPRINT(("Pinger: sent %u pings\n", round_));
    return oSUCCESS;
}

OStatus Pinger::DoDestroy(const OSystemEvent& event)
{
    for (int i = 0; i < PINGER_REGIONS; i++) region_[i]->RemoveReference();
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

// Only when every observer has taken the last ping does the next one go.
void Pinger::Ready(const OReadyEvent& event)
{
    if (!event.IsAssert()) return;
    if (!subject[sbjBall]->IsAllReady()) return;
    if (round_ < PING_ROUNDS) SendPing();
}

// A region is free when Pinger holds the only reference to it.
int Pinger::FindFreeRegion()
{
    for (int i = 0; i < PINGER_REGIONS; i++) {
        if (region_[i]->NumberOfReference() == 1) return i;
    }
    return -1;
}

void Pinger::SendPing()
{
    int index = FindFreeRegion();
    if (index < 0) {
        OSYSLOG1((osyslogERROR, "Pinger: no free region for round %u", round_ + 1));
        return;
    }
    round_++;
    PingData* ping = (PingData*)region_[index]->Base();
    ping->round = round_;
    ping->region = index;
    sprintf(ping->text, "ping #%u", round_);
    OSYSPRINT(("Pinger: round %u in region %d\n", round_, index));
    subject[sbjBall]->SetData(region_[index]);
    subject[sbjBall]->NotifyObservers();
}
