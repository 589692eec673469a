// The ERS-210's colour detection engine: eight channels, each a Cr/Cb box per
// Y segment, marking the pixels of layer M into layer C (88 x 72, one byte
// per pixel, bit k set when the pixel lies in channel k's box).
//
// A table entry is the longword OCdtInfo::Set packs:
//   Cb_max << 24 | Cb_min << 16 | Cr_max << 8 | Cr_min,
// Cr and Cb offset binary 0..255 (Level2 reference §4.4.1). Y is split into
// 32 segments of 8 levels, segment = Y / 8 (the SDK's util BMP.cc reads
// segment s as Y 8s..8s+7). The bounds are inclusive: a pixel matches when
// Cr_min <= Cr <= Cr_max and Cb_min <= Cb <= Cb_max. The reference gives
// "Crmax, Crmin, Cbmax and Cbmin" of a box and no more; inclusive is how
// Sony's own tool reads them (util BMP.cc SaveCDT draws the box's edges at
// Cr = Cr_min, Cr = Cr_max, Cb = Cb_min, Cb = Cb_max, inside the box).
//
// What follows from that rule: ocdtINIT (0x80808080, every bound 0x80, what
// OCdtInfo::Init fills a table with) is a box of one point, so it matches
// exactly the pixels with Cr = Cb = 0x80 (perfect grey) in that Y segment;
// Sony's tool calls such a table "no CDT" because on the real camera's
// noisy chroma next to no pixel hits it. An entry with min > max on either
// axis matches nothing; CDT_EMPTY is one. A channel no program has set
// holds CDT_EMPTY: the hardware's power-on contents are not documented, and
// an empty channel keeps its bit of layer C clear.
//
// ColorFrequency, in every layer's tag, is the number of layer-C pixels of
// the channel / 16, saturating at 255 (Level2 p.61: "pixel number/16").
#pragma once

#include <cstdint>

namespace camera {

constexpr int CDT_CHANNELS = 8;
constexpr int CDT_Y_SEGMENTS = 32;
constexpr std::uint32_t CDT_INIT = 0x80808080u;   // ocdtINIT
constexpr std::uint32_t CDT_EMPTY = 0x00ff00ffu;  // min 0xff > max 0x00: matches nothing

// One table entry as OCdtInfo::Set packs it.
constexpr std::uint32_t CdtEntry(std::uint8_t cr_max, std::uint8_t cr_min, std::uint8_t cb_max,
                                 std::uint8_t cb_min) {
    return static_cast<std::uint32_t>(cb_max) << 24 | static_cast<std::uint32_t>(cb_min) << 16 |
           static_cast<std::uint32_t>(cr_max) << 8 | static_cast<std::uint32_t>(cr_min);
}

// Whether a pixel's Cr, Cb lie in the box of entry (the rule above).
constexpr bool CdtMatches(std::uint32_t entry, std::uint8_t cr, std::uint8_t cb) {
    return (entry & 0xffu) <= cr && cr <= ((entry >> 8) & 0xffu) && ((entry >> 16) & 0xffu) <= cb &&
           cb <= ((entry >> 24) & 0xffu);
}

// The tables of all channels: entry[channel][y_segment].
struct CdtTable {
    std::uint32_t entry[CDT_CHANNELS][CDT_Y_SEGMENTS];

    // Every channel empty.
    CdtTable();
};

// The tables compiled for speed: per Y segment, for every Cr value the
// channels whose Cr range holds it, and the same for Cb; a pixel's byte of
// layer C is the AND of the two. Build one when the tables change (it costs
// about as much as detecting a few frames), then run Detect every frame.
class CdtEngine {
public:
    explicit CdtEngine(const CdtTable& table = CdtTable());

    const CdtTable& Table() const { return m_table; }

    // Marks every pixel of a layer of width x height whose rows hold `bands`
    // bands of width bytes with Y, Cr, Cb first (layer M: 88 x 72, 6 bands)
    // into layer_c (width x height bytes), and counts the pixels of each
    // channel into counts. Throws std::invalid_argument on a null pointer, a
    // size that is not positive or fewer than 3 bands.
    void Detect(const std::uint8_t* layer, int width, int height, int bands, std::uint8_t* layer_c,
                std::uint32_t counts[CDT_CHANNELS]) const;

private:
    CdtTable m_table;
    std::uint8_t m_cr_bits[CDT_Y_SEGMENTS][256];
    std::uint8_t m_cb_bits[CDT_Y_SEGMENTS][256];
};

// The ColorFrequency byte of a channel's pixel count: count / 16, at most 255.
constexpr std::uint8_t ColorFrequencyOf(std::uint32_t count) {
    return static_cast<std::uint8_t>(count / 16 > 255 ? 255 : count / 16);
}

}  // namespace camera
