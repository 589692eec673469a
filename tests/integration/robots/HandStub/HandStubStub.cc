// The stub, written by hand: four lifecycle entries and the table.
#include <MCOOP.h>
#include <ObjectEntryTable.h>
#include <apsys.h>
#include <OPENR/OPENRMessages.h>
#include "HandStub.h"

HandStub Self;

extern "C" void StartHook(OReasonMessage* m)
{
    Self.Start(OSystemEvent(m->reason, m->param, m->paramSize));
    Return();
}

extern "C" void StopHook(OReasonMessage* m)
{
    Self.Stop(OSystemEvent(m->reason, m->param, m->paramSize));
    Return();
}

extern "C" void OtherHook(OReasonMessage* m)
{
    Return();
}

GEN_ENTRY(StartEntryPoint, StartHook);
GEN_ENTRY(StopEntryPoint, StopHook);
GEN_ENTRY(OtherEntryPoint, OtherHook);
GEN_ENTRY(PrologueEntryPoint, Prologue);

ObjectEntry ObjectEntryTable[] = {
    {oentryINIT, (Entry)OtherEntryPoint},
    {oentrySTART, (Entry)StartEntryPoint},
    {oentrySTOP, (Entry)StopEntryPoint},
    {oentryDESTROY, (Entry)OtherEntryPoint},
#ifdef AIBO_TEST_BAD_ENTRY
    {4, (Entry)0x1234},
#endif
    {UNDEF, (Entry)ENTRY_UNDEF}
};
