// OVRData.h: OVRData, the answer record of OVirtualRobotComm requests: a
// status, the data type and the region of the data vector it refers to.
#ifndef _OVRData_h_DEFINED
#define _OVRData_h_DEFINED

#include <OPENR/ODataFormats.h>

const size_t ovrdataMAX_SIZE = 8;

struct OVRData {
    OStatus status;
    ODataType type;
    MemoryRegionID dataVectorID;
    size_t offset;

    OVRData() : status(oUNDEF), type(odataUNDEF), dataVectorID(0), offset(0) {}
    OVRData(ODataType t, MemoryRegionID id)
        : status(oUNDEF), type(t), dataVectorID(id), offset(0) {}
    OVRData(OStatus s, ODataType t, MemoryRegionID id)
        : status(s), type(t), dataVectorID(id), offset(0) {}

    void Set(ODataType t, MemoryRegionID id) { Set(oUNDEF, t, id); }
    void Set(OStatus s, ODataType t, MemoryRegionID id) {
        status = s;
        type = t;
        dataVectorID = id;
        offset = 0;
    }
};

#endif  // _OVRData_h_DEFINED
