#include <OPENR/OSyslog.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/core_macro.h>
#include <MCOOP.h>
#include "MicListen.h"

OStatus MicListen::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    return oSUCCESS;
}

OStatus MicListen::DoStart(const OSystemEvent& event)
{
    ENABLE_ALL_SUBJECT;
    ASSERT_READY_TO_ALL_OBSERVER;
    return oSUCCESS;
}

OStatus MicListen::DoStop(const OSystemEvent& event)
{
    DISABLE_ALL_SUBJECT;
    DEASSERT_READY_TO_ALL_OBSERVER;
    OSYSPRINT(("MicListen: %d vectors heard\n", heard_));
    return oSUCCESS;
}

OStatus MicListen::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

void MicListen::Notify(const ONotifyEvent& event)
{
    OSoundVectorData* vec = (OSoundVectorData*)event.Data(0);
    OSoundInfo* info = vec->GetInfo(0);
    OSoundSampleStereo16* s = (OSoundSampleStereo16*)vec->GetData(0);
    int n = (int)(info->dataSize / sizeof(OSoundSampleStereo16));
    if (heard_ < MICLISTEN_PRINTED) {
        SystemTime now;
        GetSystemTime(&now);
        OSYSPRINT(("MicListen: vector at %u.%06u s frame %u: %u bytes, %u Hz %u-bit %u ch, "
                   "first %d %d last %d %d\n",
                   now.seconds, now.useconds, (unsigned)info->frameNumber,
                   (unsigned)info->dataSize, (unsigned)info->samplingRate,
                   (unsigned)info->bitsPerSample, (unsigned)info->channel, s[0].L, s[0].R,
                   s[n - 1].L, s[n - 1].R));
    }
    heard_++;
    observer[event.ObsIndex()]->AssertReady();
}
