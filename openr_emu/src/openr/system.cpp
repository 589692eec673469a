// system.cpp: the OPENR:: calls of the robot as a whole: motor power, shutdown, the boot
// condition, the power status and its observers (src/body/power.h), the robot's design, the
// memory stick's status, Fatal and the MW information calls (not emulated: they warn once
// through openr::Unsupported()).
#include <OPENR/OPENRAPI.h>

#include <cstdio>
#include <string>

#include "aperios/kernel.h"

#include "../body/power.h"
#include "openrapi_internal.h"

using openr::Unsupported;

namespace OPENR {

OStatus SetMotorPower(OPower power) {
    openr::body::ProcessPower().SetMotorPower(power == opowerON);
    return oSUCCESS;
}

OStatus Shutdown(const OBootCondition& bootCondition) {
    openr::body::ProcessPower().RequestShutdown(bootCondition);
    return oSUCCESS;
}

OStatus GetBootCondition(OBootCondition* bootCondition) {
    const char* call = "OPENR::GetBootCondition";
    if (bootCondition == NULL) return Unsupported(call, oINVALID_ARG);
    *bootCondition = OBootCondition();
    return Unsupported(call, oNOT_SUPPORTED);
}

OStatus GetPowerStatus(OPowerStatus* powerStatus) {
    if (powerStatus == NULL) return oINVALID_ARG;
    *powerStatus = openr::body::ProcessPower().Status();
    return oSUCCESS;
}

OStatus ObservePowerStatus(const OPowerStatus& notifyStatus, const OServiceEntry& entry) {
    if (!entry.IsValid()) return oINVALID_ARG;
    openr::body::ProcessPower().Observe(notifyStatus, entry);
    return oSUCCESS;
}

OStatus UnobservePowerStatus(const OServiceEntry& entry) {
    if (!entry.IsValid()) return oINVALID_ARG;
    return openr::body::ProcessPower().Unobserve(entry) ? oSUCCESS : oINVALID_ARG;
}

OStatus GetRobotDesign(char* robotDesign) {
    if (robotDesign == NULL) return oINVALID_ARG;
    const aperios::Kernel* k = aperios::ActiveKernel();
    const std::string design = k != nullptr ? k->RobotDesign() : std::string("ERS-210");
    std::snprintf(robotDesign, orobotdesignNAME_MAX + 1, "%s", design.c_str());
    return oSUCCESS;
}

OStatus GetMemoryStickStatus(OMemoryStickStatus* status) {
    const char* call = "OPENR::GetMemoryStickStatus";
    if (status == NULL) return Unsupported(call, oINVALID_ARG);
    *status = omemorystickUNDEF;
    return Unsupported(call, oNOT_SUPPORTED);
}

OStatus Fatal(OFatal fatal) { return Unsupported("OPENR::Fatal", oNOT_SUPPORTED); }

OStatus RequireMWInfo(MWIID mwiID) { return Unsupported("OPENR::RequireMWInfo", oNOT_SUPPORTED); }

OStatus CancelMWInfo(MWIID mwiID) { return Unsupported("OPENR::CancelMWInfo", oNOT_SUPPORTED); }

OStatus IsMWInfoRequired(MWIID mwiID, bool* required) {
    const char* call = "OPENR::IsMWInfoRequired";
    if (required == NULL) return Unsupported(call, oINVALID_ARG);
    *required = false;
    return Unsupported(call, oNOT_SUPPORTED);
}

}  // namespace OPENR
