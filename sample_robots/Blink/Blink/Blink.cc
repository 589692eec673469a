#include <OPENR/OSyslog.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/core_macro.h>
#include "Blink.h"
#include "FreeRegion.h"

static const char* const LOCATORS[BLINK_ELEMENTS] = {
    "PRM:/r1/c1/c2/c3/l1-LED2:l1", "PRM:/r1/c1/c2/c3/l2-LED2:l2", "PRM:/r1/c1/c2/c3/l3-LED2:l3",
    "PRM:/r1/c1/c2/c3/l4-LED2:l4", "PRM:/r1/c1/c2/c3/l5-LED2:l5", "PRM:/r1/c1/c2/c3/l6-LED2:l6",
    "PRM:/r1/c1/c2/c3/e1-Joint3:j5", "PRM:/r1/c1/c2/c3/e2-Joint3:j6"
};

Blink::Blink()
{
    for (int i = 0; i < BLINK_VECTORS; i++) region_[i] = 0;
}

OStatus Blink::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;

    for (int i = 0; i < BLINK_ELEMENTS; i++) {
        OStatus result = OPENR::OpenPrimitive(LOCATORS[i], &primitive_[i]);
        if (result != oSUCCESS) {
            OSYSLOG1((osyslogERROR, "Blink: OpenPrimitive(%s) failed %d", LOCATORS[i], result));
        }
    }
    for (int v = 0; v < BLINK_VECTORS; v++) {
        MemoryRegionID id;
        OCommandVectorData* vec;
        OStatus result = OPENR::NewCommandVectorData(BLINK_ELEMENTS, &id, &vec);
        if (result != oSUCCESS) {
            OSYSLOG1((osyslogERROR, "Blink: NewCommandVectorData failed %d", result));
            return oFAIL;
        }
        Fill(vec, v == 0);
        region_[v] = new RCRegion(vec->vectorInfo.memRegionID, vec->vectorInfo.offset, (void*)vec,
                                  vec->vectorInfo.totalSize);
    }
    return oSUCCESS;
}

// Both vectors go at once: one plays while the other waits.
OStatus Blink::DoStart(const OSystemEvent& event)
{
    for (int v = 0; v < BLINK_VECTORS; v++) subject[sbjFace]->SetData(region_[v]);
    subject[sbjFace]->NotifyObservers();
    ENABLE_ALL_SUBJECT;
    ASSERT_READY_TO_ALL_OBSERVER;
    OSYSPRINT(("Blink: started\n"));
    return oSUCCESS;
}

OStatus Blink::DoStop(const OSystemEvent& event)
{
    DISABLE_ALL_SUBJECT;
    DEASSERT_READY_TO_ALL_OBSERVER;
    return oSUCCESS;
}

OStatus Blink::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

void Blink::Fill(OCommandVectorData* vec, bool even_on)
{
    vec->SetNumData(BLINK_ELEMENTS);
    for (int i = 0; i < BLINK_LEDS; i++) {
        vec->GetInfo(i)->Set(odataLED_COMMAND2, primitive_[i], 1);
        OLEDCommandValue2* led = (OLEDCommandValue2*)vec->GetData(i)->value;
        led[0].led = ((i % 2 == 0) == even_on) ? oledON : oledOFF;
        led[0].period = BLINK_PERIOD;
    }
    for (int i = BLINK_LEDS; i < BLINK_ELEMENTS; i++) {
        vec->GetInfo(i)->Set(odataJOINT_COMMAND3, primitive_[i], 1);
        OJointCommandValue3* ear = (OJointCommandValue3*)vec->GetData(i)->value;
        ear[0].value = even_on ? ojoint3_STATE1 : ojoint3_STATE0;
    }
}

// A vector is free again once the effector has played it and handed it back.
void Blink::Ready(const OReadyEvent& event)
{
    if (!event.IsAssert()) return;
    RCRegion* region = FreeRegion(region_, BLINK_VECTORS);
    if (region == 0) return;
    subject[sbjFace]->SetData(region);
    subject[sbjFace]->NotifyObservers();
}
