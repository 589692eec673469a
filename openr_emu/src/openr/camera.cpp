// camera.cpp: the OPENR:: calls of the camera: colour detection tables (CDT vectors, set into
// the process's colour detection engine, src/camera/cdt_state.h) and image vectors (made by
// the virtual robot, not by programs: not emulated).
#include <OPENR/OPENRAPI.h>

#include <MCOOP.h>

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "../camera/camera_settings.h"
#include "../camera/cdt_state.h"
#include "openrapi_internal.h"

namespace openr {
namespace {

VectorRegions& CdtVectors() {
    static VectorRegions regions;
    return regions;
}

// The index (0..7) of a channel that names exactly one ocdtCHANNELk, or -1.
int CdtChannelIndex(OCdtChannel channel) {
    for (int k = 0; k < ocdtNUM_CHANNELS; ++k) {
        if (channel == ((OCdtChannel)1 << k)) return k;
    }
    return -1;
}

}  // namespace
}  // namespace openr

using openr::Unsupported;

namespace OPENR {

OStatus NewCdtVectorData(MemoryRegionID* memID, OCdtVectorData** baseAddr) {
    if (memID != NULL) *memID = 0;
    if (baseAddr != NULL) *baseAddr = NULL;
    if (memID == NULL || baseAddr == NULL) return oINVALID_ARG;
    const size_t total_size = sizeof(OCdtVectorData);
    MemoryRegionID mem_id = 0;
    void* base = NULL;
    if (NewSharedMemoryRegion(total_size, MEMPROTINFO_RW, &mem_id, &base) != sSUCCESS ||
        base == NULL) {
        return oNO_MEMORY;
    }
    OCdtVectorData* vec = static_cast<OCdtVectorData*>(base);
    std::memset(vec, 0, total_size);
    ODataVectorInfo& header = vec->vectorInfo;
    header.memRegionID = mem_id;
    header.totalSize = (longword)total_size;
    header.type = odataCDT_VECTOR;
    header.infoOffset = (longword)offsetof(OCdtVectorData, info);
    header.infoSize = (longword)sizeof(OCdtInfo);
    header.maxNumData = ocdtNUM_CHANNELS;
    header.numData = 0;  // Level2 p.69: "vectorInfo.numData is initialized to 0"
    header.syncKey = ovrsynckeyUNDEF;
    for (int n = 0; n < ocdtNUM_CHANNELS; ++n) {
        vec->GetInfo(n)->Init(oprimitiveID_UNDEF, ocdtCHANNEL_UNDEF);
        vec->GetInfo(n)->type = odataUNDEF;  // a record the program has not Init'ed
    }
    openr::CdtVectors().Add(mem_id, base);
    *memID = mem_id;
    *baseAddr = vec;
    return oSUCCESS;
}

OStatus DeleteCdtVectorData(MemoryRegionID memID) {
    void* base = NULL;
    if (AttachMemoryRegion(memID, MEMPROTINFO_RW, &base) != sSUCCESS) base = NULL;
    if (!openr::CdtVectors().Remove(memID, base) || base == NULL) return oFAIL;
    return DeleteSharedMemoryRegion(memID) == sSUCCESS ? oSUCCESS : oFAIL;
}

OStatus SetCdtVectorData(MemoryRegionID memID) {
    // Level2 p.70: oINVALID_ARG for a bad channel, oINVALID_PRIMITIVE_ID, and
    // oINVALID_DATA_TYPE when the type is not odataCDT_VECTOR; every other
    // failure (a region that is no CDT vector, numData past 8) is oFAIL.
    // Nothing is set unless every record is good, so a program never runs
    // with half its tables.
    void* base = NULL;
    if (AttachMemoryRegion(memID, MEMPROTINFO_RW, &base) != sSUCCESS || base == NULL) return oFAIL;
    if (openr::CdtVectors().Find(memID) != base) return oFAIL;
    const OCdtVectorData* vec = static_cast<const OCdtVectorData*>(base);
    if (vec->vectorInfo.type != odataCDT_VECTOR) return oINVALID_DATA_TYPE;
    const longword num_data = vec->vectorInfo.numData;
    if (num_data > (longword)ocdtNUM_CHANNELS) return oFAIL;
    const OPrimitiveID camera_id = openr::image::FbkImageSensorID();
    ::camera::CdtTable table;
    std::uint8_t channels = 0;
    for (longword n = 0; n < num_data; ++n) {
        const OCdtInfo& info = vec->info[n];
        if (info.type != odataCDT) return oINVALID_DATA_TYPE;
        if (info.primitiveID != camera_id || !openr::Primitives().IsOpen(info.primitiveID)) {
            return oINVALID_PRIMITIVE_ID;
        }
        const int channel = openr::CdtChannelIndex(info.channel);
        if (channel < 0) return oINVALID_ARG;
        // Two records for one channel: the later one wins, as it would
        // written to the hardware one after the other.
        for (int segment = 0; segment < ocdtMAX_Y_SEGMENT; ++segment) {
            table.entry[channel][segment] = (std::uint32_t)info.table[segment];
        }
        channels = (std::uint8_t)(channels | (1u << channel));
    }
    if (channels != 0) openr::image::ProcessCdt().Set(table, channels);
    return oSUCCESS;
}

OStatus NewFbkImageVectorData(MemoryRegionID* memID, OFbkImageVectorData** baseAddr) {
    const char* call = "OPENR::NewFbkImageVectorData";
    if (memID == NULL || baseAddr == NULL) return Unsupported(call, oINVALID_ARG);
    *memID = 0;
    *baseAddr = NULL;
    return Unsupported(call, oNOT_SUPPORTED);
}

OStatus DeleteFbkImageVectorData(MemoryRegionID memID) {
    return Unsupported("OPENR::DeleteFbkImageVectorData", oNOT_SUPPORTED);
}

}  // namespace OPENR
