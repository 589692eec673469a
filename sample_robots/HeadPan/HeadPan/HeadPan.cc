#include <math.h>
#include <OPENR/OSyslog.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/OUnits.h>
#include <OPENR/core_macro.h>
#include "HeadPan.h"
#include "FreeRegion.h"

static const char* const LOCATORS[HEADPAN_JOINTS] = {
    "PRM:/r1/c1-Joint2:j1", "PRM:/r1/c1/c2-Joint2:j2", "PRM:/r1/c1/c2/c3-Joint2:j3"
};
static const int PAN = 1;

HeadPan::HeadPan() : frame_(0)
{
    for (int v = 0; v < HEADPAN_VECTORS; v++) region_[v] = 0;
}

OStatus HeadPan::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    for (int j = 0; j < HEADPAN_JOINTS; j++) {
        if (OPENR::OpenPrimitive(LOCATORS[j], &joint_[j]) != oSUCCESS) {
            OSYSLOG1((osyslogERROR, "HeadPan: cannot open %s", LOCATORS[j]));
            return oFAIL;
        }
    }
    for (int v = 0; v < HEADPAN_VECTORS; v++) {
        MemoryRegionID id;
        OCommandVectorData* vec;
        if (OPENR::NewCommandVectorData(HEADPAN_JOINTS, &id, &vec) != oSUCCESS) return oFAIL;
        vec->SetNumData(HEADPAN_JOINTS);
        for (int j = 0; j < HEADPAN_JOINTS; j++) {
            vec->GetInfo(j)->Set(odataJOINT_COMMAND2, joint_[j], ocommandMAX_FRAMES);
        }
        region_[v] = new RCRegion(vec->vectorInfo.memRegionID, vec->vectorInfo.offset, (void*)vec,
                                  vec->vectorInfo.totalSize);
    }
    return oSUCCESS;
}

// As Sony's samples do: start from where the joints are, then give them gains.
OStatus HeadPan::DoStart(const OSystemEvent& event)
{
    for (int j = 0; j < HEADPAN_JOINTS; j++) {
        OJointValue current;
        OPENR::GetJointValue(joint_[j], &current);
        start_[j] = current.value / 1000000.0;
        OPENR::EnableJointGain(joint_[j]);
    }
    OPENR::SetDefaultJointGain(oprimitiveID_UNDEF);
    SendNext();
    SendNext();
    subject[sbjMove]->NotifyObservers();
    ENABLE_ALL_SUBJECT;
    ASSERT_READY_TO_ALL_OBSERVER;
    return oSUCCESS;
}

OStatus HeadPan::DoStop(const OSystemEvent& event)
{
    DISABLE_ALL_SUBJECT;
    DEASSERT_READY_TO_ALL_OBSERVER;
    OSYSPRINT(("HeadPan: %d frames commanded\n", frame_));
    return oSUCCESS;
}

OStatus HeadPan::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

double HeadPan::Target(int joint, int frame) const
{
    if (frame < HEADPAN_EASE_FRAMES) {
        return start_[joint] * (1.0 - (double)frame / HEADPAN_EASE_FRAMES);
    }
    if (joint != PAN) return 0.0;
    double phase = 2.0 * M_PI * (frame - HEADPAN_EASE_FRAMES) / HEADPAN_PERIOD_FRAMES;
    return radians(HEADPAN_AMPLITUDE_DEG) * sin(phase);
}

// Fills the first region no one holds with the next 16 frames.
void HeadPan::SendNext()
{
    RCRegion* region = FreeRegion(region_, HEADPAN_VECTORS);
    if (region == 0) return;
    OCommandVectorData* vec = (OCommandVectorData*)region->Base();
    for (int j = 0; j < HEADPAN_JOINTS; j++) {
        OJointCommandValue2* value = (OJointCommandValue2*)vec->GetData(j)->value;
        for (int f = 0; f < ocommandMAX_FRAMES; f++) value[f].value = micro(Target(j, frame_ + f));
    }
    frame_ += ocommandMAX_FRAMES;
    subject[sbjMove]->SetData(region);
}

void HeadPan::Ready(const OReadyEvent& event)
{
    if (!event.IsAssert()) return;
    SendNext();
    subject[sbjMove]->NotifyObservers();
}
