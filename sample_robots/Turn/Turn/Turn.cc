#include <math.h>
#include <OPENR/OSyslog.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/OUnits.h>
#include <OPENR/core_macro.h>
#include "Turn.h"

// Legs in the order r2 (left fore), r3 (left hind), r4 (right fore), r5 (right hind).
static const char* const LOCATORS[TURN_JOINTS] = {
    "PRM:/r2/c1-Joint2:j1", "PRM:/r2/c1/c2-Joint2:j2", "PRM:/r2/c1/c2/c3-Joint2:j3",
    "PRM:/r3/c1-Joint2:j1", "PRM:/r3/c1/c2-Joint2:j2", "PRM:/r3/c1/c2/c3-Joint2:j3",
    "PRM:/r4/c1-Joint2:j1", "PRM:/r4/c1/c2-Joint2:j2", "PRM:/r4/c1/c2/c3-Joint2:j3",
    "PRM:/r5/c1-Joint2:j1", "PRM:/r5/c1/c2-Joint2:j2", "PRM:/r5/c1/c2/c3-Joint2:j3"
};
Turn::Turn() : frame_(0)
{
    for (int v = 0; v < TURN_VECTORS; v++) region_[v] = 0;
}

OStatus Turn::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    for (int j = 0; j < TURN_JOINTS; j++) {
        if (OPENR::OpenPrimitive(LOCATORS[j], &joint_[j]) != oSUCCESS) return oFAIL;
    }
    for (int v = 0; v < TURN_VECTORS; v++) {
        MemoryRegionID id;
        OCommandVectorData* vec;
        if (OPENR::NewCommandVectorData(TURN_JOINTS, &id, &vec) != oSUCCESS) return oFAIL;
        vec->SetNumData(TURN_JOINTS);
        for (int j = 0; j < TURN_JOINTS; j++) {
            vec->GetInfo(j)->Set(odataJOINT_COMMAND2, joint_[j], ocommandMAX_FRAMES);
        }
        region_[v] = new RCRegion(vec->vectorInfo.memRegionID, vec->vectorInfo.offset, (void*)vec,
                                  vec->vectorInfo.totalSize);
    }
    return oSUCCESS;
}

OStatus Turn::DoStart(const OSystemEvent& event)
{
    for (int j = 0; j < TURN_JOINTS; j++) OPENR::EnableJointGain(joint_[j]);
    OPENR::SetDefaultJointGain(oprimitiveID_UNDEF);
    SendNext();
    SendNext();
    subject[sbjMove]->NotifyObservers();
    ENABLE_ALL_SUBJECT;
    ASSERT_READY_TO_ALL_OBSERVER;
    return oSUCCESS;
}

OStatus Turn::DoStop(const OSystemEvent& event)
{
    DISABLE_ALL_SUBJECT;
    DEASSERT_READY_TO_ALL_OBSERVER;
    OSYSPRINT(("Turn: %d frames\n", frame_));
    return oSUCCESS;
}

OStatus Turn::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

void Turn::SendNext()
{
    RCRegion* region = 0;
    for (int v = 0; v < TURN_VECTORS; v++) {
        if (region_[v]->NumberOfReference() == 1) {
            region = region_[v];
            break;
        }
    }
    if (region == 0) return;
    OCommandVectorData* vec = (OCommandVectorData*)region->Base();
    for (int f = 0; f < ocommandMAX_FRAMES; f++) {
        double joints[TURN_JOINTS];
        GaitTargets(TURN_GAIT, frame_ + f, joints);
        for (int j = 0; j < TURN_JOINTS; j++) {
            OJointCommandValue2* value = (OJointCommandValue2*)vec->GetData(j)->value;
            value[f].value = micro(joints[j]);
        }
    }
    frame_ += ocommandMAX_FRAMES;
    subject[sbjMove]->SetData(region);
}

void Turn::Ready(const OReadyEvent& event)
{
    if (!event.IsAssert()) return;
    SendNext();
    subject[sbjMove]->NotifyObservers();
}
