// Colour segmentation by table look-up, the first stage of CMVision (Bruce,
// Balch and Veloso, "Fast and inexpensive color image segmentation for
// interactive robots", IROS 2000), as the ERS-210's vision code ran it on
// layer H: each pixel's Y, Cr and Cb, cut to 4, 6 and 6 bits, index a table
// of 64 KiB that holds the pixel's colour class. Written here from the paper's
// description, for the CPU factor's calibration (bench/segment_bench.cpp).
#pragma once

#include <cstdint>

namespace bench {

constexpr int SEGMENT_Y_BITS = 4;
constexpr int SEGMENT_C_BITS = 6;
constexpr int SEGMENT_TABLE_SIZE = 1 << (SEGMENT_Y_BITS + 2 * SEGMENT_C_BITS);

// Writes the colour class of each pixel of a width x height layer into
// classes (width * height bytes, row after row). A layer's row is its bands
// side by side, Y then Cr then Cb (the OPEN-R layout), row_bytes apart.
inline void SegmentLayer(const std::uint8_t* layer, int width, int height, int row_bytes,
                         const std::uint8_t* table, std::uint8_t* classes) {
    constexpr int Y_MASK = (0xFF << (8 - SEGMENT_Y_BITS)) & 0xFF;
    constexpr int C_MASK = (0xFF << (8 - SEGMENT_C_BITS)) & 0xFF;
    for (int row = 0; row < height; ++row) {
        const std::uint8_t* y = layer + row * row_bytes;
        const std::uint8_t* cr = y + width;
        const std::uint8_t* cb = cr + width;
        std::uint8_t* out = classes + row * width;
        for (int x = 0; x < width; ++x) {
            // Each channel's top bits masked where they lie and moved into
            // their field of the index (g++ keeps this in 32-bit registers).
            const int index = (y[x] & Y_MASK) << (2 * SEGMENT_C_BITS - (8 - SEGMENT_Y_BITS)) |
                              (cr[x] & C_MASK) << (SEGMENT_C_BITS - (8 - SEGMENT_C_BITS)) |
                              cb[x] >> (8 - SEGMENT_C_BITS);
            out[x] = table[index];
        }
    }
}

}  // namespace bench
