#include <OPENR/OSyslog.h>
#include <OPENR/core_macro.h>
#include "SlowEye.h"
#include "Burn.h"

SlowEye::SlowEye() : images_(0), missed_(0), lastFrame_(0), minStep_(0), maxStep_(0), result_(0)
{
}

OStatus SlowEye::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    return oSUCCESS;
}

OStatus SlowEye::DoStart(const OSystemEvent& event)
{
    ENABLE_ALL_SUBJECT;
    ASSERT_READY_TO_ALL_OBSERVER;
    return oSUCCESS;
}

OStatus SlowEye::DoStop(const OSystemEvent& event)
{
    DISABLE_ALL_SUBJECT;
    DEASSERT_READY_TO_ALL_OBSERVER;
    OSYSPRINT(("SlowEye: %d images, %d missed, frame steps %lu to %lu\n", images_, missed_,
               (unsigned long)minStep_, (unsigned long)maxStep_));
    return oSUCCESS;
}

OStatus SlowEye::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

void SlowEye::Notify(const ONotifyEvent& event)
{
    OFbkImageVectorData* fbk = (OFbkImageVectorData*)event.Data(0);
    longword frame = fbk->GetInfo(ofbkimageLAYER_C)->frameNumber;
    images_++;
    if (lastFrame_ != 0) {
        longword step = frame - lastFrame_;
        int missed = (int)(step / SLOWEYE_FRAMES_PER_IMAGE) - 1;
        if (minStep_ == 0 || step < minStep_) minStep_ = step;
        if (step > maxStep_) maxStep_ = step;
        if (missed > 0) {
            missed_ += missed;
            OSYSPRINT(("SlowEye: image at frame %lu, step %lu: %d image(s) missed\n",
                       (unsigned long)frame, (unsigned long)step, missed));
        } else {
            OSYSPRINT(("SlowEye: image at frame %lu, step %lu\n", (unsigned long)frame,
                       (unsigned long)step));
        }
    }
    lastFrame_ = frame;
    result_ += Burn(SLOWEYE_PASSES);
    observer[event.ObsIndex()]->AssertReady();
}
