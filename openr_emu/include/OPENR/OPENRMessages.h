// OPENRMessages.h: message types and the system messages objects receive.
//
// OReasonMessage reaches the four lifecycle entries; OConnectMessage reaches an
// observer's Connect entry when the system wires it to a subject.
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
struct OPowerStatusMessage {
    OMessageType msgType;
    OPowerStatus powerStatus;

    OPowerStatusMessage() : msgType(omsgPOWER_STATUS), powerStatus() {}
    OPowerStatusMessage(const OPowerStatus& ps) : msgType(omsgPOWER_STATUS), powerStatus(ps) {}
    OPowerStatusMessage(longword rs, word bs, word rc, word tmpr, word fc, word vlt, word crnt,
                        sbyte td, byte vlm)
        : msgType(omsgPOWER_STATUS), powerStatus(rs, bs, rc, tmpr, fc, vlt, crnt, td, vlm) {}
};

#endif /* _OPENRMessages_h_DEFINED */
