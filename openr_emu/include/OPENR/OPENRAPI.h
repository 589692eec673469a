// OPENRAPI.h: the OPENR:: system calls of an OPEN-R object (Level2 API):
// primitives, data vectors, joint gains, power, design data, robot design
// and calendar time.
//
// What the emulator does today, call by call, is noted below. A call marked
// "not emulated yet" logs one warning the first time it is called
//     [oid:...,prio:2] OPENR::Name is not emulated yet
// and returns the status given. Until the virtual body exists no primitive
// can be opened, so a call that names a primitive ID fails as the Level2
// reference documents for an invalid ID (oINVALID_PRIMITIVE_ID), before it
// looks at anything else. Other calls return oINVALID_ARG for a null output
// pointer. Outputs are cleared (IDs to their _UNDEF value, pointers to 0,
// gains and values to 0) so that a program that ignores the status does not
// run on garbage.
#ifndef _OPENRAPI_h_DEFINED
#define _OPENRAPI_h_DEFINED

#include <Types.h>
#include <OPENR/OPENR.h>
#include <OPENR/ODataFormats.h>
#include <OPENR/OPrimitiveControl.h>
#include <OPENR/OPower.h>
#include <OPENR/OTime.h>
#include <OPENR/MWInformationTypes.h>

namespace OPENR {

// ---- Primitives ----------------------------------------------------------

// Every ERS-210 locator of the Model Information opens, always with the same
// ID (opening twice gives it again); an unknown locator sets *primitiveID =
// oprimitiveID_UNDEF and returns oNOT_FOUND; null arguments oINVALID_ARG.
OStatus OpenPrimitive(const char* locator, OPrimitiveID* primitiveID);
// Undoes one open; an unknown or unopened ID gives oINVALID_PRIMITIVE_ID.
OStatus ClosePrimitive(OPrimitiveID primitiveID);
// The speaker's requests (mute, volume 0x8000..0xf600, sound type
// ospksndMONO8K8B or ospksndMONO16K16B, get sound type) and the mic's
// (UNI/OMNI, ALC on/off) on an opened primitive: oSUCCESS, the settings
// kept but no sound changed (the speaker plays each vector in the format
// its OSoundInfo names); a bad parameter or another request oINVALID_ARG,
// an unopened one oINVALID_PRIMITIVE_ID. Other primitives: not emulated
// yet, oINVALID_PRIMITIVE_ID.
OStatus ControlPrimitive(OPrimitiveID primitiveID, OPrimitiveRequest request, void* param,
                         size_t paramSize, void* result, size_t resultSize);

// ---- Data vectors in shared memory ---------------------------------------

// A command vector in shared memory: header, info[numCommands],
// data[numCommands], numData 0. Null pointers or numCommands 0 give
// oINVALID_ARG; more than 1024 commands oNO_MEMORY (*memID = 0,
// *baseAddr = NULL). Nothing plays the vectors yet: the effector is not
// emulated.
OStatus NewCommandVectorData(size_t numCommands, MemoryRegionID* memID,
                             OCommandVectorData** baseAddr);
// Frees a vector NewCommandVectorData made; anything else gives oFAIL.
OStatus DeleteCommandVectorData(MemoryRegionID memID);

// A sound vector of numSounds elements, each with a buffer of dataSize
// bytes (info[i].maxDataSize); numData 0, the format fields zero for the
// program to fill. numSounds 0 gives oINVALID_ARG; more than 1024 elements
// or buffers over 1 MiB oNO_MEMORY (*memID = 0, *baseAddr = NULL).
OStatus NewSoundVectorData(size_t numSounds, size_t dataSize, MemoryRegionID* memID,
                           OSoundVectorData** baseAddr);
// Frees a vector NewSoundVectorData made; anything else gives oINVALID_ARG.
OStatus DeleteSoundVectorData(MemoryRegionID memID);

// ---- Joint gains (oprimitiveID_UNDEF: every opened joint) ------------------

// Makes an opened Joint2's gain effective (the joint is still limp until a
// gain is set). oINVALID_PRIMITIVE_ID for anything but an opened Joint2.
OStatus EnableJointGain(OPrimitiveID primitiveID);
// Sets the gain to zero and ineffective: the joint goes limp.
OStatus DisableJointGain(OPrimitiveID primitiveID);
// oGAIN_DISABLED unless EnableJointGain came first; a nonzero P drives the
// joint (docs/servo.md: a first-order lag whose time scales as 1/P; I and D
// are kept but do not act yet).
OStatus SetJointGain(OPrimitiveID primitiveID, word pg, word ig, word dg, word ps, word is,
                     word ds);
// Replaces the joint's default gains (initially the Model Information's, §2.3).
OStatus RegisterDefaultJointGain(OPrimitiveID primitiveID, word pg, word ig, word dg, word ps,
                                 word is, word ds);
// The gains set now (zero at boot); oINVALID_PRIMITIVE_ID for an unopened joint.
OStatus GetJointGain(OPrimitiveID primitiveID, word* pg, word* ig, word* dg, word* ps, word* is,
                     word* ds);
// The default gains of any Joint2, opened or not; oFAIL for anything else.
OStatus GetDefaultJointGain(OPrimitiveID primitiveID, word* pg, word* ig, word* dg, word* ps,
                            word* is, word* ds);
// SetJointGain with the default gains.
OStatus SetDefaultJointGain(OPrimitiveID primitiveID);

// ---- Direct reads --------------------------------------------------------

// The measured angle (value), the command (refValue) and the drive (pwmDuty)
// of an opened Joint2; oINVALID_ARG for a null value.
OStatus GetJointValue(OPrimitiveID primitiveID, OJointValue* value);
// What an opened sensed primitive reads now, as in the sensor frames.
OStatus GetSensorValue(OPrimitiveID primitiveID, OSensorValue* value);

// ---- Synchronization keys (at most ovrsynckeyMAX_NUM_KEY) ----------------

// Not emulated yet: *key = ovrsynckeyUNDEF, oNOT_SUPPORTED.
OStatus NewSyncKey(OVRSyncKey* key);
// Not emulated yet: oINVALID_SYNC_KEY (no key can have been issued).
OStatus CancelSyncKey(OVRSyncKey key);
// Not emulated yet: *key1 = *key2 = ovrsynckeyUNDEF, oNOT_SUPPORTED.
OStatus DivideSyncKey(OVRSyncKey key, OVRSyncKey* key1, OVRSyncKey* key2);

// ---- Color detection tables ----------------------------------------------

// A shared region for an OCdtVectorData: numData 0, eight records for the
// program to Init and Set. oNO_MEMORY if it cannot be had; null arguments
// oINVALID_ARG (*memID = 0, *baseAddr = 0 on failure).
OStatus NewCdtVectorData(MemoryRegionID* memID, OCdtVectorData** baseAddr);
// Frees a region NewCdtVectorData made; any other memID gives oFAIL. The
// tables already set stay set.
OStatus DeleteCdtVectorData(MemoryRegionID memID);
// Gives the first numData tables to the camera; layer C follows them from the
// next frame, other channels keep theirs. Every record must be odataCDT (else
// oINVALID_DATA_TYPE, as for a vector that is not odataCDT_VECTOR), name the
// opened FbkImageSensor (else oINVALID_PRIMITIVE_ID) and one ocdtCHANNELk
// (else oINVALID_ARG); a region NewCdtVectorData did not make, or numData
// past 8, gives oFAIL. On any error no table changes. Bounds are inclusive:
// Cr_min <= Cr <= Cr_max and Cb_min <= Cb <= Cb_max, so ocdtINIT matches
// only Cr = Cb = 0x80 (camera/cdt.h).
OStatus SetCdtVectorData(MemoryRegionID memID);

// ---- Power ---------------------------------------------------------------

// Turns the servos' power on or off; off, no joint moves. oSUCCESS.
OStatus SetMotorPower(OPower power);
// Ends the run cleanly (DoStop, then DoDestroy on every object). oSUCCESS.
OStatus Shutdown(const OBootCondition& bootCondition);
// Not emulated yet: oNOT_SUPPORTED; *bootCondition is reset to OBootCondition().
OStatus GetBootCondition(OBootCondition* bootCondition);
// A fixed, full battery, the motor power bit and the pause switch.
OStatus GetPowerStatus(OPowerStatus* powerStatus);
// entry (an Extra entry) gets an OPowerStatusMessage whenever a robot-status
// bit set in notifyStatus changes (the pause switch: aibo-robot --pause-at).
OStatus ObservePowerStatus(const OPowerStatus& notifyStatus, const OServiceEntry& entry);
// oINVALID_ARG for an invalid entry or one that is not observing.
OStatus UnobservePowerStatus(const OServiceEntry& entry);

// ---- Design data and the robot -------------------------------------------

// Looks keyword up in DESIGNDB.CFG and loads the file it names (or, for
// odesignkeywordCPUINFO, an OCPUInfo). oNOT_FOUND, oDESIGNDATA_SIZE_ZERO,
// oNO_MEMORY or oFAIL on failure.
OStatus FindDesignData(const char* keyword, ODesignDataID* dataID, byte** data, size_t* size);
// size_t was 32 bits on the robot, so code of the era passes an unsigned int* for size (a
// template, so that a size_t* or a NULL still picks the call itself).
template <class T>
inline OStatus FindDesignData(const char* keyword, ODesignDataID* dataID, byte** data, T* size) {
    size_t wide = 0;
    OStatus result = FindDesignData(keyword, dataID, data, size != 0 ? &wide : (size_t*)0);
    if (size != 0) *size = (T)wide;
    return result;
}
// Frees what FindDesignData loaded; oINVALID_ARG for an unknown dataID.
OStatus DeleteDesignData(ODesignDataID dataID);
// Copies the robot design the run boots as ("ERS-210", or aibo-robot's --design; at most
// orobotdesignNAME_MAX + 1 bytes) to robotDesign;
// oSUCCESS, or oINVALID_ARG for a null pointer.
OStatus GetRobotDesign(char* robotDesign);
// Not emulated yet: *status = omemorystickUNDEF, oNOT_SUPPORTED.
OStatus GetMemoryStickStatus(OMemoryStickStatus* status);
// Not emulated yet: oNOT_SUPPORTED.
OStatus Fatal(OFatal fatal);

// ---- Calendar time -------------------------------------------------------

// Not emulated yet (the host's clock is not set): oNOT_SUPPORTED.
OStatus SetTime(const OTime& time);
// The host's calendar time, whole seconds since 2000-01-01 00:00 UTC, with
// the host's time difference (see GetTimeDifference); oSUCCESS.
OStatus GetTime(OTime* time);
// Not emulated yet: oNOT_SUPPORTED.
OStatus SetTimeDifference(sbyte timeDifference);
// The host time zone's offset from UTC in whole hours, clamped to -12..12;
// oSUCCESS.
OStatus GetTimeDifference(sbyte* timeDifference);

// ---- Volume switch -------------------------------------------------------

// Not emulated yet: oNOT_SUPPORTED.
OStatus SetVolumeSwitch(OVolumeSwitch volSW);
// Not emulated yet: *volSW = ovolumeSW0, oNOT_SUPPORTED.
OStatus GetVolumeSwitch(OVolumeSwitch* volSW);

// ---- Level1: middleware information --------------------------------------

// Not emulated yet: oNOT_SUPPORTED.
OStatus RequireMWInfo(MWIID mwiID);
// Not emulated yet: oNOT_SUPPORTED.
OStatus CancelMWInfo(MWIID mwiID);
// Not emulated yet: *required = false, oNOT_SUPPORTED.
OStatus IsMWInfoRequired(MWIID mwiID, bool* required);

// ---- For the system only: programs must not call these -------------------

// Not emulated: oNOT_SUPPORTED, *memID = 0, *baseAddr = 0.
OStatus NewSensorFrameVectorData(size_t numSensors, MemoryRegionID* memID,
                                 OSensorFrameVectorData** baseAddr);
// Not emulated: oNOT_SUPPORTED.
OStatus DeleteSensorFrameVectorData(MemoryRegionID memID);
// Not emulated: oNOT_SUPPORTED, *memID = 0, *baseAddr = 0.
OStatus NewFbkImageVectorData(MemoryRegionID* memID, OFbkImageVectorData** baseAddr);
// Not emulated: oNOT_SUPPORTED.
OStatus DeleteFbkImageVectorData(MemoryRegionID memID);

} // namespace OPENR

#endif /* _OPENRAPI_h_DEFINED */
