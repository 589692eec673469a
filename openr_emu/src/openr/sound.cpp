// sound.cpp: the OPENR:: calls of sound: sound vectors in the kernel's shared memory regions,
// the speaker's and mic's ControlPrimitive requests (kept and read back; the speaker plays each
// vector in the format it names) and the volume switch.
#include <OPENR/OPENRAPI.h>

#include <MCOOP.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <mutex>

#include "openrapi_internal.h"

namespace openr {
namespace {

// The speaker's and the mic's settings (Model Information §3.2, §4.1.5). They
// are kept and read back, but change no sound: the speaker plays each
// vector in the format its OSoundInfo names, and the mic has no direction
// or level control to model.
struct SoundSettings {
    std::mutex mutex;
    OSpeakerSoundType sound_type = ospksndMONO8K8B;  // the default
    longword volume = ospkvol10dB;
    bool muted = false;
};

SoundSettings& Sound() {
    static SoundSettings settings;
    return settings;
}

}  // namespace

bool ControlSound(OPrimitiveID primitive_id, OPrimitiveRequest request, void* param,
                  size_t param_size, void* result, size_t result_size, OStatus* status) {
    const body::PrimitiveTable table = body::Ers210Primitives();
    const int index = body::IndexOfPrimitiveID(table, primitive_id);
    if (index < 0) return false;
    const OPrimitiveType type = table[index].type;
    if (type != oprimitiveSPEAKER && type != oprimitiveMIC) return false;
    if (!Primitives().IsOpen(primitive_id)) {
        *status = oINVALID_PRIMITIVE_ID;
        return true;
    }
    SoundSettings& sound = Sound();
    std::lock_guard<std::mutex> lock(sound.mutex);
    *status = oSUCCESS;
    if (type == oprimitiveMIC) {
        if (request != oprmreqMIC_UNI && request != oprmreqMIC_OMNI &&
            request != oprmreqMIC_ALC_ON && request != oprmreqMIC_ALC_OFF) {
            *status = oINVALID_ARG;
        }
        return true;
    }
    if (request == oprmreqSPEAKER_MUTE_ON || request == oprmreqSPEAKER_MUTE_OFF) {
        sound.muted = request == oprmreqSPEAKER_MUTE_ON;
    } else if (request == oprmreqSPEAKER_SET_VOLUME) {
        const OPrimitiveControl_SpeakerVolume* v =
            static_cast<const OPrimitiveControl_SpeakerVolume*>(param);
        // 0x8000 (silent) .. 0xf600 (-10 dB, the loudest), Model Information §3.2.
        if (v == NULL || param_size < sizeof(*v) || v->volume < ospkvolinfdB ||
            v->volume > ospkvol10dB) {
            *status = oINVALID_ARG;
        } else {
            sound.volume = v->volume;
        }
    } else if (request == oprmreqSPEAKER_SET_SOUND_TYPE) {
        const OPrimitiveControl_SpeakerSoundType* t =
            static_cast<const OPrimitiveControl_SpeakerSoundType*>(param);
        // The ERS-210's two types; the others are reserved.
        if (t == NULL || param_size < sizeof(*t) ||
            (t->type != ospksndMONO8K8B && t->type != ospksndMONO16K16B)) {
            *status = oINVALID_ARG;
        } else {
            sound.sound_type = t->type;
        }
    } else if (request == oprmreqSPEAKER_GET_SOUND_TYPE) {
        OPrimitiveControl_SpeakerSoundType* t = static_cast<OPrimitiveControl_SpeakerSoundType*>(
            result != NULL ? result : param);
        const size_t size = result != NULL ? result_size : param_size;
        if (t == NULL || size < sizeof(*t)) {
            *status = oINVALID_ARG;
        } else {
            t->type = sound.sound_type;
        }
    } else {
        *status = oINVALID_ARG;  // the MIDI requests: the ERS-210 plays PCM only
    }
    return true;
}

namespace {

// Sound vectors are kept apart from command vectors: each Delete call frees
// only what its own New call made.
VectorRegions& SoundVectors() {
    static VectorRegions regions;
    return regions;
}

// The same cap for sound vectors: the ERS-210 plays one speaker, and Sony's
// samples use one element of 256 or 1024 bytes.
const size_t MAX_SOUND_VECTOR_DATA = 1024;
const size_t MAX_SOUND_DATA_SIZE = 1 << 20;

// Fills the header and the info records of a fresh sound vector: header,
// OSoundInfo info[num_sounds], then num_sounds buffers of data_size bytes
// (Level2 §4.3.1). The format fields stay zero (osoundformatUNDEF) for the
// program to fill, as Sony's SoundPlay does for every buffer it sends.
void InitSoundVector(OSoundVectorData* vec, MemoryRegionID mem_id, size_t num_sounds,
                     size_t data_size, size_t total_size) {
    std::memset(vec, 0, total_size);
    ODataVectorInfo& header = vec->vectorInfo;
    header.memRegionID = mem_id;
    // Level2 §4.1: the shared memory's physical address for sound vectors;
    // the host has none, so the address's low 32 bits stand in for it.
    header.physAddr = (longword)(std::uintptr_t)vec;
    header.totalSize = (longword)total_size;
    header.type = odataSOUND_VECTOR;
    header.infoOffset = (longword)offsetof(OSoundVectorData, info);
    header.infoSize = (longword)sizeof(OSoundInfo);
    header.maxNumData = (longword)num_sounds;
    header.numData = 0;  // Level2 p.69: "vectorInfo.numData is initialized to 0"
    header.syncKey = ovrsynckeyUNDEF;
    const size_t data_offset = offsetof(OSoundVectorData, info) + num_sounds * sizeof(OSoundInfo);
    for (size_t n = 0; n < num_sounds; ++n) {
        OSoundInfo* info = vec->GetInfo((int)n);
        info->type = odataSOUND;
        info->primitiveID = oprimitiveID_UNDEF;
        info->dataOffset = (longword)(data_offset + n * data_size);
        info->maxDataSize = (longword)data_size;
    }
}

}  // namespace
}  // namespace openr

namespace OPENR {

OStatus NewSoundVectorData(size_t numSounds, size_t dataSize, MemoryRegionID* memID,
                           OSoundVectorData** baseAddr) {
    if (memID == NULL || baseAddr == NULL) return oINVALID_ARG;
    *memID = 0;
    *baseAddr = NULL;
    if (numSounds == 0) return oINVALID_ARG;
    if (numSounds > openr::MAX_SOUND_VECTOR_DATA || dataSize > openr::MAX_SOUND_DATA_SIZE)
        return oNO_MEMORY;
    const size_t total_size =
        offsetof(OSoundVectorData, info) + numSounds * (sizeof(OSoundInfo) + dataSize);
    MemoryRegionID mem_id = 0;
    void* base = NULL;
    if (NewSharedMemoryRegion(total_size, MEMPROTINFO_RW, &mem_id, &base) != sSUCCESS ||
        base == NULL) {
        return oNO_MEMORY;
    }
    OSoundVectorData* vec = static_cast<OSoundVectorData*>(base);
    openr::InitSoundVector(vec, mem_id, numSounds, dataSize, total_size);
    openr::SoundVectors().Add(mem_id, base);
    *memID = mem_id;
    *baseAddr = vec;
    return oSUCCESS;
}

OStatus DeleteSoundVectorData(MemoryRegionID memID) {
    void* base = NULL;
    if (AttachMemoryRegion(memID, MEMPROTINFO_RW, &base) != sSUCCESS) base = NULL;
    if (!openr::SoundVectors().Remove(memID, base) || base == NULL) return oINVALID_ARG;
    return DeleteSharedMemoryRegion(memID) == sSUCCESS ? oSUCCESS : oFAIL;
}

// The volume switch under the body: a setting programs read to choose their
// speaker volume (Sony's SoundAgent does). It starts at level 2, the middle
// of the loud half; the speaker itself plays what it is given.
static std::atomic<OVolumeSwitch> g_volume_switch{ovolumeSW2};

OStatus SetVolumeSwitch(OVolumeSwitch volSW) {
    if (volSW > ovolumeSW3) return oFAIL;
    g_volume_switch = volSW;
    return oSUCCESS;
}

OStatus GetVolumeSwitch(OVolumeSwitch* volSW) {
    if (volSW == NULL) return oFAIL;
    *volSW = g_volume_switch;
    return oSUCCESS;
}

}  // namespace OPENR
