// cdt_state.cpp: the FbkImageSensor's colour detection tables.
#include "cdt_state.h"

#include "../body/ers210_primitives.h"

namespace openr {
namespace image {

const char* const FBK_IMAGE_SENSOR_LOCATOR = "PRM:/r1/c1/c2/c3/i1-FbkImageSensor:F1";

OPrimitiveID FbkImageSensorID() {
    static const OPrimitiveID id = [] {
        const int index = body::FindPrimitive(body::Ers210Primitives(), FBK_IMAGE_SENSOR_LOCATOR);
        return index < 0 ? oprimitiveID_UNDEF : body::PrimitiveIDOfIndex((size_t)index);
    }();
    return id;
}

CdtState::CdtState() : m_engine(std::make_shared<const ::camera::CdtEngine>()) {}

void CdtState::Set(const ::camera::CdtTable& table, std::uint8_t channels) {
    std::lock_guard<std::mutex> lock(m_mutex);
    ::camera::CdtTable next = m_engine->Table();
    for (int channel = 0; channel < ::camera::CDT_CHANNELS; ++channel) {
        if ((channels & (1u << channel)) == 0) continue;
        for (int segment = 0; segment < ::camera::CDT_Y_SEGMENTS; ++segment) {
            next.entry[channel][segment] = table.entry[channel][segment];
        }
    }
    m_engine = std::make_shared<const ::camera::CdtEngine>(next);
}

void CdtState::Reset() {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_engine = std::make_shared<const ::camera::CdtEngine>();
}

std::shared_ptr<const ::camera::CdtEngine> CdtState::Engine() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_engine;
}

CdtState& ProcessCdt() {
    static CdtState state;
    return state;
}

}  // namespace image
}  // namespace openr
