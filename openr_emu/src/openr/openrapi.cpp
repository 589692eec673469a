// openrapi.cpp: the OPENR:: calls on primitives (OPENRAPI.h): opening and closing them against
// the ERS-210 primitive table (src/body/ers210_primitives.h), ControlPrimitive (the camera's
// settings here, the speaker's and mic's in sound.cpp), command vectors in the kernel's shared
// memory regions, the joint gains, joint and sensor values, and the calls not emulated (the
// sync keys, sensor frame vectors), which go through openr::Unsupported(): one warning per
// call the first time it is made, and the status OPENRAPI.h documents. The other OPENR:: calls
// live by subsystem beside it: values.cpp (the SDK's value classes), time.cpp (OTime,
// OCalendarTime, the clock), data_archive.cpp, camera.cpp (colour tables, image vectors),
// sound.cpp (sound vectors, the speaker, the volume switch), system.cpp (power, boot, robot
// design, memory stick), designdata.cpp (FindDesignData, DeleteDesignData).
#include <OPENR/OPENRAPI.h>

#include <OPENR/OSyslog.h>

#include <MCOOP.h>

#include <cstddef>
#include <cstring>

#include "aperios/first_time.h"

#include "../body/joints.h"
#include "../body/sensors.h"
#include "../camera/camera_settings.h"
#include "openrapi_internal.h"

namespace openr {

OStatus Unsupported(const char* call, OStatus status) {
    static aperios::FirstTime first;
    if (first(call)) osyslog(osyslogWARNING, "%s is not emulated yet", call);
    return status;
}

body::PrimitiveRegistry& Primitives() {
    static body::PrimitiveRegistry registry(body::Ers210Primitives());
    return registry;
}

namespace {

// A joint call on one opened Joint2 primitive, or, for oprimitiveID_UNDEF,
// on every Joint2 primitive the objects have opened (Level2 §5, the gain calls).
template <class Call>
OStatus ForJoints(OPrimitiveID id, Call call) {
    body::Joints& joints = body::ProcessJoints();
    if (id != oprimitiveID_UNDEF) {
        if (!Primitives().IsOpen(id) || !joints.IsJoint(id)) return oINVALID_PRIMITIVE_ID;
        return call(joints, id);
    }
    OStatus result = oSUCCESS;
    const body::PrimitiveTable& table = Primitives().Table();
    for (size_t i = 0; i < table.size; ++i) {
        OPrimitiveID each = body::PrimitiveIDOfIndex(i);
        if (!Primitives().IsOpen(each) || !joints.IsJoint(each)) continue;
        OStatus s = call(joints, each);
        if (s != oSUCCESS) result = s;
    }
    return result;
}

// More command elements than any program needs: the ERS-210 has 31 primitives
// that take commands (Joint2, Joint3, LED2). The cap keeps a garbage count
// from wrapping the 32-bit totalSize; asking past it fails as an allocation
// the robot could not make would.
const size_t MAX_COMMAND_VECTOR_DATA = 1024;

VectorRegions& CommandVectors() {
    static VectorRegions regions;
    return regions;
}

// Fills the header and the info records of a fresh command vector of
// num_commands elements: header, OCommandInfo info[num_commands], then
// OCommandData data[num_commands] (ODataFormats.h, Level2 §4.2).
void InitCommandVector(OCommandVectorData* vec, MemoryRegionID mem_id, size_t num_commands,
                       size_t total_size) {
    ODataVectorInfo& header = vec->vectorInfo;
    header.memRegionID = mem_id;
    header.physAddr = 0;  // Level2 §4.1: set only for image and sound vectors
    header.offset = 0;
    header.totalSize = (longword)total_size;
    header.type = odataCOMMAND_VECTOR;
    header.infoOffset = (longword)offsetof(OCommandVectorData, info);
    // The manual leaves infoSize undefined; one record's size lets
    // infoOffset + n * infoSize find record n, which is how the SDK's older
    // 32-byte header (SharedMemoryHeader.h, Init(..., iOffset, iSize, ...)) read.
    header.infoSize = (longword)sizeof(OCommandInfo);
    header.maxNumData = (longword)num_commands;
    header.numData = 0;  // Level2 p.68: "vectorInfo.numData is initialized to 0"
    header.syncKey = ovrsynckeyUNDEF;
    header.wait = 0;
    header.optOffset = 0;
    header.optSize = 0;
    const size_t data_offset =
        offsetof(OCommandVectorData, info) + num_commands * sizeof(OCommandInfo);
    for (size_t n = 0; n < num_commands; ++n) {
        OCommandInfo* info = vec->GetInfo((int)n);
        info->type = odataUNDEF;
        info->primitiveID = oprimitiveID_UNDEF;
        info->frameNumber = 0;
        info->numFrames = 0;
        info->frameSize = (longword)sizeof(OCommandValue);
        info->dataOffset = (longword)(data_offset + n * sizeof(OCommandData));
        info->dataSize = (longword)sizeof(OCommandData);
    }
}

// Zeroes the gains a getter was given room for.
void ClearGains(word* pg, word* ig, word* dg, word* ps, word* is, word* ds) {
    word* gains[6] = {pg, ig, dg, ps, is, ds};
    for (int n = 0; n < 6; ++n) {
        if (gains[n] != NULL) *gains[n] = 0;
    }
}

}  // namespace
}  // namespace openr

using openr::Unsupported;

namespace OPENR {

OStatus OpenPrimitive(const char* locator, OPrimitiveID* primitiveID) {
    if (primitiveID == NULL) return oINVALID_ARG;
    *primitiveID = oprimitiveID_UNDEF;
    if (locator == NULL) return oINVALID_ARG;
    const OPrimitiveID id = openr::Primitives().Open(locator);
    if (id == oprimitiveID_UNDEF) return oNOT_FOUND;
    *primitiveID = id;
    return oSUCCESS;
}

OStatus ClosePrimitive(OPrimitiveID primitiveID) {
    return openr::Primitives().Close(primitiveID) ? oSUCCESS : oINVALID_PRIMITIVE_ID;
}

OStatus ControlPrimitive(OPrimitiveID primitiveID, OPrimitiveRequest request, void* param,
                         size_t paramSize, void* result, size_t resultSize) {
    if (!openr::Primitives().IsOpen(primitiveID)) return oINVALID_PRIMITIVE_ID;
    int index = openr::body::IndexOfPrimitiveID(openr::body::Ers210Primitives(), primitiveID);
    if (request >= oprmreqCAM_BASE && request < oprmreqBT_BASE) {
        if (std::strcmp(openr::body::Ers210Primitives()[index].locator,
                        "PRM:/r1/c1/c2/c3/i1-FbkImageSensor:F1") != 0) {
            return oINVALID_ARG;
        }
        return openr::image::ProcessCameraSettings().Control(request, param, paramSize);
    }
    OStatus status = oSUCCESS;
    if (openr::ControlSound(primitiveID, request, param, paramSize, result, resultSize, &status))
        return status;
    return Unsupported("OPENR::ControlPrimitive", oINVALID_ARG);
}

OStatus NewCommandVectorData(size_t numCommands, MemoryRegionID* memID,
                             OCommandVectorData** baseAddr) {
    if (memID == NULL || baseAddr == NULL) return oINVALID_ARG;
    *memID = 0;
    *baseAddr = NULL;
    // The manual names no error for an empty vector; there is nothing to
    // command with one, so it is a bad argument rather than a success.
    if (numCommands == 0) return oINVALID_ARG;
    if (numCommands > openr::MAX_COMMAND_VECTOR_DATA) return oNO_MEMORY;
    const size_t total_size = offsetof(OCommandVectorData, info) +
                              numCommands * (sizeof(OCommandInfo) + sizeof(OCommandData));
    MemoryRegionID mem_id = 0;
    void* base = NULL;
    if (NewSharedMemoryRegion(total_size, MEMPROTINFO_RW, &mem_id, &base) != sSUCCESS ||
        base == NULL) {
        return oNO_MEMORY;
    }
    OCommandVectorData* vec = static_cast<OCommandVectorData*>(base);
    openr::InitCommandVector(vec, mem_id, numCommands, total_size);
    openr::CommandVectors().Add(mem_id, base);
    *memID = mem_id;
    *baseAddr = vec;
    return oSUCCESS;
}

OStatus DeleteCommandVectorData(MemoryRegionID memID) {
    void* base = NULL;
    if (AttachMemoryRegion(memID, MEMPROTINFO_RW, &base) != sSUCCESS) base = NULL;
    if (!openr::CommandVectors().Remove(memID, base) || base == NULL) return oFAIL;
    return DeleteSharedMemoryRegion(memID) == sSUCCESS ? oSUCCESS : oFAIL;
}

OStatus EnableJointGain(OPrimitiveID primitiveID) {
    return openr::ForJoints(primitiveID, [](openr::body::Joints& j, OPrimitiveID id) {
        return j.Enable(id);
    });
}

OStatus DisableJointGain(OPrimitiveID primitiveID) {
    return openr::ForJoints(primitiveID, [](openr::body::Joints& j, OPrimitiveID id) {
        return j.Disable(id);
    });
}

OStatus SetJointGain(OPrimitiveID primitiveID, word pg, word ig, word dg, word ps, word is,
                     word ds) {
    openr::body::JointGains gains{pg, ig, dg, ps, is, ds};
    return openr::ForJoints(primitiveID, [&](openr::body::Joints& j, OPrimitiveID id) {
        return j.SetGain(id, gains);
    });
}

OStatus RegisterDefaultJointGain(OPrimitiveID primitiveID, word pg, word ig, word dg, word ps,
                                 word is, word ds) {
    openr::body::JointGains gains{pg, ig, dg, ps, is, ds};
    return openr::ForJoints(primitiveID, [&](openr::body::Joints& j, OPrimitiveID id) {
        return j.RegisterDefault(id, gains);
    });
}

namespace {

OStatus ReadGains(OStatus status, const openr::body::JointGains& g, word* pg, word* ig, word* dg,
                  word* ps, word* is, word* ds) {
    openr::ClearGains(pg, ig, dg, ps, is, ds);
    if (status != oSUCCESS) return status;
    const word values[6] = {g.p, g.i, g.d, g.p_shift, g.i_shift, g.d_shift};
    word* out[6] = {pg, ig, dg, ps, is, ds};
    for (int n = 0; n < 6; ++n) {
        if (out[n] != NULL) *out[n] = values[n];
    }
    return oSUCCESS;
}

}  // namespace

OStatus GetJointGain(OPrimitiveID primitiveID, word* pg, word* ig, word* dg, word* ps, word* is,
                     word* ds) {
    openr::body::JointGains g{};
    OStatus status = oINVALID_PRIMITIVE_ID;
    if (openr::Primitives().IsOpen(primitiveID)) {
        status = openr::body::ProcessJoints().GetGain(primitiveID, &g);
    }
    return ReadGains(status, g, pg, ig, dg, ps, is, ds);
}

OStatus GetDefaultJointGain(OPrimitiveID primitiveID, word* pg, word* ig, word* dg, word* ps,
                            word* is, word* ds) {
    openr::body::JointGains g{};
    OStatus status = openr::body::ProcessJoints().GetDefault(primitiveID, &g);
    return ReadGains(status, g, pg, ig, dg, ps, is, ds);
}

OStatus SetDefaultJointGain(OPrimitiveID primitiveID) {
    return openr::ForJoints(primitiveID, [](openr::body::Joints& j, OPrimitiveID id) {
        return j.SetDefault(id);
    });
}

OStatus GetJointValue(OPrimitiveID primitiveID, OJointValue* value) {
    if (value == NULL) return oINVALID_ARG;
    *value = OJointValue(0, 0, 0, 0, 0);
    value->padding[0] = 0;
    if (!openr::Primitives().IsOpen(primitiveID)) return oINVALID_PRIMITIVE_ID;
    return openr::body::ProcessJoints().Value(primitiveID, value);
}

OStatus GetSensorValue(OPrimitiveID primitiveID, OSensorValue* value) {
    if (value == NULL) return oINVALID_ARG;
    std::memset(value, 0, sizeof(*value));
    const openr::body::PrimitiveTable& table = openr::Primitives().Table();
    int index = openr::body::IndexOfPrimitiveID(table, primitiveID);
    if (index < 0 || !openr::Primitives().IsOpen(primitiveID) || table[index].sensor_index < 0) {
        return oINVALID_PRIMITIVE_ID;
    }
    openr::body::ReadSensor(table[index], primitiveID, value);
    return oSUCCESS;
}

OStatus NewSyncKey(OVRSyncKey* key) {
    const char* call = "OPENR::NewSyncKey";
    if (key == NULL) return Unsupported(call, oINVALID_ARG);
    *key = ovrsynckeyUNDEF;
    return Unsupported(call, oNOT_SUPPORTED);
}

OStatus CancelSyncKey(OVRSyncKey key) {
    return Unsupported("OPENR::CancelSyncKey", oINVALID_SYNC_KEY);
}

OStatus DivideSyncKey(OVRSyncKey key, OVRSyncKey* key1, OVRSyncKey* key2) {
    const char* call = "OPENR::DivideSyncKey";
    if (key1 == NULL || key2 == NULL) return Unsupported(call, oINVALID_ARG);
    *key1 = ovrsynckeyUNDEF;
    *key2 = ovrsynckeyUNDEF;
    return Unsupported(call, oNOT_SUPPORTED);
}

OStatus NewSensorFrameVectorData(size_t numSensors, MemoryRegionID* memID,
                                 OSensorFrameVectorData** baseAddr) {
    const char* call = "OPENR::NewSensorFrameVectorData";
    if (memID == NULL || baseAddr == NULL) return Unsupported(call, oINVALID_ARG);
    *memID = 0;
    *baseAddr = NULL;
    return Unsupported(call, oNOT_SUPPORTED);
}

OStatus DeleteSensorFrameVectorData(MemoryRegionID memID) {
    return Unsupported("OPENR::DeleteSensorFrameVectorData", oNOT_SUPPORTED);
}

}  // namespace OPENR
