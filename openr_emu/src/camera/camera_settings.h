// The camera settings a robot program chooses with OPENR::ControlPrimitive on
// the FbkImageSensor (white balance, gain, shutter speed), one set for the
// process as the robot has one camera. The image sensor reads them at every
// frame, so a change takes effect from the next image.
#pragma once

#include <OPENR/OPrimitiveControl.h>
#include <OPENR/OStatus.h>

#include <cstddef>
#include <mutex>

namespace openr {
namespace image {

struct CameraParams {
    // OPrimitiveControl_CameraParam values; the ERS-210 starts with the
    // fluorescent white balance (4300 K), mid gain (0 dB) and the mid shutter
    // (1/100 s), the defaults of Sony's Model Information for ERS-210.
    longword white_balance = ocamparamWB_FL_MODE;
    longword gain = ocamparamGAIN_MID;
    longword shutter = ocamparamSHUTTER_MID;
};

class CameraSettings {
public:
    CameraParams Get() const;
    // One camera request (oprmreqCAM_SET_WHITE_BALANCE, _GAIN,
    // _SHUTTER_SPEED); oINVALID_ARG for a missing or short parameter or a
    // value out of its range, as ControlPrimitive documents.
    OStatus Control(OPrimitiveRequest request, const void* param, std::size_t param_size);
    void Reset();

private:
    mutable std::mutex m_mutex;
    CameraParams m_params;
};

CameraSettings& ProcessCameraSettings();

}  // namespace image
}  // namespace openr
