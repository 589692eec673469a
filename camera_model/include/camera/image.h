// The images that flow through the camera pipeline, and the camera pose they
// are taken from. Plain values: a size and the pixels, top row first.
//
// The ERS-210's CMOS sensor is 352 x 288; the multiresolution filter turns
// its Y, Cr, Cb into the layers H (176 x 144), M (88 x 72) and L (44 x 36)
// that OFbkImageVectorData carries, and the colour detection engine gives
// layer C (88 x 72).
#pragma once

#include <cstdint>
#include <vector>

namespace camera {

constexpr int SENSOR_WIDTH = 352;
constexpr int SENSOR_HEIGHT = 288;

// Interleaved 8-bit R, G, B, as the renderer reads it back.
struct RgbImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgb;  // width * height * 3

    RgbImage() = default;
    RgbImage(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3) {}
    std::uint8_t* Row(int y) { return rgb.data() + static_cast<std::size_t>(y) * width * 3; }
    const std::uint8_t* Row(int y) const {
        return rgb.data() + static_cast<std::size_t>(y) * width * 3;
    }
};

// One 8-bit plane.
struct Plane8 {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> data;  // width * height

    Plane8() = default;
    Plane8(int w, int h) : width(w), height(h), data(static_cast<std::size_t>(w) * h) {}
    std::uint8_t& At(int x, int y) { return data[static_cast<std::size_t>(y) * width + x]; }
    std::uint8_t At(int x, int y) const { return data[static_cast<std::size_t>(y) * width + x]; }
};

// Y, Cr, Cb planes of one size, Cr and Cb offset binary (128 = no colour),
// as the camera delivers them.
struct YCrCbImage {
    Plane8 y, cr, cb;

    YCrCbImage() = default;
    YCrCbImage(int w, int h) : y(w, h), cr(w, h), cb(w, h) {}
    int Width() const { return y.width; }
    int Height() const { return y.height; }
};

// Where the camera is and where it looks, in the field frame: x and y on the
// floor (mm), z up; `rotation` is the 3 x 3 matrix M that takes camera-frame
// vectors to field-frame vectors, stored row by row (rotation[3 * r + c] is
// row r, column c), so its columns are the camera's axes in the field frame. Camera frame: x to the image's right, y down the
// image, z along the optical axis (out of the lens).
struct CameraPose {
    double position[3] = {0.0, 0.0, 0.0};
    double rotation[9] = {0, 0, 1, -1, 0, 0, 0, -1, 0};  // level, looking along field +x
};

}  // namespace camera
