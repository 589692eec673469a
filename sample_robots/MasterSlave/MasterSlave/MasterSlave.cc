#include <OPENR/OSyslog.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/OUnits.h>
#include <OPENR/core_macro.h>
#include "MasterSlave.h"
#include "FreeRegion.h"

// Masters first (left fore, left hind), then their slaves in the same order.
static const char* const LOCATORS[MASTERSLAVE_LEG_JOINTS] = {
    "PRM:/r2/c1-Joint2:j1", "PRM:/r2/c1/c2-Joint2:j2", "PRM:/r2/c1/c2/c3-Joint2:j3",
    "PRM:/r3/c1-Joint2:j1", "PRM:/r3/c1/c2-Joint2:j2", "PRM:/r3/c1/c2/c3-Joint2:j3",
    "PRM:/r4/c1-Joint2:j1", "PRM:/r4/c1/c2-Joint2:j2", "PRM:/r4/c1/c2/c3-Joint2:j3",
    "PRM:/r5/c1-Joint2:j1", "PRM:/r5/c1/c2-Joint2:j2", "PRM:/r5/c1/c2/c3-Joint2:j3"
};
static const double POSE_DEG[3] = {60.0, 45.0, 30.0};  // J1, J2, J3

MasterSlave::MasterSlave() : frame_(0), slaving_(false), have_master_(false)
{
    for (int v = 0; v < MASTERSLAVE_VECTORS; v++) region_[v] = 0;
    for (int j = 0; j < MASTERSLAVE_LEG_JOINTS; j++) sensor_index_[j] = -1;
    for (int j = 0; j < MASTERSLAVE_SLAVES; j++) master_[j] = 0;
}

OStatus MasterSlave::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    for (int j = 0; j < MASTERSLAVE_LEG_JOINTS; j++) {
        if (OPENR::OpenPrimitive(LOCATORS[j], &joint_[j]) != oSUCCESS) {
            OSYSLOG1((osyslogERROR, "MasterSlave: cannot open %s", LOCATORS[j]));
            return oFAIL;
        }
    }
    for (int v = 0; v < MASTERSLAVE_VECTORS; v++) {
        MemoryRegionID id;
        OCommandVectorData* vec;
        if (OPENR::NewCommandVectorData(MASTERSLAVE_LEG_JOINTS, &id, &vec) != oSUCCESS) {
            return oFAIL;
        }
        region_[v] = new RCRegion(vec->vectorInfo.memRegionID, vec->vectorInfo.offset, (void*)vec,
                                  vec->vectorInfo.totalSize);
    }
    return oSUCCESS;
}

OStatus MasterSlave::DoStart(const OSystemEvent& event)
{
    for (int j = 0; j < MASTERSLAVE_LEG_JOINTS; j++) {
        OJointValue current;
        OPENR::GetJointValue(joint_[j], &current);
        start_[j] = current.value / 1000000.0;
        OPENR::EnableJointGain(joint_[j]);
        OPENR::SetDefaultJointGain(joint_[j]);
    }
    SendNext();
    SendNext();
    subject[sbjMove]->NotifyObservers();
    ENABLE_ALL_SUBJECT;
    ASSERT_READY_TO_ALL_OBSERVER;
    return oSUCCESS;
}

OStatus MasterSlave::DoStop(const OSystemEvent& event)
{
    DISABLE_ALL_SUBJECT;
    DEASSERT_READY_TO_ALL_OBSERVER;
    OSYSPRINT(("MasterSlave: %d frames commanded\n", frame_));
    return oSUCCESS;
}

OStatus MasterSlave::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

// Fills the first free region with the next MASTERSLAVE_FRAMES frames: the
// pose (eased, then held) for all twelve joints, or, once slaving, the
// masters' angles for the six right-leg joints.
void MasterSlave::SendNext()
{
    RCRegion* region = FreeRegion(region_, MASTERSLAVE_VECTORS);
    if (region == 0) return;
    if (!slaving_ && frame_ >= MASTERSLAVE_HOLD_FRAMES && have_master_) {
        for (int j = 0; j < MASTERSLAVE_SLAVES; j++) OPENR::DisableJointGain(joint_[j]);
        slaving_ = true;
        OSYSPRINT(("MasterSlave: left legs limp after %d frames, right legs follow them\n",
                   frame_));
    }
    OCommandVectorData* vec = (OCommandVectorData*)region->Base();
    if (slaving_) {
        vec->SetNumData(MASTERSLAVE_SLAVES);
        for (int k = 0; k < MASTERSLAVE_SLAVES; k++) {
            vec->GetInfo(k)->Set(odataJOINT_COMMAND2, joint_[MASTERSLAVE_SLAVES + k],
                                 MASTERSLAVE_FRAMES);
            OJointCommandValue2* value = (OJointCommandValue2*)vec->GetData(k)->value;
            for (int f = 0; f < MASTERSLAVE_FRAMES; f++) value[f].value = master_[k];
        }
    } else {
        vec->SetNumData(MASTERSLAVE_LEG_JOINTS);
        for (int j = 0; j < MASTERSLAVE_LEG_JOINTS; j++) {
            vec->GetInfo(j)->Set(odataJOINT_COMMAND2, joint_[j], MASTERSLAVE_FRAMES);
            OJointCommandValue2* value = (OJointCommandValue2*)vec->GetData(j)->value;
            double pose = radians(POSE_DEG[j % 3]);
            for (int f = 0; f < MASTERSLAVE_FRAMES; f++) {
                int n = frame_ + f;
                double s = n < MASTERSLAVE_EASE_FRAMES ? (double)n / MASTERSLAVE_EASE_FRAMES : 1.0;
                value[f].value = micro(start_[j] + (pose - start_[j]) * s);
            }
        }
    }
    frame_ += MASTERSLAVE_FRAMES;
    subject[sbjMove]->SetData(region);
}

void MasterSlave::Ready(const OReadyEvent& event)
{
    if (!event.IsAssert()) return;
    SendNext();
    subject[sbjMove]->NotifyObservers();
}

// Keeps the masters' newest measured angles.
void MasterSlave::Notify(const ONotifyEvent& event)
{
    OSensorFrameVectorData* vec = (OSensorFrameVectorData*)event.Data(0);
    for (int j = 0; j < MASTERSLAVE_SLAVES; j++) {
        if (sensor_index_[j] < 0) {
            for (int k = 0; k < (int)vec->vectorInfo.numData; k++) {
                if (vec->GetInfo(k)->primitiveID == joint_[j]) sensor_index_[j] = k;
            }
        }
        if (sensor_index_[j] < 0) continue;
        OSensorFrameInfo* info = vec->GetInfo(sensor_index_[j]);
        OJointValue* frames = (OJointValue*)vec->GetData(sensor_index_[j])->frame;
        master_[j] = frames[info->numFrames - 1].value;
    }
    have_master_ = true;
    observer[event.ObsIndex()]->AssertReady();
}
