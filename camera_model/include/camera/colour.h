// The one RGB to YCrCb conversion the camera model uses, so that the renderer's
// material colours and the camera pipeline agree on where a colour lands.
//
// BT.601 full range, offset binary chroma, as the ERS-210 delivers it:
//   Y  = 0.299 R + 0.587 G + 0.114 B
//   Cr = 128 + 0.713 (R - Y)
//   Cb = 128 + 0.564 (B - Y)
// each rounded to the nearest integer and clamped to 0..255.
#pragma once

#include <cstdint>

namespace camera {

struct YCrCb {
    std::uint8_t y = 0;
    std::uint8_t cr = 128;
    std::uint8_t cb = 128;
};

inline std::uint8_t ClampToByte(double v) {
    if (v <= 0.0) return 0;
    if (v >= 255.0) return 255;
    return static_cast<std::uint8_t>(v + 0.5);
}

inline double LumaOf(double r, double g, double b) { return 0.299 * r + 0.587 * g + 0.114 * b; }

inline YCrCb RgbToYCrCb(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    const double y = LumaOf(r, g, b);
    YCrCb out;
    out.y = ClampToByte(y);
    out.cr = ClampToByte(128.0 + 0.713 * (r - y));
    out.cb = ClampToByte(128.0 + 0.564 * (b - y));
    return out;
}

}  // namespace camera
