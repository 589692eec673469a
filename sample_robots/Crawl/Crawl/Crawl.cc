#include <math.h>
#include <OPENR/OSyslog.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/OUnits.h>
#include <OPENR/core_macro.h>
#include "Crawl.h"

// Legs in the order r2 (left fore), r3 (left hind), r4 (right fore), r5 (right hind).
static const char* const LOCATORS[CRAWL_JOINTS] = {
    "PRM:/r2/c1-Joint2:j1", "PRM:/r2/c1/c2-Joint2:j2", "PRM:/r2/c1/c2/c3-Joint2:j3",
    "PRM:/r3/c1-Joint2:j1", "PRM:/r3/c1/c2-Joint2:j2", "PRM:/r3/c1/c2/c3-Joint2:j3",
    "PRM:/r4/c1-Joint2:j1", "PRM:/r4/c1/c2-Joint2:j2", "PRM:/r4/c1/c2/c3-Joint2:j3",
    "PRM:/r5/c1-Joint2:j1", "PRM:/r5/c1/c2-Joint2:j2", "PRM:/r5/c1/c2/c3-Joint2:j3"
};
static const int LF = 0, LH = 1, RF = 2, RH = 3;
static const int ORDER[CRAWL_LEGS] = {LH, LF, RH, RF};
// Where each leg stands, in steps, before the first beat of a cycle.
static const double START_PHASE[CRAWL_LEGS] = {-1.0, -2.0, 1.0, 0.0};

static bool IsFore(int leg) { return leg == LF || leg == RF; }

Crawl::Crawl() : frame_(0)
{
    for (int v = 0; v < CRAWL_VECTORS; v++) region_[v] = 0;
}

OStatus Crawl::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    for (int j = 0; j < CRAWL_JOINTS; j++) {
        if (OPENR::OpenPrimitive(LOCATORS[j], &joint_[j]) != oSUCCESS) return oFAIL;
    }
    for (int v = 0; v < CRAWL_VECTORS; v++) {
        MemoryRegionID id;
        OCommandVectorData* vec;
        if (OPENR::NewCommandVectorData(CRAWL_JOINTS, &id, &vec) != oSUCCESS) return oFAIL;
        vec->SetNumData(CRAWL_JOINTS);
        for (int j = 0; j < CRAWL_JOINTS; j++) {
            vec->GetInfo(j)->Set(odataJOINT_COMMAND2, joint_[j], ocommandMAX_FRAMES);
        }
        region_[v] = new RCRegion(vec->vectorInfo.memRegionID, vec->vectorInfo.offset, (void*)vec,
                                  vec->vectorInfo.totalSize);
    }
    return oSUCCESS;
}

OStatus Crawl::DoStart(const OSystemEvent& event)
{
    for (int j = 0; j < CRAWL_JOINTS; j++) OPENR::EnableJointGain(joint_[j]);
    OPENR::SetDefaultJointGain(oprimitiveID_UNDEF);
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
    OSYSPRINT(("Crawl: %d frames\n", frame_));
    return oSUCCESS;
}

OStatus Crawl::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

// Key pose number key of the walk (radians, J1 J2 J3 per leg): within a
// beat, 0 lift, 1 halfway in the air, 2 swung forward, 3 down, then the push.
void Crawl::KeyPose(int key, double* joints) const
{
    double phase[CRAWL_LEGS];
    for (int leg = 0; leg < CRAWL_LEGS; leg++) phase[leg] = START_PHASE[leg];
    int beats = key / CRAWL_KEYS_PER_BEAT;
    int within = key % CRAWL_KEYS_PER_BEAT;
    // Every beat before this one: its leg swung by 4 steps, all pushed back 1.
    for (int b = 0; b < beats; b++) {
        phase[ORDER[b % CRAWL_LEGS]] += 4.0;
        for (int leg = 0; leg < CRAWL_LEGS; leg++) phase[leg] -= 1.0;
    }
    int swinging = ORDER[beats % CRAWL_LEGS];
    int lifted = -1;
    if (within <= 2) lifted = swinging;
    if (within == 1) phase[swinging] += 2.0;
    if (within >= 2) phase[swinging] += 4.0;
    if (within > 3) {
        double pushed = (double)(within - 3) / CRAWL_PUSH_KEYS;
        for (int leg = 0; leg < CRAWL_LEGS; leg++) phase[leg] -= pushed;
    }
    for (int leg = 0; leg < CRAWL_LEGS; leg++) {
        double forward = radians(phase[leg] * CRAWL_STEP_DEG);
        joints[leg * 3 + 0] = IsFore(leg) ? forward : -forward;
        joints[leg * 3 + 1] = 0.0;
        joints[leg * 3 + 2] = leg == lifted ? radians(CRAWL_LIFT_DEG) : 0.0;
    }
}

// The joints at a frame: a straight line from one key pose to the next.
void Crawl::Targets(int frame, double* joints) const
{
    double from[CRAWL_JOINTS], to[CRAWL_JOINTS];
    if (frame < CRAWL_START_FRAMES) {
        KeyPose(0, to);
        double t = (double)frame / CRAWL_START_FRAMES;
        for (int j = 0; j < CRAWL_JOINTS; j++) joints[j] = to[j] * t;
        return;
    }
    int f = frame - CRAWL_START_FRAMES;
    int key = f / CRAWL_KEY_FRAMES;
    KeyPose(key, from);
    KeyPose(key + 1, to);
    double t = (double)(f % CRAWL_KEY_FRAMES) / CRAWL_KEY_FRAMES;
    for (int j = 0; j < CRAWL_JOINTS; j++) joints[j] = from[j] + (to[j] - from[j]) * t;
}

void Crawl::SendNext()
{
    RCRegion* region = 0;
    for (int v = 0; v < CRAWL_VECTORS; v++) {
        if (region_[v]->NumberOfReference() == 1) {
            region = region_[v];
            break;
        }
    }
    if (region == 0) return;
    OCommandVectorData* vec = (OCommandVectorData*)region->Base();
    for (int f = 0; f < ocommandMAX_FRAMES; f++) {
        double joints[CRAWL_JOINTS];
        Targets(frame_ + f, joints);
        for (int j = 0; j < CRAWL_JOINTS; j++) {
            OJointCommandValue2* value = (OJointCommandValue2*)vec->GetData(j)->value;
            value[f].value = micro(joints[j]);
        }
    }
    frame_ += ocommandMAX_FRAMES;
    subject[sbjMove]->SetData(region);
}

void Crawl::Ready(const OReadyEvent& event)
{
    if (!event.IsAssert()) return;
    SendNext();
    subject[sbjMove]->NotifyObservers();
}
