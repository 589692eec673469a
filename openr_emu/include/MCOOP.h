// MCOOP.h: the mCOOP metaspace API of Aperios, as robot objects call it.
//
// The emulator implements message passing (Send, Call, Reply), the end of a
// message (Return, Exit), virtual time (GetSystemTime, SetTimeEvent,
// CancelEvent, Wait), regions and WhoAmI. Every other call logs one line and
// returns sNOTSUPPORTED.
//
// One difference from Aperios: Return() and Exit() do not leave the entry; the
// entry ends when the function returns. Sony's stubs call them last, so stub
// code behaves the same.
#ifndef _MCOOP_h_DEFINED
#define _MCOOP_h_DEFINED

#include <Types.h>
#include <SystemError.h>
#include <SystemResource.h>
#include <OID.h>
#include <TID.h>
#include <SystemTime.h>
#include <TimeEventInfo.h>
#include <EventID.h>
#include "MCOOPError.h"
#include "MCOOPTypes.h"

#ifdef __cplusplus
extern "C" {
#define MCOOP_DEFAULT(x) = x
#else
#define MCOOP_DEFAULT(x)
#endif

sError Send(OID dest, Selector meth, void* msg, size_t sizeOfMsg);
sError SendWithRBox(OID dest, Selector meth, void* msg, size_t sizeOfMsg, RID* rBoxID);
sError Receive(RID rBoxID, void* msg MCOOP_DEFAULT(0), size_t sizeOfMsg MCOOP_DEFAULT(0),
               size_t* sizeOfReceivedMsg MCOOP_DEFAULT(NULL),
               RelativeTime* timeout MCOOP_DEFAULT(NULL));
sError Call(OID dest, Selector meth, void* msg, size_t sizeOfMsg,
            void* replyMsg MCOOP_DEFAULT(0), size_t sizeOfReplyMsg MCOOP_DEFAULT(0));
sError Reply(void* msg MCOOP_DEFAULT(0), size_t sizeOfMsg MCOOP_DEFAULT(0));
sError Delegate(OID dest, Selector meth, void* msg, size_t sizeOfMsg);
sError CleanRBox(RID rBoxID);
void Return(void* msg MCOOP_DEFAULT(0), size_t sizeOfMsg MCOOP_DEFAULT(0));
void Exit();
void ExitFromPrologue();
sError GetSystemTime(SystemTime* sysTime);
sError SetReplyEvent(RID rBoxID, OID dest, Selector meth, void* msg, size_t sizeOfMsg,
                     EventID* eventID);
sError SetTimeEvent(TimeEventInfo* info, OID dest, Selector meth, void* msg, size_t sizeOfMsg,
                    EventID* eventID);
sError CancelEvent(EventID eventID);
sError SetResourceValue(sResource res, slongword value);
sError GetResourceValue(sResource res, slongword* cur, slongword* max MCOOP_DEFAULT(NULL),
                        slongword* min MCOOP_DEFAULT(NULL));
sError NewRegion(size_t size, void** pBaseAddress);
sError DeleteRegion(void* pBaseAddress);
sError New(OID cls, OID* instance);
sError Delete();
sError Load(char* moduleName, OID* instance);
sError LoadAndExecMAV(const char* pathName, longword arg1, longword arg2, longword priority,
                      size_t stack, size_t heap);
sError Unload(OID instance);
sError WhoAmI(OID* object);
sError Find(char* name, OID* object);
sError FindSelector(char* name, Selector* meth);
sError Register(OID object, char* name);
sError Unregister(char* name);
sError SetEntryTable(size_t numberOfEntries, EntryTable* table);
sError NewSharedMemoryRegion(size_t size, MemoryProtectionInfo info, MemoryRegionID* memRegionID,
                             void** baseAddr);
sError DeleteSharedMemoryRegion(MemoryRegionID memRegionID);
sError AllowToAttachMemoryRegion(MemoryRegionID memRegionID, MemoryProtectionInfo info,
                                 OID destObjID, bool givingOwnership);
sError AttachMemoryRegion(MemoryRegionID memRegionID, MemoryProtectionInfo info, void** baseAddr);
sError DetachMemoryRegion(MemoryRegionID memRegionID);
sError ChangeProtectionMemoryRegion(MemoryRegionID memRegionID, MemoryProtectionInfo info);
sError GrowMemoryRegion(MemoryRegionID memRegionID, size_t size);
sError ShrinkMemoryRegion(MemoryRegionID memRegionID, size_t size);
sError GetPageSize(size_t* size);
sError GetFreeMemorySize(size_t* size);
sError Wait(longword nanosec);

#undef MCOOP_DEFAULT
#ifdef __cplusplus
}

inline sError Send(OID dest, Selector meth, void* msg, size_t sizeOfMsg, RID* rBoxID) {
    return SendWithRBox(dest, meth, msg, sizeOfMsg, rBoxID);
}
inline sError Find(char* name, Selector* meth) { return FindSelector(name, meth); }
inline sError Receive(RID rBoxID, void* msg, size_t sizeOfMsg, RelativeTime* timeout) {
    return Receive(rBoxID, msg, sizeOfMsg, (size_t*)NULL, timeout);
}

// size_t was 32 bits on the robot: code of the era passes an unsigned int* where these take
// a size_t* (Tekkotsu's MMCombo, SndPlay and SoundManager call GetPageSize so). Templates, so
// that a size_t* or a NULL still picks the call itself.
template <class T>
inline sError GetPageSize(T* size) {
    size_t wide = 0;
    sError result = GetPageSize(size != NULL ? &wide : (size_t*)NULL);
    if (size != NULL) *size = (T)wide;
    return result;
}
template <class T>
inline sError GetFreeMemorySize(T* size) {
    size_t wide = 0;
    sError result = GetFreeMemorySize(size != NULL ? &wide : (size_t*)NULL);
    if (size != NULL) *size = (T)wide;
    return result;
}
template <class T>
inline sError Receive(RID rBoxID, void* msg, size_t sizeOfMsg, T* sizeOfReceivedMsg,
                      RelativeTime* timeout = NULL) {
    size_t wide = 0;
    sError result = Receive(rBoxID, msg, sizeOfMsg,
                            sizeOfReceivedMsg != NULL ? &wide : (size_t*)NULL, timeout);
    if (sizeOfReceivedMsg != NULL) *sizeOfReceivedMsg = (T)wide;
    return result;
}
#endif

#endif /* _MCOOP_h_DEFINED */
