// data_archive.cpp: the ODataArchive:: calls, none emulated yet: each warns once through
// openr::Unsupported() and returns the status ODataArchive.h documents.
#include <OPENR/ODataArchive.h>

#include "openrapi_internal.h"

using openr::Unsupported;

// ---------------------------------------------------------------------------
// ODataArchive
// ---------------------------------------------------------------------------
namespace ODataArchive {

OStatus Load(char* path, ODataArchiveID* odaID) {
    if (odaID != NULL) *odaID = odaID_UNDEF;
    return Unsupported("ODataArchive::Load", oNOT_SUPPORTED);
}

OStatus New(MemoryRegionID memID, void* oda, ODataArchiveID* odaID) {
    if (odaID != NULL) *odaID = odaID_UNDEF;
    return Unsupported("ODataArchive::New", oNOT_SUPPORTED);
}

OStatus Delete(ODataArchiveID odaID) { return Unsupported("ODataArchive::Delete", oNOT_SUPPORTED); }

int Find(ODataArchiveID odaID, char* name) {
    Unsupported("ODataArchive::Find", oNOT_SUPPORTED);
    return -1;
}

int Find(ODataArchiveID odaID, ODataArchiveMagic magic, char* name) {
    Unsupported("ODataArchive::Find", oNOT_SUPPORTED);
    return -1;
}

int GetNumFiles(ODataArchiveID odaID) {
    Unsupported("ODataArchive::GetNumFiles", oNOT_SUPPORTED);
    return -1;
}

MemoryRegionID GetMemoryRegionID(ODataArchiveID odaID) {
    Unsupported("ODataArchive::GetMemoryRegionID", oNOT_SUPPORTED);
    return 0;
}

ODataArchiveMagic GetMagic(ODataArchiveID odaID, int index) {
    Unsupported("ODataArchive::GetMagic", oNOT_SUPPORTED);
    return odamagicUNDEF;
}

char* GetName(ODataArchiveID odaID, int index) {
    Unsupported("ODataArchive::GetName", oNOT_SUPPORTED);
    return NULL;
}

int GetSize(ODataArchiveID odaID, int index) {
    Unsupported("ODataArchive::GetSize", oNOT_SUPPORTED);
    return -1;
}

byte* GetData(ODataArchiveID odaID, int index) {
    Unsupported("ODataArchive::GetData", oNOT_SUPPORTED);
    return NULL;
}

int GetOffset(ODataArchiveID odaID, int index) {
    Unsupported("ODataArchive::GetOffset", oNOT_SUPPORTED);
    return -1;
}

OStatus SetData(ODataArchiveID odaID, int index, byte* data) {
    return Unsupported("ODataArchive::SetData", oNOT_SUPPORTED);
}

OStatus Save(ODataArchiveID odaID, char* path) {
    return Unsupported("ODataArchive::Save", oNOT_SUPPORTED);
}

}  // namespace ODataArchive

