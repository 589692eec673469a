// The ERS-210's CMOS camera as pure functions on images: line exposure,
// motion blur over the shutter time, exposure, gain and white balance, lens
// distortion, vignetting, blur, element and fixed-pattern noise, and the
// conversion to Y, Cr, Cb as the camera delivers it.
//
// A CmosProfile (a read-only description, loaded from a `key = value` file
// or taken from a named preset) builds a CmosModel once: the distortion
// remap, the vignetting gain map, the per-pixel noise sigma map and the
// fixed-pattern offsets are precomputed there. Per frame the caller passes
// the camera settings the robot chose (shutter, gain, white balance) and
// the head's motion; the model keeps no per-frame state, so one model serves
// any number of frames and threads.
//
// Stage order (ARCHITECTURE.md): line exposure and motion blur on the ideal
// image -> exposure, gain, white balance -> lens distortion -> vignetting ->
// blur -> element and fixed-pattern noise -> YCrCb. Process() fuses the
// distortion with the gains and the noise with the colour conversion; the
// stage functions give the same result one at a time.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "camera/image.h"

namespace camera {

// A bad profile: the message names the file and line (or the preset) and
// what is wrong with it.
class ProfileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class Shutter { SLOW, MID, FAST };                    // 1/50, 1/100, 1/200 s
enum class Gain { LOW, MID, HIGH };                        // 0, 0, +6 dB
enum class WhiteBalance { INDOOR, FLUORESCENT, OUTDOOR };  // 2800, 4300, 7000 K

// The camera parameters a robot sets through OPrimitiveControl_CameraParam;
// the defaults are the ERS-210's power-on settings, as Sony's Model
// Information for ERS-210 (4.1.2) gives them: 4300 K, 1/100 s, 0 dB. They are
// also the settings Tekkotsu's tekkotsu.xml chooses for the ERS-2xx
// (fluorescent, mid, mid), and those the shipped colours are calibrated under.
struct CameraSettings {
    Shutter shutter = Shutter::MID;
    Gain gain = Gain::MID;
    WhiteBalance white_balance = WhiteBalance::FLUORESCENT;
};

double ShutterSeconds(Shutter shutter);
double GainFactor(Gain gain);
double WhiteBalanceKelvin(WhiteBalance white_balance);

// The head's motion during one frame, from its pose at this frame and the
// last: the camera turns at a constant rate through the frame. Positive pan
// turns the image content to the right, positive tilt moves it down.
struct FrameMotion {
    double frame_start_ms = 0.0;  // exposure time of row 0
    double pan_deg_per_ms = 0.0;
    double tilt_deg_per_ms = 0.0;
    std::uint64_t frame_index = 0;  // selects the frame's element noise
};

// Every parameter of the camera model. Values from the paper or from the
// ERS-210's data sheet where they exist; the rest are documented choices.
struct CmosProfile {
    std::string name = "full";  // the preset it started from
    // Where the profile came from, for error messages: a file and the line of
    // each key read from it; empty for a profile built in code.
    std::string source;
    std::map<std::string, int> key_lines;

    // Optics (paper Table 1). The pixel pitch follows from these: see
    // MmPerPixelX().
    double focal_mm = 2.18;
    double fov_h_deg = 57.6;
    double fov_v_deg = 47.8;
    double frame_period_ms = 40.0;  // 25 fps: row r is exposed at r * period / height

    // Lens distortion, the paper's (Halcon's division) model with k in 1/mm^2.
    bool distortion = true;
    double distortion_k = -0.0126;
    bool distortion_bilinear = true;  // false: nearest pixel

    // Vignetting: gain 1 + k2 r^2 + k4 r^4, r the distance from the centre
    // over the distance to the corner; each pixel's gain also varies by a
    // seeded normal factor of sd `vignetting_sd * r^2`.
    bool vignetting = true;
    double vignetting_k2 = -0.22;
    double vignetting_k4 = 0.0;
    double vignetting_sd = 0.02;

    // Blur: the paper's 5 x 5 Gaussian of sigma 1 at layer-H scale is sigma 2
    // with 9 taps (radius 2 sigma, as 5 x 5 at sigma 1) at sensor scale.
    bool blur = true;
    double blur_sigma_px = 2.0;
    int blur_radius_px = 4;

    // Element noise: per-pixel sigma (levels of Y), a seeded log-normal
    // spread around the mean, clamped to [0.75, 1.5] x mean and normalised to
    // the mean exactly; fixed-pattern offsets, seeded, the same every frame.
    bool noise = true;
    double noise_sigma_mean = 1.3;
    double noise_sigma_spread = 0.15;
    bool fixed_pattern = true;
    double fixed_pattern_sd = 0.8;

    // Chroma noise: the colour filter array puts one red, two green and one
    // blue photosite under each 2 x 2 quad, so the colour of a pixel is
    // sampled once per quad. Each quad draws independent normal noise per
    // photosite colour (sigmas in levels at 0 dB, the two greens averaged),
    // and its four pixels take the Cr and Cb that noise makes through the
    // BT.601 conversion: Cr = 0.713 (0.701 nR - 0.587 nG - 0.114 nB),
    // Cb = 0.564 (-0.299 nR - 0.587 nG + 0.886 nB). Y keeps the element
    // noise above. A stream of its own, seeded from `seed` and the frame.
    bool chroma_noise = true;
    double cfa_sigma_r = 2.5;
    double cfa_sigma_g = 2.5;
    double cfa_sigma_b = 3.0;

    // Line exposure: rows exposed one after another across the frame period,
    // rendered in bands whose timing error stays under `band_error_px`.
    bool line_exposure = true;
    double band_error_px = 1.0;
    int max_bands = SENSOR_HEIGHT;

    // Motion blur over the shutter time (a box blur along the motion).
    bool motion_blur = true;

    // Exposure, gain and white balance change the signal; off, the rendered
    // image is taken as the exposed one whatever the settings.
    bool exposure = true;
    double reference_shutter_s = 1.0 / 100.0;  // the shutter the colours are calibrated for
    double scene_kelvin = 4300.0;              // the field's lights

    std::uint64_t seed = 1;

    // Image-plane millimetres per pixel, from f and the angle of view.
    double MmPerPixelX() const;
    double MmPerPixelY() const;
};

// The named presets: "ideal" (a pinhole camera with a global shutter: the
// rendered image converted to YCrCb), "paper" (the paper's filter: distortion,
// vignetting, blur, element and fixed-pattern noise, line exposure; fixed
// settings), "full" (the paper's filter plus motion blur, exposure, gain and
// white balance). Throws ProfileError for another name.
CmosProfile Preset(const std::string& name);

// Reads a profile file: `key = value` lines, `#` comments; a first
// `preset = NAME` line starts from that preset. Unknown keys, bad values and
// an invalid combination throw ProfileError naming file:line.
CmosProfile LoadProfile(const std::string& path);
// The same from text; `source` names it in errors.
CmosProfile ParseProfile(const std::string& text, const std::string& source);

// The profile as a file LoadProfile reads back to the same values: a
// `preset = NAME` line, then every key (doubles with 17 significant digits),
// with the preset's name as the profile's. `header` (each line starting
// with '#' or empty) goes first.
std::string FormatProfile(const CmosProfile& profile, const std::string& header = "");

// Throws ProfileError when the profile cannot be built: among others a
// distortion k for which 1 - 4k(u^2 + v^2) < 0 somewhere on the image.
void ValidateProfile(const CmosProfile& profile);

// How a frame is cut into row bands, each rendered at one time.
struct BandPlan {
    struct Band {
        int row_begin;
        int row_end;
        double time_ms;
    };
    std::vector<Band> bands;
    double max_error_px = 0.0;  // the largest timing error of a row, in pixels
};

// render(t_ms, row_begin, row_end, out): draws the scene as it is at time
// t_ms into rows [row_begin, row_end) of `out` (already sized).
using RowRenderer = std::function<void(double, int, int, RgbImage&)>;

// Scratch images for Process(); reused across frames to avoid allocation.
struct CmosBuffers {
    RgbImage exposed, a, b;
    std::vector<std::uint8_t> pad;
};

class CmosModel {
public:
    // Validates the profile (ProfileError) and precomputes its maps.
    explicit CmosModel(const CmosProfile& profile, int width = SENSOR_WIDTH,
                       int height = SENSOR_HEIGHT);

    const CmosProfile& Profile() const { return m_profile; }
    int Width() const { return m_width; }
    int Height() const { return m_height; }

    // Focal length in pixels, and pixels per degree of head turn at the image
    // edge (where a turn moves the image most).
    double FocalPx() const { return m_focal_px; }
    double EdgePxPerDeg() const;

    // Line exposure: the bands needed to keep the timing error of every row
    // under the profile's band_error_px (one band when the head is still or
    // line exposure is off; at most max_bands, then max_error_px says what
    // the error is).
    BandPlan PlanBands(const FrameMotion& motion) const;
    // Renders the bands of PlanBands() into `out`.
    void ExposeLines(const RowRenderer& render, const FrameMotion& motion, RgbImage& out) const;
    // The same with a given number of equal bands (1..height), for studies.
    void ExposeLinesInBands(const RowRenderer& render, const FrameMotion& motion, int band_count,
                            RgbImage& out) const;

    // The motion-blur lengths (pixels) over the shutter time, horizontal and
    // vertical; clamped to the image size.
    void MotionBlurLength(const FrameMotion& motion, const CameraSettings& settings,
                          double& length_x, double& length_y) const;

    // The stages, each a pure function of its input image.
    void MotionBlur(const FrameMotion& motion, const CameraSettings& settings,
                    RgbImage& image) const;
    // Per-channel gains for exposure, gain and white balance (1 when off).
    void ChannelGains(const CameraSettings& settings, double gains[3]) const;
    void ApplyExposure(const CameraSettings& settings, RgbImage& image) const;
    void Distort(const RgbImage& ideal, RgbImage& out) const;
    void Vignette(RgbImage& image) const;
    void Blur(RgbImage& image, CmosBuffers& buffers) const;
    // Colour conversion (BT.601, full range) with the frame's element noise
    // on Y and its chroma noise on Cr and Cb.
    void ToYCrCbWithNoise(const RgbImage& image, const CameraSettings& settings,
                          std::uint64_t frame_index, YCrCbImage& out) const;

    // The stages after line exposure, fused where it pays: `exposed` is the
    // output of ExposeLines (or any image of the model's size).
    void Process(const RgbImage& exposed, const CameraSettings& settings, const FrameMotion& motion,
                 YCrCbImage& out, CmosBuffers& buffers) const;
    // A whole frame: ExposeLines then Process.
    void Frame(const RowRenderer& render, const CameraSettings& settings, const FrameMotion& motion,
               YCrCbImage& out, CmosBuffers& buffers) const;

    // The precomputed maps, for tests and tools.
    // The ideal-image position (pixels, 0.5 = centre of pixel 0) that output
    // pixel (x, y) samples.
    void SourcePosition(int x, int y, double& sx, double& sy) const;
    // Where the paper's formula puts the ideal-image point (x, y) (pixels).
    void DistortPoint(double x, double y, double& dx, double& dy) const;
    double VignettingProfile(double r) const;  // the radial gain, r in 0..1
    double VignettingGain(int x, int y) const;
    double NoiseSigma(int x, int y) const;    // levels of Y at gain 0 dB
    double FixedPattern(int x, int y) const;  // levels of Y at gain 0 dB

private:
    // MotionBlur with `scratch` for the rows the vertical pass overwrites.
    void MotionBlur(const FrameMotion& motion, const CameraSettings& settings, RgbImage& image,
                    std::vector<std::uint8_t>& scratch) const;
    void AddChromaNoise(double gain, std::uint64_t frame_index, YCrCbImage& out) const;
    void ApplyGainsAndVignetting(const RgbImage& in, const double gains[3], bool vignette,
                                 RgbImage& out) const;
    void RemapWithGains(const RgbImage& in, const double gains[3], bool vignette,
                        RgbImage& out) const;

    CmosProfile m_profile;
    int m_width;
    int m_height;
    double m_focal_px;
    double m_mm_x, m_mm_y;
    // Remap: per output pixel the source's top-left byte and the four
    // bilinear weights (Q12), plain and with the vignetting gain folded in.
    std::vector<std::int32_t> m_src_offset;
    std::vector<std::uint16_t> m_weights_plain, m_weights_vignette;
    std::vector<std::uint16_t> m_vignette_q12;   // gain * 4096
    std::vector<std::uint16_t> m_vignette3_q12;  // the same for each byte of a pixel
    std::vector<std::uint16_t> m_sigma_q8;       // sigma * 256
    std::vector<std::int16_t> m_fpn_q8;          // offset * 256
    std::vector<std::uint16_t> m_blur_weights;   // sum 256
};

}  // namespace camera
