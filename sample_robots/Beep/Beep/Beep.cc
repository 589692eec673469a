#include <OPENR/OSyslog.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/core_macro.h>
#include <math.h>
#include "Beep.h"
#include "FreeRegion.h"

static const char* const SPEAKER_LOCATOR = "PRM:/r1/c1/c2/c3/s1-Speaker:S1";

Beep::Beep() : speaker_(oprimitiveID_UNDEF), started_(false), filled_(0), sample_(0)
{
    for (int i = 0; i < BEEP_REGIONS; i++) region_[i] = 0;
}

OStatus Beep::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;

    OStatus result = OPENR::OpenPrimitive(SPEAKER_LOCATOR, &speaker_);
    if (result != oSUCCESS) {
        OSYSLOG1((osyslogERROR, "Beep: OpenPrimitive(%s) failed %d", SPEAKER_LOCATOR, result));
        return oFAIL;
    }
    for (int i = 0; i < BEEP_REGIONS; i++) {
        MemoryRegionID id;
        OSoundVectorData* vec;
        result = OPENR::NewSoundVectorData(1, BEEP_UNIT, &id, &vec);
        if (result != oSUCCESS) {
            OSYSLOG1((osyslogERROR, "Beep: NewSoundVectorData failed %d", result));
            return oFAIL;
        }
        vec->SetNumData(1);
        OSoundInfo* info = vec->GetInfo(0);
        info->Set(odataSOUND, speaker_, BEEP_UNIT);
        info->format = osoundformatPCM;
        info->channel = osoundchannelMONO;
        info->samplingRate = BEEP_RATE;
        info->bitsPerSample = 8;
        region_[i] = new RCRegion(vec->vectorInfo.memRegionID, vec->vectorInfo.offset,
                                  (void*)vec, vec->vectorInfo.totalSize);
    }
    return oSUCCESS;
}

// Both regions go at once: one sounds while the other waits.
OStatus Beep::DoStart(const OSystemEvent& event)
{
    for (int i = 0; i < BEEP_REGIONS; i++) {
        if (Fill(region_[i])) subject[sbjSpeaker]->SetData(region_[i]);
    }
    subject[sbjSpeaker]->NotifyObservers();
    ENABLE_ALL_SUBJECT;
    ASSERT_READY_TO_ALL_OBSERVER;
    started_ = true;
    OSYSPRINT(("Beep: started\n"));
    return oSUCCESS;
}

OStatus Beep::DoStop(const OSystemEvent& event)
{
    DISABLE_ALL_SUBJECT;
    DEASSERT_READY_TO_ALL_OBSERVER;
    OSYSPRINT(("Beep: %d vectors of tone sent\n", filled_));
    return oSUCCESS;
}

OStatus Beep::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

bool Beep::Fill(RCRegion* region)
{
    if (filled_ >= BEEP_VECTORS) return false;
    OSoundVectorData* vec = (OSoundVectorData*)region->Base();
    // The speaker takes signed 8-bit samples.
    signed char* data = (signed char*)vec->GetData(0);
    for (int i = 0; i < BEEP_UNIT; i++, sample_++) {
        double phase = 2.0 * M_PI * BEEP_HZ * (double)sample_ / BEEP_RATE;
        // Half a sample's phase off zero, so no sample sits on a crossing.
        data[i] = (signed char)lrint(BEEP_AMPLITUDE * sin(phase + M_PI * BEEP_HZ / BEEP_RATE));
    }
    filled_++;
    return true;
}

// A region is free again once the speaker has played it and handed it back.
void Beep::Ready(const OReadyEvent& event)
{
    if (!event.IsAssert()) return;
    if (!started_) {
        OSYSPRINT(("Beep: the speaker is ready before DoStart\n"));
        return;
    }
    RCRegion* region = FreeRegion(region_, BEEP_REGIONS);
    if (region == 0 || !Fill(region)) return;
    subject[sbjSpeaker]->SetData(region);
    subject[sbjSpeaker]->NotifyObservers();
    if (filled_ == BEEP_VECTORS) OSYSPRINT(("Beep: the last vector of the tone sent\n"));
}
