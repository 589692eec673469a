// cdt_state.h: the colour detection tables the ERS-210's FbkImageSensor
// holds, one set for the process.
//
// OPENR::SetCdtVectorData writes them (any object, any time); the image
// sensor reads them once per frame to mark layer C. They stay set until the
// next SetCdtVectorData: on the robot the tables live in the camera's
// hardware, not in the vector, so DeleteCdtVectorData right after Set (as
// Sony's samples do) keeps them.
#pragma once

#include <OPENR/ODataFormats.h>
#include <camera/cdt.h>

#include <cstdint>
#include <memory>
#include <mutex>

namespace openr {
namespace image {

// The locator of the ERS-210's camera, the only primitive CDT tables are for.
extern const char* const FBK_IMAGE_SENSOR_LOCATOR;

// The primitive ID OpenPrimitive gives FBK_IMAGE_SENSOR_LOCATOR.
OPrimitiveID FbkImageSensorID();

class CdtState {
public:
    CdtState();

    // Channel k (0..7) takes the 32 entries of table[k] for every k whose bit
    // (1 << k, as ocdtCHANNELk) is set in channels; the others keep theirs.
    void Set(const ::camera::CdtTable& table, std::uint8_t channels);

    // Every channel back to empty (camera::CDT_EMPTY), as at boot.
    void Reset();

    // The tables compiled for the engine: a snapshot that stays valid and
    // unchanged while the image sensor works with it, whatever Set does.
    std::shared_ptr<const ::camera::CdtEngine> Engine() const;

private:
    mutable std::mutex m_mutex;
    std::shared_ptr<const ::camera::CdtEngine> m_engine;
};

// The process's tables, shared by every object of the run as they share the
// robot's one camera.
CdtState& ProcessCdt();

}  // namespace image
}  // namespace openr
