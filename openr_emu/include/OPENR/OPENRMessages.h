// OPENRMessages.h: message types and the system messages objects receive.
//
// OReasonMessage reaches the four lifecycle entries; OConnectMessage reaches an
// observer's Connect entry when the system wires it to a subject. The other
// records are those Sony's system objects (the object manager, the virtual
// robot, the power and clock services) exchange; the emulator serves those
// services by direct calls (OPENR::...), so its own system objects never send
// them, but a program may build, copy and send them between its own objects.
//
// Layout: the members, their order and their types are Sony's. A record made
// of 32-bit members only (longword, MemoryRegionID, OStatus, char arrays, ...)
// has the robot's exact size and offsets; one holding an OID, an OServiceEntry,
// a size_t or a time_t follows the host's widths for them, as OID.h and OTime.h
// do (checked in tests/openr_emu/messages_layout_test.cpp).
#ifndef _OPENRMessages_h_DEFINED
#define _OPENRMessages_h_DEFINED

#include <string.h>
#include <Types.h>
#include <SystemError.h>
#include <OPENR/OPENR.h>
// Sony's OPENRMessages.h brings these in, and through OObject.h every object
// relies on them (osyslogERROR, OSYSDEBUG, OPowerStatus, the data formats).
#include <OPENR/OSyslog.h>
#include <OPENR/ODataFormats.h>
#include <OPENR/OTime.h>
#include <OPENR/OPower.h>
#include <OPENR/MWInformationTypes.h>
#include <OPENR/OVRData.h>

typedef longword OMessageType;

const OMessageType OMessageSystemBase = 0;
const OMessageType OMessageRoboticBase = 1024;

const OMessageType omsgNULL = OMessageSystemBase + 0;
const OMessageType omsgSYS_ERROR = OMessageSystemBase + 1;
const OMessageType omsgOSTATUS = OMessageSystemBase + 2;
const OMessageType omsgREASON = OMessageSystemBase + 3;
const OMessageType omsgOID = OMessageSystemBase + 4;
const OMessageType omsgSYSOBJ_INFO = OMessageSystemBase + 5;
const OMessageType omsgCONNECT = OMessageSystemBase + 6;
const OMessageType omsgSERVICE_NAME = OMessageSystemBase + 7;
const OMessageType omsgSERVICE_ENTRY = OMessageSystemBase + 8;
const OMessageType omsgSERVICE_BINDING = OMessageSystemBase + 9;
const OMessageType omsgMEMORY_REGION_ID = OMessageSystemBase + 10;
const OMessageType omsgMWINFO_ID = OMessageSystemBase + 11;
const OMessageType omsgSYSLOG = OMessageSystemBase + 12;
const OMessageType omsgROBOT_DESIGN = OMessageSystemBase + 13;
const OMessageType omsgDESIGN_KEYWORD = OMessageSystemBase + 14;
const OMessageType omsgDESIGN_DATA = OMessageSystemBase + 15;
const OMessageType omsgFATAL = OMessageSystemBase + 16;
const OMessageType omsgMEMORY_STICK = OMessageSystemBase + 17;

const OMessageType omsgPRIMITIVE_LOCATOR = OMessageRoboticBase + 0;
const OMessageType omsgPRIMITIVE_ID = OMessageRoboticBase + 1;
const OMessageType omsgVR_DATA = OMessageRoboticBase + 2;
const OMessageType omsgVR_CONTROL = OMessageRoboticBase + 3;
const OMessageType omsgTIME = OMessageRoboticBase + 4;
const OMessageType omsgPOWER_MODE = OMessageRoboticBase + 5;
const OMessageType omsgPOWER_STATUS = OMessageRoboticBase + 6;
const OMessageType omsgMOTOR_POWER = OMessageRoboticBase + 7;
const OMessageType omsgPLUNGER = OMessageRoboticBase + 8;
const OMessageType omsgALARM = OMessageRoboticBase + 9;
const OMessageType omsgOBSERVE_POWER_STATUS = OMessageRoboticBase + 10;
const OMessageType omsgVOLUME = OMessageRoboticBase + 11;
const OMessageType omsgBMN_DATA_STREAM = OMessageRoboticBase + 12;
const OMessageType omsgSTATION_REGISTER = OMessageRoboticBase + 13;
const OMessageType omsgBOOT_CONDITION = OMessageRoboticBase + 14;
const OMessageType omsgBMN_MODE = OMessageRoboticBase + 15;
const OMessageType omsgBMN_SPECIAL_MODE = OMessageRoboticBase + 16;

struct ONullMessage {
    OMessageType msgType;
    ONullMessage() : msgType(omsgNULL) {}
};

struct OsErrorMessage {
    OMessageType msgType;
    sError error;
    OsErrorMessage() : msgType(omsgSYS_ERROR), error(sUNDEF) {}
    OsErrorMessage(sError err) : msgType(omsgSYS_ERROR), error(err) {}
};

struct OStatusMessage {
    OMessageType msgType;
    OStatus status;
    OStatusMessage() : msgType(omsgOSTATUS), status(oUNDEF) {}
    OStatusMessage(OStatus s) : msgType(omsgOSTATUS), status(s) {}
};

// What the lifecycle entries (Init, Start, Stop, Destroy) receive.
struct OReasonMessage {
    OMessageType msgType;
    OReason reason;
    size_t paramSize;
    byte param[oreasonPARAM_MAX_SIZE];

    OReasonMessage(OReason r) : msgType(omsgREASON), reason(r), paramSize(0) {}
    OReasonMessage(OReason r, const void* prm, size_t size)
        : msgType(omsgREASON), reason(r), paramSize(size) {
        memcpy(param, prm, size);
    }
};

struct OOIDMessage {
    OMessageType msgType;
    OID oid;
    OOIDMessage() : msgType(omsgOID) {}
    OOIDMessage(OID o) : msgType(omsgOID), oid(o) {}
};

// What an observer's Connect entry receives: the subject's control entry and
// the name of the subject's service.
struct OConnectMessage {
    OMessageType msgType;
    OConnectCmd command;
    OServiceEntry entry;
    char subName[oserviceNAME_MAX + 1];

    OConnectMessage() : msgType(omsgCONNECT), command(oconnectcmdCONNECT) { subName[0] = 0; }
    OConnectMessage(OConnectCmd c) : msgType(omsgCONNECT), command(c) { subName[0] = 0; }
};

// What an Extra entry registered with OPENR::ObservePowerStatus receives.
// ---------------------------------------------------------------------------
// The object manager's and the services' records.
// ---------------------------------------------------------------------------

// An object's OID and name, as the object manager lists its system objects.
struct OSystemObjectInfoMessage {
    OMessageType msgType;
    OID oid;
    char name[oobjectNAME_MAX + 1];

    OSystemObjectInfoMessage(OID o, const char* n) : msgType(omsgSYSOBJ_INFO), oid(o) {
        strcpy(name, n);
    }
};

// A service name to look up, and (when answered) whose it is.
struct OServiceNameMessage {
    OMessageType msgType;
    char name[oserviceNAME_MAX + 1];
    OID oid;

    OServiceNameMessage() : msgType(omsgSERVICE_NAME) { name[0] = 0; }
    OServiceNameMessage(const char* n) : msgType(omsgSERVICE_NAME) { strcpy(name, n); }
    OServiceNameMessage(const char* n, const OID& o) : msgType(omsgSERVICE_NAME), oid(o) {
        strcpy(name, n);
    }
};

struct OServiceEntryMessage {
    OMessageType msgType;
    OServiceEntry entry;

    OServiceEntryMessage() : msgType(omsgSERVICE_ENTRY) {}
    OServiceEntryMessage(const OServiceEntry& e) : msgType(omsgSERVICE_ENTRY), entry(e) {}
    OServiceEntryMessage(OID o, Selector s) : msgType(omsgSERVICE_ENTRY), entry(o, s) {}
};

// A service's entry together with its name.
struct OServiceBindingMessage {
    OMessageType msgType;
    OServiceEntry entry;
    char name[oserviceNAME_MAX + 1];

    OServiceBindingMessage() : msgType(omsgSERVICE_BINDING) { name[0] = 0; }
    OServiceBindingMessage(const OServiceEntry& e, const char* n)
        : msgType(omsgSERVICE_BINDING), entry(e) {
        strcpy(name, n);
    }
};

struct OMemoryRegionIDMessage {
    OMessageType msgType;
    MemoryRegionID memID;
    OStatus status;

    OMemoryRegionIDMessage() : msgType(omsgMEMORY_REGION_ID) {}
    OMemoryRegionIDMessage(MemoryRegionID id, OStatus s)
        : msgType(omsgMEMORY_REGION_ID), memID(id), status(s) {}
};

struct OMWInfoIDMessage {
    OMessageType msgType;
    MWIID mwiID;
    OStatus status;

    OMWInfoIDMessage() : msgType(omsgMWINFO_ID) {}
    OMWInfoIDMessage(MWIID id, OStatus s) : msgType(omsgMWINFO_ID), mwiID(id), status(s) {}
};

// One line for the system log; the priority starts as a warning.
struct OSyslogMessage {
    OMessageType msgType;
    OID oid;
    OSyslogPriority priority;
    char log[osyslogMAX_SIZE + 1];

    OSyslogMessage() : msgType(omsgSYSLOG), priority(osyslogWARNING) { log[0] = 0; }
};

struct ORobotDesignMessage {
    OMessageType msgType;
    char robotDesign[orobotdesignNAME_MAX + 1];
    OStatus status;

    ORobotDesignMessage() : msgType(omsgROBOT_DESIGN), status(oUNDEF) { robotDesign[0] = 0; }
    ORobotDesignMessage(char* design, OStatus st) : msgType(omsgROBOT_DESIGN), status(st) {
        strcpy(robotDesign, design);
    }
};

struct ODesignKeywordMessage {
    OMessageType msgType;
    char keyword[odesignkeywordNAME_MAX + 1];

    ODesignKeywordMessage() : msgType(omsgDESIGN_KEYWORD) { keyword[0] = 0; }
    ODesignKeywordMessage(const char* k) : msgType(omsgDESIGN_KEYWORD) { strcpy(keyword, k); }
};

struct ODesignDataMessage {
    OMessageType msgType;
    ODesignDataID dataID;
    size_t size;
    OStatus status;

    ODesignDataMessage() : msgType(omsgDESIGN_DATA) {}
    ODesignDataMessage(ODesignDataID id)
        : msgType(omsgDESIGN_DATA), dataID(id), size(0), status(oUNDEF) {}
    ODesignDataMessage(ODesignDataID id, size_t sz, OStatus st)
        : msgType(omsgDESIGN_DATA), dataID(id), size(sz), status(st) {}
};

struct OFatalMessage {
    OMessageType msgType;
    OFatal fatal;

    OFatalMessage() : msgType(omsgFATAL), fatal(ofatalUNDEF) {}
    OFatalMessage(OFatal f) : msgType(omsgFATAL), fatal(f) {}
};

struct OMemoryStickStatusMessage {
    OMessageType msgType;
    OMemoryStickStatus status;

    OMemoryStickStatusMessage() : msgType(omsgMEMORY_STICK), status(omemorystickUNDEF) {}
    OMemoryStickStatusMessage(OMemoryStickStatus st) : msgType(omsgMEMORY_STICK), status(st) {}
};

// ---------------------------------------------------------------------------
// The virtual robot's, the clock's and the power service's records.
// ---------------------------------------------------------------------------

// A CPC primitive's locator ("PRM:/r1/c1-Joint2:j1"), to open.
struct OPrimitiveLocatorMessage {
    OMessageType msgType;
    char locator[ovrPATH_MAX + 1];

    OPrimitiveLocatorMessage(const char* l) : msgType(omsgPRIMITIVE_LOCATOR) {
        strcpy(locator, l);
    }
};

struct OPrimitiveIDMessage {
    OMessageType msgType;
    OStatus status;
    OPrimitiveID primitiveID;

    OPrimitiveIDMessage() : msgType(omsgPRIMITIVE_ID), status(oUNDEF), primitiveID(0) {}
    OPrimitiveIDMessage(OPrimitiveID id) : msgType(omsgPRIMITIVE_ID), status(oUNDEF), primitiveID(id) {}
    OPrimitiveIDMessage(OStatus st, OPrimitiveID id)
        : msgType(omsgPRIMITIVE_ID), status(st), primitiveID(id) {}
};

// Up to ovrdataMAX_SIZE data records, answering the request asyncReqID.
struct OVRDataMessage {
    OMessageType msgType;
    OServiceEntry entry;
    OAsyncReqID asyncReqID;
    size_t numData;
    OVRData data[ovrdataMAX_SIZE];

    OVRDataMessage() : msgType(omsgVR_DATA), entry(), asyncReqID(0), numData(0) {}
    OVRDataMessage(OVRData* records, size_t n, const OServiceEntry& e, OAsyncReqID id)
        : msgType(omsgVR_DATA), entry(e), asyncReqID(id), numData(n) {
        for (size_t i = 0; i < n; ++i) data[i] = records[i];
    }
};

// A request of the virtual robot's with up to ovrctrlPARAM_MAX_SIZE bytes of
// parameter: 224 bytes on the robot, where the padding ends the header at 32.
struct OVRControlMessage {
    OMessageType msgType;
    OStatus status;
    OVRRequest request;
    OServiceEntry entry;
    OAsyncReqID asyncReqID;
    size_t paramSize;
    longword padding;
    byte param[ovrctrlPARAM_MAX_SIZE];

    OVRControlMessage()
        : msgType(omsgVR_CONTROL), status(oUNDEF), request(ovrreqUNDEF), entry(), asyncReqID(0),
          paramSize(0) {}
    OVRControlMessage(OVRRequest req, void* prm, size_t size)
        : msgType(omsgVR_CONTROL), status(oUNDEF), request(req), entry(), asyncReqID(0),
          paramSize(size) {
        memcpy(param, prm, size);
    }
    OVRControlMessage(OVRRequest req, void* prm, size_t size, const OServiceEntry& e,
                      OAsyncReqID id)
        : msgType(omsgVR_CONTROL), status(oUNDEF), request(req), entry(e), asyncReqID(id),
          paramSize(size) {
        memcpy(param, prm, size);
    }
    OVRControlMessage(OStatus st, OVRRequest req, void* prm, size_t size)
        : msgType(omsgVR_CONTROL), status(st), request(req), entry(), asyncReqID(0),
          paramSize(size) {
        memcpy(param, prm, size);
    }
    OVRControlMessage(OStatus st, OVRRequest req, void* prm, size_t size, OAsyncReqID id)
        : msgType(omsgVR_CONTROL), status(st), request(req), entry(), asyncReqID(id),
          paramSize(size) {
        memcpy(param, prm, size);
    }
};

struct OTimeMessage {
    OMessageType msgType;
    OTime time;

    OTimeMessage() : msgType(omsgTIME) {}
    OTimeMessage(const OTime& t) : msgType(omsgTIME), time(t) {}
    OTimeMessage(time_t clock, sbyte timeDif) : msgType(omsgTIME), time(clock, timeDif) {}
    OTimeMessage(time_t clock) : msgType(omsgTIME), time(clock, otimeTIME_DIF_UNDEF) {}
    OTimeMessage(sbyte timeDif) : msgType(omsgTIME), time(0, timeDif) {}
};

struct OVolumeMessage {
    OMessageType msgType;
    byte volume;

    OVolumeMessage() : msgType(omsgVOLUME) {}
    OVolumeMessage(byte v) : msgType(omsgVOLUME), volume(v) {}
};

struct OPowerStatusMessage {
    OMessageType msgType;
    OPowerStatus powerStatus;

    OPowerStatusMessage() : msgType(omsgPOWER_STATUS), powerStatus() {}
    OPowerStatusMessage(const OPowerStatus& ps) : msgType(omsgPOWER_STATUS), powerStatus(ps) {}
    OPowerStatusMessage(longword rs, word bs, word rc, word tmpr, word fc, word vlt, word crnt,
                        sbyte td, word vlm)  // word, as Sony's; OPowerStatus takes a byte
        : msgType(omsgPOWER_STATUS), powerStatus(rs, bs, rc, tmpr, fc, vlt, crnt, td, vlm) {}
};

struct OMotorPowerMessage {
    OMessageType msgType;
    bool motorPower;

    OMotorPowerMessage() : msgType(omsgMOTOR_POWER), motorPower(false) {}
    OMotorPowerMessage(bool on) : msgType(omsgMOTOR_POWER), motorPower(on) {}
};

struct OPlungerMessage {
    OMessageType msgType;
    bool plunger;

    OPlungerMessage() : msgType(omsgPLUNGER), plunger(false) {}
    OPlungerMessage(bool p) : msgType(omsgPLUNGER), plunger(p) {}
};

struct OBmnModeMessage {
    OMessageType msgType;
    word bmnMode;

    OBmnModeMessage() : msgType(omsgBMN_MODE), bmnMode(0) {}
    OBmnModeMessage(word mode) : msgType(omsgBMN_MODE), bmnMode(mode) {}
};

struct OBmnSpecialModeMessage {
    OMessageType msgType;
    byte bmnSpecialMode;

    OBmnSpecialModeMessage() : msgType(omsgBMN_SPECIAL_MODE), bmnSpecialMode(0) {}
    OBmnSpecialModeMessage(byte mode) : msgType(omsgBMN_SPECIAL_MODE), bmnSpecialMode(mode) {}
};

struct OBootConditionMessage {
    OMessageType msgType;
    OBootCondition bootCondition;

    OBootConditionMessage() : msgType(omsgBOOT_CONDITION) {}
    OBootConditionMessage(const OBootCondition& bc) : msgType(omsgBOOT_CONDITION), bootCondition(bc) {}
};

// When to wake, and whose entry the alarm reaches.
struct OAlarmMessage {
    OMessageType msgType;
    OTime alarmTime;
    OServiceEntry entry;

    OAlarmMessage() : msgType(omsgALARM) {}
    OAlarmMessage(const OServiceEntry& e) : msgType(omsgALARM), entry(e) {}
    OAlarmMessage(const OTime& t, const OServiceEntry& e) : msgType(omsgALARM), alarmTime(t), entry(e) {}
};

// Which entry to notify, and on which power status bits.
struct OObservePowerStatusMessage {
    OMessageType msgType;
    OServiceEntry entry;
    OPowerStatus notifyStatus;

    OObservePowerStatusMessage() : msgType(omsgOBSERVE_POWER_STATUS) {}
    OObservePowerStatusMessage(const OServiceEntry& e) : msgType(omsgOBSERVE_POWER_STATUS), entry(e) {}
    OObservePowerStatusMessage(const OServiceEntry& e, const OPowerStatus& ps)
        : msgType(omsgOBSERVE_POWER_STATUS), entry(e), notifyStatus(ps) {}
};

// A stretch of a shared memory region streamed to the station.
struct OBmnDataStreamMessage {
    OMessageType msgType;
    byte dataType;
    MemoryRegionID memID;
    longword offset;
    longword length;
    OServiceEntry entry;

    OBmnDataStreamMessage() : msgType(omsgBMN_DATA_STREAM) {}
    OBmnDataStreamMessage(byte type, MemoryRegionID id, longword off, longword len,
                          const OServiceEntry& e)
        : msgType(omsgBMN_DATA_STREAM), dataType(type), memID(id), offset(off), length(len),
          entry(e) {}
};

// One register of the station (charger), to read or write.
struct OStationRegisterMessage {
    OMessageType msgType;
    OStatus status;
    byte addr;
    longword data;

    OStationRegisterMessage() : msgType(omsgSTATION_REGISTER) {}
    OStationRegisterMessage(byte a, longword d) : msgType(omsgSTATION_REGISTER), addr(a), data(d) {}
    OStationRegisterMessage(byte a) : msgType(omsgSTATION_REGISTER), addr(a), data(0) {}
};


#endif /* _OPENRMessages_h_DEFINED */
