// A synthetic scene for the camera benchmarks: what the renderer would draw
// around the camera, as a function of the head's pan angle, so that line
// exposure has something to skew without OpenGL. Green carpet below the
// horizon, coloured landmark stripes and white wall above it, an orange ball.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "camera/image.h"

namespace camera_bench {

class SyntheticScene {
public:
    SyntheticScene(int width, int height, double focal_px) : m_focal(focal_px) {
        for (int x = 0; x < width; ++x) {
            m_col_angle.push_back(std::atan((x + 0.5 - width / 2.0) / focal_px) * 180.0 / PI);
        }
        for (int y = 0; y < height; ++y) {
            m_row_angle.push_back(std::atan((y + 0.5 - height / 2.0) / focal_px) * 180.0 / PI);
        }
    }

    // The head pans at `rate` deg/ms from angle 0 at t = 0.
    double rate_deg_per_ms = 0.0;

    void operator()(double t_ms, int r0, int r1, camera::RgbImage& out) const {
        double pan = rate_deg_per_ms * t_ms;
        for (int y = r0; y < r1; ++y) {
            double el = m_row_angle[static_cast<std::size_t>(y)];
            std::uint8_t* row = out.Row(y);
            for (int x = 0; x < out.width; ++x) {
                double az = m_col_angle[static_cast<std::size_t>(x)] - pan;
                Colour(az, el, row + x * 3);
            }
        }
    }

private:
    static constexpr double PI = 3.14159265358979323846;

    static void Colour(double az, double el, std::uint8_t* rgb) {
        double bx = az - 5.0, by = el - 8.0;
        if (bx * bx + by * by < 16.0) {  // the ball, 4 deg across
            rgb[0] = 230, rgb[1] = 110, rgb[2] = 30;
        } else if (el > 3.0) {  // carpet with white lines
            bool line = std::fmod(std::abs(az) + 0.0, 20.0) < 1.0 || std::abs(el - 15.0) < 0.6;
            rgb[0] = line ? 235 : 40, rgb[1] = line ? 235 : 140, rgb[2] = line ? 235 : 60;
        } else if (el > -8.0 && std::fmod(std::abs(az), 30.0) < 6.0) {  // landmark stripes
            bool pink = el < -2.5;
            rgb[0] = pink ? 220 : 240, rgb[1] = pink ? 90 : 220, rgb[2] = pink ? 160 : 40;
        } else {  // the white wall
            rgb[0] = 200, rgb[1] = 200, rgb[2] = 195;
        }
    }

    double m_focal;
    std::vector<double> m_col_angle, m_row_angle;
};

}  // namespace camera_bench
