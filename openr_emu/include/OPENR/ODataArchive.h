// ODataArchive.h: Sony's data-archive files (ODA: a packed set of named sound,
// motion and LED files) and the ODataArchive:: calls that read them.
//
// The emulator declares the calls but does not emulate them yet: each logs one
// warning the first time it is called; the OStatus calls return oNOT_SUPPORTED,
// the int calls -1, the others 0 or odamagicUNDEF. (Sony's own samples read
// ODA files with their own library, libODA, and only need the constants.)
#ifndef _ODataArchive_h_DEFINED
#define _ODataArchive_h_DEFINED

#include <Types.h>
#include <OPENR/OStatus.h>

// The most archives open at once.
const size_t odaMAX_SIZE = 32;

// File kinds: four ASCII characters read as a little-endian longword.
typedef longword ODataArchiveMagic;
const ODataArchiveMagic odamagicUNDEF = 0xffffffff;
const ODataArchiveMagic odamagicOSND = 0x444e534f; // "OSND"
const ODataArchiveMagic odamagicODAR = 0x5241444f; // "ODAR"
const ODataArchiveMagic odamagicOMTN = 0x4e544d4f; // "OMTN"
const ODataArchiveMagic odamagicWAVE = 0x45564157; // "WAVE"
const ODataArchiveMagic odamagicMIDI = 0x4944494d; // "MIDI"
const ODataArchiveMagic odamagicLED = 0x0044454c;  // "LED"
const ODataArchiveMagic odamagicSYN = 0x004e5953;  // "SYN"
const ODataArchiveMagic odamagicSTT = 0x00545453;  // "STT"

typedef longword ODataArchiveID;
const ODataArchiveID odaID_UNDEF = 0xffffffff;

namespace ODataArchive {
OStatus Load(char* path, ODataArchiveID* odaID); // not available to SDK programs on the robot
OStatus New(MemoryRegionID memID, void* oda, ODataArchiveID* odaID);
OStatus Delete(ODataArchiveID odaID);
int Find(ODataArchiveID odaID, char* name);
int Find(ODataArchiveID odaID, ODataArchiveMagic magic, char* name);
int GetNumFiles(ODataArchiveID odaID);
MemoryRegionID GetMemoryRegionID(ODataArchiveID odaID);

ODataArchiveMagic GetMagic(ODataArchiveID odaID, int index);
char* GetName(ODataArchiveID odaID, int index);
int GetSize(ODataArchiveID odaID, int index);
byte* GetData(ODataArchiveID odaID, int index);
int GetOffset(ODataArchiveID odaID, int index);

OStatus SetData(ODataArchiveID odaID, int index, byte* data);
OStatus Save(ODataArchiveID odaID, char* path);
} // namespace ODataArchive

#endif /* _ODataArchive_h_DEFINED */
