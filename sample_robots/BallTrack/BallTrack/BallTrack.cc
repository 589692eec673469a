#include <math.h>
#include <stdio.h>
#include <OPENR/OSyslog.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/OUnits.h>
#include <OPENR/core_macro.h>
#include "BallTrack.h"
#include "ColourTable.h"
#include "FreeRegion.h"

static const char* const LOCATORS[BALLTRACK_JOINTS] = {
    "PRM:/r1/c1-Joint2:j1", "PRM:/r1/c1/c2-Joint2:j2"
};
static const char* const CAMERA_LOCATOR = "PRM:/r1/c1/c2/c3/i1-FbkImageSensor:F1";
static const int TILT = 0;
static const int PAN = 1;
static const double TILT_MIN = -80.0, TILT_MAX = 0.0, PAN_LIMIT = 88.0;

BallTrack::BallTrack() : camera_(oprimitiveID_UNDEF), images_(0), lastSeen_(0), seen_(false)
{
    for (int v = 0; v < BALLTRACK_VECTORS; v++) region_[v] = 0;
    for (int j = 0; j < BALLTRACK_JOINTS; j++) target_[j] = commanded_[j] = 0.0;
}

OStatus BallTrack::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    for (int j = 0; j < BALLTRACK_JOINTS; j++) {
        if (OPENR::OpenPrimitive(LOCATORS[j], &joint_[j]) != oSUCCESS) {
            OSYSLOG1((osyslogERROR, "BallTrack: cannot open %s", LOCATORS[j]));
            return oFAIL;
        }
    }
    if (OPENR::OpenPrimitive(CAMERA_LOCATOR, &camera_) != oSUCCESS) {
        OSYSLOG1((osyslogERROR, "BallTrack: cannot open %s", CAMERA_LOCATOR));
        return oFAIL;
    }
    for (int v = 0; v < BALLTRACK_VECTORS; v++) {
        MemoryRegionID id;
        OCommandVectorData* vec;
        if (OPENR::NewCommandVectorData(BALLTRACK_JOINTS, &id, &vec) != oSUCCESS) return oFAIL;
        vec->SetNumData(BALLTRACK_JOINTS);
        for (int j = 0; j < BALLTRACK_JOINTS; j++) {
            vec->GetInfo(j)->Set(odataJOINT_COMMAND2, joint_[j], BALLTRACK_FRAMES);
        }
        region_[v] = new RCRegion(vec->vectorInfo.memRegionID, vec->vectorInfo.offset, (void*)vec,
                                  vec->vectorInfo.totalSize);
    }
    // The ball's table (BALL.CDT, ColourTable.h's format) into channel 0.
    if (!LoadColourTable("BallTrack", "BALL_COLOUR", camera_, 1)) return oFAIL;
    return oSUCCESS;
}

OStatus BallTrack::DoStart(const OSystemEvent& event)
{
    for (int j = 0; j < BALLTRACK_JOINTS; j++) {
        OJointValue current;
        OPENR::GetJointValue(joint_[j], &current);
        commanded_[j] = target_[j] = degrees(current.value / 1000000.0);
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

OStatus BallTrack::DoStop(const OSystemEvent& event)
{
    DISABLE_ALL_SUBJECT;
    DEASSERT_READY_TO_ALL_OBSERVER;
    OSYSPRINT(("BallTrack: %d images, head at pan %.1f tilt %.1f degrees\n", images_,
               commanded_[PAN], commanded_[TILT]));
    return oSUCCESS;
}

OStatus BallTrack::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

// Layer C: one byte per pixel, bit 0 set where channel 0 (the ball) matched;
// its last row is the tag, not image.
void BallTrack::Notify(const ONotifyEvent& event)
{
    OFbkImageVectorData* fbk = (OFbkImageVectorData*)event.Data(0);
    OFbkImageInfo* info = fbk->GetInfo(ofbkimageLAYER_C);
    OFbkImage cdt(info, fbk->GetData(ofbkimageLAYER_C), ofbkimageBAND_CDT);
    images_++;
    int count = 0;
    double sx = 0.0, sy = 0.0;
    for (int y = 0; y < cdt.Height() - 1; y++) {
        for (int x = 0; x < cdt.Width(); x++) {
            if (cdt.Pixel(x, y) & ocdtCHANNEL0) {
                count++;
                sx += x;
                sy += y;
            }
        }
    }
    if (count >= BALLTRACK_MIN_PIXELS) {
        // The ball's angle from the optical axis, by the pinhole model.
        double cx = (cdt.Width() - 1) / 2.0, cy = (cdt.Height() - 1) / 2.0;
        double fx = (cdt.Width() / 2.0) / tan(radians(BALLTRACK_FOV_H_DEG / 2.0));
        double fy = (cdt.Height() / 2.0) / tan(radians(BALLTRACK_FOV_V_DEG / 2.0));
        double right = degrees(atan((sx / count - cx) / fx));
        double down = degrees(atan((sy / count - cy) / fy));
        // From where the head was when the image was taken, not from where
        // it has been told to go: the commands run ahead of the joints.
        OJointValue pan, tilt;
        OPENR::GetJointValue(joint_[PAN], &pan);
        OPENR::GetJointValue(joint_[TILT], &tilt);
        target_[PAN] = degrees(pan.value / 1000000.0) - BALLTRACK_GAIN * right;
        target_[TILT] = degrees(tilt.value / 1000000.0) - BALLTRACK_GAIN * down;
        if (!seen_) OSYSPRINT(("BallTrack: ball found (%d pixels)\n", count));
        seen_ = true;
        lastSeen_ = images_;
    } else if (images_ - lastSeen_ > 25) {
        // Lost for a second: sweep the pan range slowly, tilt a little down.
        if (seen_) OSYSPRINT(("BallTrack: ball lost\n"));
        seen_ = false;
        target_[PAN] = PAN_LIMIT * sin(images_ * 0.02);
        target_[TILT] = -20.0;
    }
    if (target_[TILT] < TILT_MIN) target_[TILT] = TILT_MIN;
    if (target_[TILT] > TILT_MAX) target_[TILT] = TILT_MAX;
    if (target_[PAN] < -PAN_LIMIT) target_[PAN] = -PAN_LIMIT;
    if (target_[PAN] > PAN_LIMIT) target_[PAN] = PAN_LIMIT;
    observer[event.ObsIndex()]->AssertReady();
}

// The next 32 ms towards the target, no faster than the head can follow.
void BallTrack::SendNext()
{
    RCRegion* region = FreeRegion(region_, BALLTRACK_VECTORS);
    if (region == 0) return;
    OCommandVectorData* vec = (OCommandVectorData*)region->Base();
    for (int j = 0; j < BALLTRACK_JOINTS; j++) {
        OJointCommandValue2* value = (OJointCommandValue2*)vec->GetData(j)->value;
        for (int f = 0; f < BALLTRACK_FRAMES; f++) {
            double step = target_[j] - commanded_[j];
            if (step > BALLTRACK_MAX_SPEED_DEG) step = BALLTRACK_MAX_SPEED_DEG;
            if (step < -BALLTRACK_MAX_SPEED_DEG) step = -BALLTRACK_MAX_SPEED_DEG;
            commanded_[j] += step;
            value[f].value = oradians(commanded_[j]);
        }
    }
    subject[sbjMove]->SetData(region);
}

void BallTrack::Ready(const OReadyEvent& event)
{
    if (!event.IsAssert()) return;
    SendNext();
    subject[sbjMove]->NotifyObservers();
}
