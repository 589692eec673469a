// The camera's settings, as ControlPrimitive sets them.
#include "camera_settings.h"

#include <OPENR/OSyslog.h>

namespace openr {
namespace image {

CameraParams CameraSettings::Get() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_params;
}

void CameraSettings::Reset() {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_params = CameraParams();
}

OStatus CameraSettings::Control(OPrimitiveRequest request, const void* param,
                                std::size_t param_size) {
    if (request == oprmreqCAM_AE_ON || request == oprmreqCAM_AE_OFF ||
        request == oprmreqCAM_AWB_ON || request == oprmreqCAM_AWB_OFF ||
        request == oprmreqCAM_GET_CDT_TABLE) {
        // Auto exposure and white balance are ERS-7 requests; the ERS-210
        // camera has fixed settings and the CDT table is read back nowhere.
        static bool told = false;
        if (!told) {
            told = true;
            osyslog(osyslogWARNING,
                    "OPENR::ControlPrimitive: camera request %u is not emulated yet", request);
        }
        return oINVALID_ARG;
    }
    if (param == nullptr || param_size < sizeof(OPrimitiveControl_CameraParam)) {
        return oINVALID_ARG;
    }
    longword value = static_cast<const OPrimitiveControl_CameraParam*>(param)->camparam;
    std::lock_guard<std::mutex> lock(m_mutex);
    switch (request) {
        case oprmreqCAM_SET_WHITE_BALANCE:
            if (value < ocamparamWB_INDOOR_MODE || value > ocamparamWB_FL_MODE) return oINVALID_ARG;
            m_params.white_balance = value;
            return oSUCCESS;
        case oprmreqCAM_SET_GAIN:
            if (value < ocamparamGAIN_LOW || value > ocamparamGAIN_HIGH) return oINVALID_ARG;
            m_params.gain = value;
            return oSUCCESS;
        case oprmreqCAM_SET_SHUTTER_SPEED:
            if (value < ocamparamSHUTTER_SLOW || value > ocamparamSHUTTER_FAST) return oINVALID_ARG;
            m_params.shutter = value;
            return oSUCCESS;
        default:
            return oINVALID_ARG;
    }
}

CameraSettings& ProcessCameraSettings() {
    static CameraSettings settings;
    return settings;
}

}  // namespace image
}  // namespace openr
