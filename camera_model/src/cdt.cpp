// The colour detection engine (cdt.h): two lookups and an AND per pixel.
#include <camera/cdt.h>

#include <cstddef>
#include <cstring>
#include <stdexcept>

namespace camera {

CdtTable::CdtTable() {
    for (auto& channel : entry) {
        for (auto& segment : channel) segment = CDT_EMPTY;
    }
}

CdtEngine::CdtEngine(const CdtTable& table) : m_table(table) {
    std::memset(m_cr_bits, 0, sizeof(m_cr_bits));
    std::memset(m_cb_bits, 0, sizeof(m_cb_bits));
    for (int channel = 0; channel < CDT_CHANNELS; ++channel) {
        const std::uint8_t bit = static_cast<std::uint8_t>(1u << channel);
        for (int segment = 0; segment < CDT_Y_SEGMENTS; ++segment) {
            const std::uint32_t e = table.entry[channel][segment];
            const unsigned cr_min = e & 0xffu, cr_max = (e >> 8) & 0xffu;
            const unsigned cb_min = (e >> 16) & 0xffu, cb_max = (e >> 24) & 0xffu;
            // An empty range on either axis empties the box: mark neither, so
            // that the AND cannot meet a half-marked channel.
            if (cr_min > cr_max || cb_min > cb_max) continue;
            for (unsigned v = cr_min; v <= cr_max; ++v) m_cr_bits[segment][v] |= bit;
            for (unsigned v = cb_min; v <= cb_max; ++v) m_cb_bits[segment][v] |= bit;
        }
    }
}

void CdtEngine::Detect(const std::uint8_t* layer, int width, int height, int bands,
                       std::uint8_t* layer_c, std::uint32_t counts[CDT_CHANNELS]) const {
    if (layer == nullptr || layer_c == nullptr || counts == nullptr || width <= 0 || height <= 0 ||
        bands < 3) {
        throw std::invalid_argument("camera::CdtEngine::Detect: bad layer");
    }
    // A histogram of the output bytes, turned into channel counts at the end,
    // costs one increment per pixel instead of eight.
    std::uint32_t histogram[256] = {};
    const std::size_t stride = static_cast<std::size_t>(width) * bands;
    for (int y = 0; y < height; ++y) {
        const std::uint8_t* row_y = layer + static_cast<std::size_t>(y) * stride;
        const std::uint8_t* row_cr = row_y + width;
        const std::uint8_t* row_cb = row_y + 2 * width;
        std::uint8_t* out = layer_c + static_cast<std::size_t>(y) * width;
        for (int x = 0; x < width; ++x) {
            const int segment = row_y[x] >> 3;
            const std::uint8_t bits = m_cr_bits[segment][row_cr[x]] & m_cb_bits[segment][row_cb[x]];
            out[x] = bits;
            ++histogram[bits];
        }
    }
    for (int channel = 0; channel < CDT_CHANNELS; ++channel) counts[channel] = 0;
    for (unsigned value = 1; value < 256; ++value) {
        if (histogram[value] == 0) continue;
        for (int channel = 0; channel < CDT_CHANNELS; ++channel) {
            if (value & (1u << channel)) counts[channel] += histogram[value];
        }
    }
}

}  // namespace camera
