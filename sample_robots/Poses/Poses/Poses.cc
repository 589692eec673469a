#include <math.h>
#include <OPENR/OSyslog.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/OUnits.h>
#include <OPENR/core_macro.h>
#include "Poses.h"
#include "FreeRegion.h"

// Legs in the order r2 (left fore), r3 (left hind), r4 (right fore), r5 (right hind).
static const char* const LOCATORS[POSES_JOINTS] = {
    "PRM:/r2/c1-Joint2:j1", "PRM:/r2/c1/c2-Joint2:j2", "PRM:/r2/c1/c2/c3-Joint2:j3",
    "PRM:/r3/c1-Joint2:j1", "PRM:/r3/c1/c2-Joint2:j2", "PRM:/r3/c1/c2/c3-Joint2:j3",
    "PRM:/r4/c1-Joint2:j1", "PRM:/r4/c1/c2-Joint2:j2", "PRM:/r4/c1/c2/c3-Joint2:j3",
    "PRM:/r5/c1-Joint2:j1", "PRM:/r5/c1/c2-Joint2:j2", "PRM:/r5/c1/c2/c3-Joint2:j3"
};
// The head is held where it is (level) with its gains on, so it does not
// droop while the legs change pose.
static const char* const HEAD[3] = {
    "PRM:/r1/c1-Joint2:j1", "PRM:/r1/c1/c2-Joint2:j2", "PRM:/r1/c1/c2/c3-Joint2:j3"
};

Poses::Poses() : frame_(0)
{
    for (int v = 0; v < POSES_VECTORS; v++) region_[v] = 0;
}

OStatus Poses::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    for (int j = 0; j < POSES_JOINTS; j++) {
        if (OPENR::OpenPrimitive(LOCATORS[j], &joint_[j]) != oSUCCESS) return oFAIL;
    }
    for (int h = 0; h < 3; h++) {
        if (OPENR::OpenPrimitive(HEAD[h], &head_[h]) != oSUCCESS) return oFAIL;
    }
    for (int v = 0; v < POSES_VECTORS; v++) {
        MemoryRegionID id;
        OCommandVectorData* vec;
        if (OPENR::NewCommandVectorData(POSES_JOINTS, &id, &vec) != oSUCCESS) return oFAIL;
        vec->SetNumData(POSES_JOINTS);
        for (int j = 0; j < POSES_JOINTS; j++) {
            vec->GetInfo(j)->Set(odataJOINT_COMMAND2, joint_[j], ocommandMAX_FRAMES);
        }
        region_[v] = new RCRegion(vec->vectorInfo.memRegionID, vec->vectorInfo.offset, (void*)vec,
                                  vec->vectorInfo.totalSize);
    }
    return oSUCCESS;
}

OStatus Poses::DoStart(const OSystemEvent& event)
{
    for (int j = 0; j < POSES_JOINTS; j++) OPENR::EnableJointGain(joint_[j]);
    for (int h = 0; h < 3; h++) OPENR::EnableJointGain(head_[h]);
    OPENR::SetDefaultJointGain(oprimitiveID_UNDEF);
    SendNext();
    SendNext();
    subject[sbjMove]->NotifyObservers();
    ENABLE_ALL_SUBJECT;
    ASSERT_READY_TO_ALL_OBSERVER;
    return oSUCCESS;
}

OStatus Poses::DoStop(const OSystemEvent& event)
{
    DISABLE_ALL_SUBJECT;
    DEASSERT_READY_TO_ALL_OBSERVER;
    OSYSPRINT(("Poses: %d frames\n", frame_));
    return oSUCCESS;
}

OStatus Poses::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

void Poses::SendNext()
{
    RCRegion* region = FreeRegion(region_, POSES_VECTORS);
    if (region == 0) return;
    OCommandVectorData* vec = (OCommandVectorData*)region->Base();
    for (int f = 0; f < ocommandMAX_FRAMES; f++) {
        double joints[POSES_JOINTS];
        PosesTargets(frame_ + f, joints);
        for (int j = 0; j < POSES_JOINTS; j++) {
            OJointCommandValue2* value = (OJointCommandValue2*)vec->GetData(j)->value;
            value[f].value = micro(joints[j]);
        }
    }
    frame_ += ocommandMAX_FRAMES;
    subject[sbjMove]->SetData(region);
}

void Poses::Ready(const OReadyEvent& event)
{
    if (!event.IsAssert()) return;
    SendNext();
    subject[sbjMove]->NotifyObservers();
}
