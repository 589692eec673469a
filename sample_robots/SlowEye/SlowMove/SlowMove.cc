#include <math.h>
#include <OPENR/OSyslog.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/OUnits.h>
#include <OPENR/core_macro.h>
#include "SlowMove.h"
#include "Burn.h"
#include "FreeRegion.h"

static const char* const PAN_LOCATOR = "PRM:/r1/c1/c2-Joint2:j2";

SlowMove::SlowMove() : pan_(oprimitiveID_UNDEF), frames_(0), result_(0)
{
    for (int v = 0; v < SLOWMOVE_VECTORS; v++) region_[v] = 0;
}

OStatus SlowMove::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    if (OPENR::OpenPrimitive(PAN_LOCATOR, &pan_) != oSUCCESS) {
        OSYSLOG1((osyslogERROR, "SlowMove: cannot open %s", PAN_LOCATOR));
        return oFAIL;
    }
    for (int v = 0; v < SLOWMOVE_VECTORS; v++) {
        MemoryRegionID id;
        OCommandVectorData* vec;
        if (OPENR::NewCommandVectorData(1, &id, &vec) != oSUCCESS) return oFAIL;
        vec->SetNumData(1);
        vec->GetInfo(0)->Set(odataJOINT_COMMAND2, pan_, 1);
        region_[v] = new RCRegion(vec->vectorInfo.memRegionID, vec->vectorInfo.offset, (void*)vec,
                                  vec->vectorInfo.totalSize);
    }
    return oSUCCESS;
}

OStatus SlowMove::DoStart(const OSystemEvent& event)
{
    OPENR::EnableJointGain(pan_);
    OPENR::SetDefaultJointGain(pan_);
    SendNext();
    SendNext();
    subject[sbjMove]->NotifyObservers();
    ENABLE_ALL_SUBJECT;
    ASSERT_READY_TO_ALL_OBSERVER;
    return oSUCCESS;
}

OStatus SlowMove::DoStop(const OSystemEvent& event)
{
    DISABLE_ALL_SUBJECT;
    DEASSERT_READY_TO_ALL_OBSERVER;
    OSYSPRINT(("SlowMove: %d frames sent\n", frames_));
    return oSUCCESS;
}

OStatus SlowMove::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

// One frame of a slow pan, from the frames sent so far: a late vector does
// not catch up, it goes on from where the head was left.
void SlowMove::SendNext()
{
    RCRegion* region = FreeRegion(region_, SLOWMOVE_VECTORS);
    if (region == 0) return;
    OCommandVectorData* vec = (OCommandVectorData*)region->Base();
    OJointCommandValue2* value = (OJointCommandValue2*)vec->GetData(0)->value;
    value[0].value = oradians(SLOWMOVE_AMPLITUDE_DEG * sin(frames_ * 0.01));
    frames_++;
    subject[sbjMove]->SetData(region);
}

void SlowMove::Ready(const OReadyEvent& event)
{
    if (!event.IsAssert()) return;
    result_ += Burn(SLOWMOVE_PASSES);
    SendNext();
    subject[sbjMove]->NotifyObservers();
}
