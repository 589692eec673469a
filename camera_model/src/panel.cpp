// The pictures of panel.h.
#include "camera/panel.h"

#include <algorithm>
#include <stdexcept>

#include "camera/colour.h"

namespace camera {

RgbImage YCrCbToRgb(const YCrCbImage& image) {
    RgbImage out(image.Width(), image.Height());
    for (int y = 0; y < image.Height(); ++y) {
        std::uint8_t* row = out.Row(y);
        for (int x = 0; x < image.Width(); ++x) {
            // The inverse of colour.h's RgbToYCrCb.
            const double Y = image.y.At(x, y), cr = image.cr.At(x, y) - 128.0,
                         cb = image.cb.At(x, y) - 128.0;
            const double r = Y + 1.402 * cr, b = Y + 1.772 * cb;
            const double g = (Y - 0.299 * r - 0.114 * b) / 0.587;
            row[3 * x] = ClampToByte(r);
            row[3 * x + 1] = ClampToByte(g);
            row[3 * x + 2] = ClampToByte(b);
        }
    }
    return out;
}

RgbImage Fig5Panel(const RgbImage& plain, const YCrCbImage& sensor, const std::uint8_t* layer_c,
                   const CdtColours& colours) {
    const int w = plain.width, h = plain.height;
    if (sensor.Width() != w || sensor.Height() != h || w % 4 != 0 || h % 4 != 0 || !layer_c) {
        throw std::invalid_argument("Fig5Panel: the images' sizes disagree");
    }
    const RgbImage rgb = YCrCbToRgb(sensor);
    RgbImage panel(3 * w, h);
    for (int y = 0; y < h; ++y) {
        const std::uint8_t* src = plain.Row(y);
        std::uint8_t* row = panel.Row(y);
        std::copy(src, src + 3 * w, row);
        row += 3 * w;
        const std::uint8_t* cmos = rgb.Row(y);
        std::copy(cmos, cmos + 3 * w, row);
        row += 3 * w;
        const std::uint8_t* classes = layer_c + static_cast<std::size_t>(y / 4) * (w / 4);
        for (int x = 0; x < w; ++x) {
            const std::uint8_t bits = classes[x / 4];
            Rgb c{0, 0, 0};
            for (int k = 0; k < CDT_CHANNELS; ++k) {
                if (bits & (1u << k)) {
                    c = colours.display[k];
                    break;
                }
            }
            row[3 * x] = c.r;
            row[3 * x + 1] = c.g;
            row[3 * x + 2] = c.b;
        }
    }
    return panel;
}

}  // namespace camera
