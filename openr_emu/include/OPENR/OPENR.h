// OPENR.h: the basic OPEN-R types: entry selectors, reasons, service entries,
// primitive and sensor kinds, and the limits the rest of the API uses.
#ifndef _OPENR_h_DEFINED
#define _OPENR_h_DEFINED

#include <string.h>
#include <OID.h>
#include <Types.h>
#include <OPENR/OStatus.h>

// The four lifecycle entries every object has; user entries start at 4.
const Selector oentryINIT = 0;
const Selector oentrySTART = 1;
const Selector oentrySTOP = 2;
const Selector oentryDESTROY = 3;
const Selector oentryBASE = 4;

typedef longword OReason;
const OReason oreasonUNDEF = 0xffffffff;
const OReason oreasonBOOT = 0;
const OReason oreasonSHUTDOWN = 1;

typedef longword OMemoryStickStatus;
const OMemoryStickStatus omemorystickUNDEF = 0xffffffff;
const OMemoryStickStatus omemorystickNOT_EXIST = 0;
const OMemoryStickStatus omemorystickWRITE_PROTECTED = 1;
const OMemoryStickStatus omemorystickWRITABLE = 2;

struct OBootParam {
    OMemoryStickStatus memoryStickStatus;
    OBootParam() : memoryStickStatus(omemorystickUNDEF) {}
    OBootParam(OMemoryStickStatus st) : memoryStickStatus(st) {}
};

struct OShutdownParam {
    bool batteryEnough;
    OShutdownParam() : batteryEnough(false) {}
    OShutdownParam(bool enough) : batteryEnough(enough) {}
};

const int oreasonPARAM_MAX_SIZE = 128;

typedef longword OFatal;
const OFatal ofatalUNDEF = 0xffffffff;
const OFatal ofatalMEMORY_STICK = 0;
const OFatal ofatalPAUSE_SW = 1;
const OFatal ofatalORB = 2;

typedef longword OConnectCmd;
const OConnectCmd oconnectcmdCONNECT = 0;
const OConnectCmd oconnectcmdDISCONNECT = 1;
const OConnectCmd oconnectcmdDISCONNECTALL = 2;

// An entry of an object: its OID and the selector of one of its entries.
// SubjectID and ObserverID are service entries too.
struct OServiceEntry {
    OID oid;
    Selector selector;

    OServiceEntry() : selector(UNDEF) { oid.MakeInvalid(); }
    OServiceEntry(OID o, Selector s) : oid(o), selector(s) {}
    OServiceEntry(const OServiceEntry& e) : oid(e.oid), selector(e.selector) {}
    OServiceEntry& operator=(const OServiceEntry& e) {
        oid = e.oid;
        selector = e.selector;
        return *this;
    }
    void Set(OID o, Selector s) { oid = o, selector = s; }
    OID GetOID() const { return oid; }
    Selector GetSelector() const { return selector; }
    bool IsValid() const { return oid.IsValid() && selector != UNDEF; }
    void MakeInvalid() {
        oid.MakeInvalid();
        selector = UNDEF;
    }
    friend bool operator==(const OServiceEntry& a, const OServiceEntry& b) {
        return a.oid == b.oid && a.selector == b.selector;
    }
    friend bool operator!=(const OServiceEntry& a, const OServiceEntry& b) { return !(a == b); }
    friend bool operator<(const OServiceEntry& a, const OServiceEntry& b) {
        return a.oid < b.oid || (a.oid == b.oid && a.selector < b.selector);
    }
};

const int oserviceNAME_MAX = 127;
const int oobjectNAME_MAX = 63;
const int ovrNAME_MAX = 31;
const int ovrPATH_MAX = 127;
const int orobotdesignNAME_MAX = 31;
const int odesignkeywordNAME_MAX = 127;

#define odesignkeywordCPUINFO "SYS_CPUINFO"

struct OCPUInfo {
    longword sclk;
    longword pclk;
    longword processorID;
    byte reserved[244];
};

const longword oframeMAX_NUMBER = 0x0ffffff0;
const longword oframeINVALID_NUMBER = 0xffffffff;

typedef longword ODeviceID;
typedef longword ODeviceType;
const ODeviceType odevtypeUNDEF = 0;
const ODeviceType odevtypeHUB = 1;
const ODeviceType odevtypeSERVO = 2;
const ODeviceType odevtypeAUDIO = 3;
const ODeviceType odevtypeFBK = 4;
#define odevtypeSERVO_NAME "Servo"
#define odevtypeAUDIO_NAME "Audio"
#define odevtypeFBK_NAME "Fbk"

typedef longword OPrimitiveID;
const OPrimitiveID oprimitiveID_UNDEF = 0xffffffff;

typedef longword OPrimitiveType;
const OPrimitiveType oprimitiveUNDEF = 0;
const OPrimitiveType oprimitiveCOORDINATE = 1;
const OPrimitiveType oprimitiveRECEPTOR = 2;
const OPrimitiveType oprimitivePLUG = 3;
const OPrimitiveType oprimitiveLINK = 4;
const OPrimitiveType oprimitiveJOINT = 5;
const OPrimitiveType oprimitiveSENSOR = 6;
const OPrimitiveType oprimitiveSPEAKER = 7;
const OPrimitiveType oprimitiveMIC = 8;
const OPrimitiveType oprimitiveFBKIMAGESENSOR = 9;
const OPrimitiveType oprimitiveLED = 10;
const OPrimitiveType oprimitiveJOINT2 = 11;
const OPrimitiveType oprimitiveLED2 = 12;
const OPrimitiveType oprimitiveJOINT3 = 13;
const OPrimitiveType oprimitiveJOINT4 = 14;
const OPrimitiveType oprimitiveBLUETOOTH = 15;
const OPrimitiveType oprimitiveLED3 = 16;

#define oprimitiveCOORDINATE_NAME "Coordinate"
#define oprimitiveRECEPTOR_NAME "Receptor"
#define oprimitivePLUG_NAME "Plug"
#define oprimitiveLINK_NAME "Link"
#define oprimitiveJOINT_NAME "Joint"
#define oprimitiveJOINT2_NAME "Joint2"
#define oprimitiveJOINT3_NAME "Joint3"
#define oprimitiveJOINT4_NAME "Joint4"
#define oprimitiveSENSOR_NAME "Sensor"
#define oprimitiveSPEAKER_NAME "Speaker"
#define oprimitiveMIC_NAME "Mic"
#define oprimitiveFBKIMAGESENSOR_NAME "FbkImageSensor"
#define oprimitiveLED_NAME "LED"
#define oprimitiveLED2_NAME "LED2"
#define oprimitiveLED3_NAME "LED3"
#define oprimitiveBLUETOOTH_NAME "Bluetooth"

typedef longword OCPCModelID;
const OCPCModelID ocpcmodelID_UNDEF = 0xffffffff;

typedef longword OSensorType;
const OSensorType osensorUNDEF = 0;
const OSensorType osensorSWITCH = 1;
const OSensorType osensorACCELEROMETER = 2;
const OSensorType osensorGYROMETER = 3;
const OSensorType osensorTACTILE_SENSOR = 4;
const OSensorType osensorTHERMOMETER = 5;
const OSensorType osensorPSD = 6;
const OSensorType osensorROTARY_SENSOR = 7;
const OSensorType osensorBT_SWITCH = 8;
const OSensorType osensorRAW_SENSOR = 9;
const OSensorType osensorTM_SENSOR = 10;

const size_t oasyncReqID_MAX_SIZE = 32;
typedef longword OAsyncReqID;
const OAsyncReqID oasyncReqID_UNDEF = 0xffffffff;

const size_t ovrsynckeyMAX_SIZE = 8;
const size_t ovrsynckeyMAX_NUM_KEY = 8;
const size_t ovrsynckeyMAX_NUM_DIVISION = 16;
typedef longword OVRSyncKey;
const OVRSyncKey ovrsynckeyUNDEF = 0xffffffff;

const size_t ovrctrlPARAM_MAX_SIZE = 192;
const size_t ovrctrlDEVICE_MAX = 32;
typedef longword OVRRequest;
const OVRRequest ovrreqUNDEF = 0xffffffff;

const size_t oprmctrlPARAM_MAX_SIZE = ovrctrlPARAM_MAX_SIZE - 16;
typedef longword OPrimitiveRequest;
const OPrimitiveRequest oprmreqUNDEF = 0xffffffff;

typedef longword ODesignDataID;
const ODesignDataID odesigndataID_UNDEF = 0xffffffff;

typedef byte OVolumeSwitch;
const OVolumeSwitch ovolumeSW0 = 0;
const OVolumeSwitch ovolumeSW1 = 1;
const OVolumeSwitch ovolumeSW2 = 2;
const OVolumeSwitch ovolumeSW3 = 3;

#endif /* _OPENR_h_DEFINED */
