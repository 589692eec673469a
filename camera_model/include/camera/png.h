// Writing an RgbImage as a PNG file (8-bit RGB, zlib), for aibo-camera and
// for looking at what a test rendered.
#pragma once

#include <string>

#include "camera/image.h"

namespace camera {

// Writes `image` to `path`; throws std::runtime_error naming the path if it
// cannot.
void WritePng(const std::string& path, const RgbImage& image);

}  // namespace camera
