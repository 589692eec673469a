// Writing an RgbImage as a PNG (8-bit RGB, zlib), to memory or to a file, for
// aibo-camera, the world monitor's camera view and for looking at what a test rendered.
#pragma once

#include <string>

#include "camera/image.h"

namespace camera {

// The PNG file of `image` as bytes, for a file or a network message; throws
// std::runtime_error for an empty image.
std::string EncodePng(const RgbImage& image);

// Writes `image` to `path`; throws std::runtime_error naming the path if it
// cannot.
void WritePng(const std::string& path, const RgbImage& image);

}  // namespace camera
