// Pictures of the camera pipeline's images: the CMOS image back in RGB, and
// the paper's Fig. 5 panel (plain render | CMOS image | colour classes).
#pragma once

#include <cstdint>

#include "camera/cdt_file.h"
#include "camera/image.h"

namespace camera {

// Y, Cr, Cb (BT.601 full range, colour.h) back to RGB, clamped.
RgbImage YCrCbToRgb(const YCrCbImage& image);

// The three images of the paper's Fig. 5 side by side (3 width x height):
// the plain render, the CMOS image (Y, Cr, Cb back to RGB) and the colour
// classes of layer C (layer_c: width / 4 x height / 4 bytes, bit k = channel
// k; each pixel takes the display colour of its lowest set channel, black
// when none), each layer-C pixel drawn as a 4 x 4 block. Throws
// std::invalid_argument when the sizes disagree.
RgbImage Fig5Panel(const RgbImage& plain, const YCrCbImage& sensor, const std::uint8_t* layer_c,
                   const CdtColours& colours);

}  // namespace camera
