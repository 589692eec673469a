// The CMOS model's stages. Images are interleaved 8-bit RGB on flat arrays;
// the inner loops use integer fixed point and no per-pixel indirection so
// that the compiler vectorises what is not a gather.
#include "camera/cmos.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "cmos_kernels.h"

namespace camera {

namespace {

constexpr double PI = 3.14159265358979323846;
constexpr int GAUSS_BITS = 12;
constexpr int GAUSS_SIZE = 1 << GAUSS_BITS;
constexpr int GAUSS_Q = 10;  // the table holds N(0,1) quantiles * 1024

std::uint64_t SplitMix(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

// A standard normal from two uniforms (Box-Muller); only for building maps.
double Normal(std::uint64_t& state) {
    double u1 = (static_cast<double>(SplitMix(state) >> 11) + 0.5) / 9007199254740992.0;
    double u2 = static_cast<double>(SplitMix(state) >> 11) / 9007199254740992.0;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * PI * u2);
}

// The 4096 mid-quantiles of N(0,1), rescaled to variance 1 exactly: a
// 12-bit index from the generator then draws a normal with one load.
const std::vector<std::int16_t>& GaussTable() {
    static const std::vector<std::int16_t> table = [] {
        std::vector<double> q(GAUSS_SIZE);
        for (int i = 0; i < GAUSS_SIZE; ++i) {
            double p = (i + 0.5) / GAUSS_SIZE;
            double lo = -10.0, hi = 10.0;
            for (int it = 0; it < 80; ++it) {
                double mid = 0.5 * (lo + hi);
                if (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            q[i] = 0.5 * (lo + hi);
        }
        double var = 0.0;
        for (double v : q) var += v * v;
        var /= GAUSS_SIZE;
        std::vector<std::int16_t> t(GAUSS_SIZE);
        for (int i = 0; i < GAUSS_SIZE; ++i) {
            t[i] = static_cast<std::int16_t>(std::lround(q[i] / std::sqrt(var) * (1 << GAUSS_Q)));
        }
        return t;
    }();
    return table;
}

// The relative colour of a black body's light (G = 1), after Tanner
// Helland's fit of the CIE data; good to a few per cent over 1000-40000 K,
// which is all white balance needs.
void KelvinRgb(double kelvin, double rgb[3]) {
    double t = kelvin / 100.0;
    double r = t <= 66.0 ? 255.0 : 329.698727446 * std::pow(t - 60.0, -0.1332047592);
    double g = t <= 66.0 ? 99.4708025861 * std::log(t) - 161.1195681661
                         : 288.1221695283 * std::pow(t - 60.0, -0.0755148492);
    double b = t >= 66.0 ? 255.0
                         : (t <= 19.0 ? 0.0 : 138.5177312231 * std::log(t - 10.0) - 305.0447927307);
    r = std::clamp(r, 1.0, 255.0);
    g = std::clamp(g, 1.0, 255.0);
    b = std::clamp(b, 1.0, 255.0);
    rgb[0] = r / g;
    rgb[1] = 1.0;
    rgb[2] = b / g;
}

// Box blur of `length` rows down every column of an interleaved image,
// edge rows repeated: a running sum per byte of the row, whole rows added and
// taken off at a time (so the loops run along the rows and vectorise).
// `source` keeps the rows before they are overwritten.
void BoxColumns(RgbImage& image, int length, std::vector<std::uint8_t>& source,
                std::vector<int>& sums) {
    const int h = image.height, row_len = image.width * 3;
    const int before = (length - 1) / 2, after = length - 1 - before;
    source.assign(image.rgb.begin(), image.rgb.end());
    auto row = [&](int y) {
        return source.data() + static_cast<std::size_t>(std::clamp(y, 0, h - 1)) * row_len;
    };
    sums.assign(static_cast<std::size_t>(row_len), 0);
    int* sum = sums.data();
    for (int k = -before; k <= after; ++k) {
        const std::uint8_t* r = row(k);
        for (int i = 0; i < row_len; ++i) sum[i] += r[i];
    }
    // Division by the length as a Q16 reciprocal: sum <= 255 * length keeps
    // sum * inverse within 32 bits.
    const std::uint32_t inverse =
        (65536u + static_cast<std::uint32_t>(length) / 2) / static_cast<std::uint32_t>(length);
    for (int y = 0; y < h; ++y) {
        std::uint8_t* out = image.Row(y);
        for (int i = 0; i < row_len; ++i) {
            std::uint32_t v = (static_cast<std::uint32_t>(sum[i]) * inverse + 32768u) >> 16;
            out[i] = static_cast<std::uint8_t>(v > 255 ? 255 : v);
        }
        if (y + 1 == h) break;
        const std::uint8_t *in = row(y + 1 + after), *gone = row(y - before);
        for (int i = 0; i < row_len; ++i) sum[i] += in[i] - gone[i];
    }
}

}  // namespace

double ShutterSeconds(Shutter shutter) {
    switch (shutter) {
        case Shutter::SLOW:
            return 1.0 / 50.0;
        case Shutter::MID:
            return 1.0 / 100.0;
        case Shutter::FAST:
            return 1.0 / 200.0;
    }
    return 1.0 / 200.0;
}

double GainFactor(Gain gain) {
    // The ERS-210's low and mid gains are both 0 dB; high is +6 dB.
    return gain == Gain::HIGH ? std::pow(10.0, 6.0 / 20.0) : 1.0;
}

double WhiteBalanceKelvin(WhiteBalance white_balance) {
    switch (white_balance) {
        case WhiteBalance::INDOOR:
            return 2800.0;
        case WhiteBalance::FLUORESCENT:
            return 4300.0;
        case WhiteBalance::OUTDOOR:
            return 7000.0;
    }
    return 4300.0;
}

CmosModel::CmosModel(const CmosProfile& profile, int width, int height)
    : m_profile(profile), m_width(width), m_height(height) {
    if (width < 2 || height < 2) throw ProfileError("camera model: image smaller than 2 x 2");
    ValidateProfile(profile);
    const int w = width, h = height;
    const std::size_t n = static_cast<std::size_t>(w) * h;
    m_mm_x = profile.MmPerPixelX() * SENSOR_WIDTH / w;
    m_mm_y = profile.MmPerPixelY() * SENSOR_HEIGHT / h;
    m_focal_px = profile.focal_mm / m_mm_x;

    // Vignetting gain, radial profile times a seeded per-pixel factor whose
    // spread grows with the distance from the centre.
    std::uint64_t rng = profile.seed * 0x2545F4914F6CDD1Dull + 1;
    m_vignette_q12.resize(n);
    double cu = w * m_mm_x / 2.0, cv = h * m_mm_y / 2.0;
    double r_corner = std::sqrt(cu * cu + cv * cv);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            double u = (x + 0.5) * m_mm_x - cu, v = (y + 0.5) * m_mm_y - cv;
            double r = std::sqrt(u * u + v * v) / r_corner;
            double g = VignettingProfile(r) * (1.0 + profile.vignetting_sd * r * r * Normal(rng));
            m_vignette_q12[static_cast<std::size_t>(y) * w + x] =
                static_cast<std::uint16_t>(std::lround(std::clamp(g, 0.0, 3.99) * 4096.0));
        }
    }

    // The remap: output pixel p of the distorted image samples the ideal
    // image where the division model puts it, u = u~ / (1 + k r~^2), the
    // exact inverse of the paper's u~ = 2u / (1 + sqrt(1 - 4k r^2)). Its four
    // bilinear weights in Q12, with and without the vignetting gain folded
    // in, each rounded so that their sum is the gain exactly.
    m_src_offset.resize(n);
    m_weights_plain.resize(n * 4);
    m_weights_vignette.resize(n * 4);
    auto weights = [&](const double f[4], int total, std::uint16_t* out) {
        int sum = 0, big = 0;
        for (int k = 0; k < 4; ++k) {
            int q = static_cast<int>(std::lround(f[k] * total));
            out[k] = static_cast<std::uint16_t>(q);
            sum += q;
            if (f[k] > f[big]) big = k;
        }
        out[big] = static_cast<std::uint16_t>(out[big] + total - sum);
    };
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            double sx, sy;
            SourcePosition(x, y, sx, sy);
            std::size_t i = static_cast<std::size_t>(y) * w + x;
            double f[4];
            if (!profile.distortion_bilinear) {
                int ix = std::clamp(static_cast<int>(std::floor(sx)), 0, w - 2);
                int iy = std::clamp(static_cast<int>(std::floor(sy)), 0, h - 2);
                int nx = std::clamp(static_cast<int>(std::floor(sx)), 0, w - 1) - ix;
                int ny = std::clamp(static_cast<int>(std::floor(sy)), 0, h - 1) - iy;
                m_src_offset[i] = (iy * w + ix) * 3;
                f[0] = f[1] = f[2] = f[3] = 0.0;
                f[ny * 2 + nx] = 1.0;
            } else {
                // Bilinear between pixel centres, edges clamped.
                double fx = std::clamp(sx - 0.5, 0.0, w - 1.0),
                       fy = std::clamp(sy - 0.5, 0.0, h - 1.0);
                int x0 = std::min(static_cast<int>(fx), w - 2),
                    y0 = std::min(static_cast<int>(fy), h - 2);
                double ax = fx - x0, ay = fy - y0;
                m_src_offset[i] = (y0 * w + x0) * 3;
                f[0] = (1 - ax) * (1 - ay);
                f[1] = ax * (1 - ay);
                f[2] = (1 - ax) * ay;
                f[3] = ax * ay;
            }
            weights(f, 4096, &m_weights_plain[i * 4]);
            weights(f, profile.vignetting ? m_vignette_q12[i] : 4096, &m_weights_vignette[i * 4]);
        }
    }
    m_vignette3_q12.resize(n * 3);
    for (std::size_t i = 0; i < n * 3; ++i) m_vignette3_q12[i] = m_vignette_q12[i / 3];

    // Element noise sigma: log-normal spread around the mean, clamped, then
    // scaled so that its mean is the profile's.
    std::vector<double> sigma(n);
    double sum = 0.0;
    for (double& s : sigma) {
        s = std::exp(profile.noise_sigma_spread * Normal(rng));
        s = std::clamp(s, 0.75, 1.5);
        sum += s;
    }
    m_sigma_q8.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        double s = sigma[i] * profile.noise_sigma_mean * static_cast<double>(n) / sum;
        s = profile.noise ? std::min(s, 100.0) : 0.0;
        m_sigma_q8[i] = static_cast<std::uint16_t>(std::lround(s * 256.0));
    }

    // Fixed pattern: half its variance per column (the column amplifiers),
    // half per pixel.
    std::vector<double> column(static_cast<std::size_t>(w));
    for (double& c : column) c = Normal(rng);
    m_fpn_q8.resize(n);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            double z = std::sqrt(0.5) * (column[static_cast<std::size_t>(x)] + Normal(rng));
            double o = profile.fixed_pattern
                           ? std::clamp(profile.fixed_pattern_sd * z, -100.0, 100.0)
                           : 0.0;
            m_fpn_q8[static_cast<std::size_t>(y) * w + x] =
                static_cast<std::int16_t>(std::lround(o * 256.0));
        }
    }

    // Blur taps, rounded to sum to 256 exactly so a flat image stays flat.
    int radius = profile.blur_radius_px;
    std::vector<double> wd(static_cast<std::size_t>(2 * radius + 1));
    double wsum = 0.0;
    for (int k = -radius; k <= radius; ++k) {
        wd[static_cast<std::size_t>(k + radius)] =
            std::exp(-0.5 * k * k / (profile.blur_sigma_px * profile.blur_sigma_px));
        wsum += wd[static_cast<std::size_t>(k + radius)];
    }
    m_blur_weights.resize(wd.size());
    int isum = 0;
    for (std::size_t k = 0; k < wd.size(); ++k) {
        m_blur_weights[k] = static_cast<std::uint16_t>(std::lround(wd[k] / wsum * 256.0));
        isum += m_blur_weights[k];
    }
    m_blur_weights[static_cast<std::size_t>(radius)] =
        static_cast<std::uint16_t>(m_blur_weights[static_cast<std::size_t>(radius)] + 256 - isum);
}

double CmosModel::EdgePxPerDeg() const {
    double half = m_width / 2.0 / m_focal_px;
    return m_focal_px * (1.0 + half * half) * PI / 180.0;
}

void CmosModel::SourcePosition(int x, int y, double& sx, double& sy) const {
    double cx = m_width / 2.0, cy = m_height / 2.0;
    if (!m_profile.distortion) {
        sx = x + 0.5;
        sy = y + 0.5;
        return;
    }
    double ut = (x + 0.5 - cx) * m_mm_x, vt = (y + 0.5 - cy) * m_mm_y;
    double scale = 1.0 / (1.0 + m_profile.distortion_k * (ut * ut + vt * vt));
    sx = ut * scale / m_mm_x + cx;
    sy = vt * scale / m_mm_y + cy;
}

void CmosModel::DistortPoint(double x, double y, double& dx, double& dy) const {
    double cx = m_width / 2.0, cy = m_height / 2.0;
    double u = (x - cx) * m_mm_x, v = (y - cy) * m_mm_y;
    double scale = 1.0;
    if (m_profile.distortion) {
        double disc = 1.0 - 4.0 * m_profile.distortion_k * (u * u + v * v);
        if (disc < 0.0) throw ProfileError("DistortPoint: point outside the model's range");
        scale = 2.0 / (1.0 + std::sqrt(disc));
    }
    dx = u * scale / m_mm_x + cx;
    dy = v * scale / m_mm_y + cy;
}

double CmosModel::VignettingProfile(double r) const {
    double r2 = r * r;
    return 1.0 + m_profile.vignetting_k2 * r2 + m_profile.vignetting_k4 * r2 * r2;
}

double CmosModel::VignettingGain(int x, int y) const {
    return m_vignette_q12[static_cast<std::size_t>(y) * m_width + x] / 4096.0;
}

double CmosModel::NoiseSigma(int x, int y) const {
    return m_sigma_q8[static_cast<std::size_t>(y) * m_width + x] / 256.0;
}

double CmosModel::FixedPattern(int x, int y) const {
    return m_fpn_q8[static_cast<std::size_t>(y) * m_width + x] / 256.0;
}

BandPlan CmosModel::PlanBands(const FrameMotion& motion) const {
    if (!std::isfinite(motion.pan_deg_per_ms) || !std::isfinite(motion.tilt_deg_per_ms)) {
        throw std::invalid_argument("camera: head rate is not a finite number");
    }
    const double row_ms = m_profile.frame_period_ms / m_height;
    double rate_px = std::hypot(motion.pan_deg_per_ms, motion.tilt_deg_per_ms) * EdgePxPerDeg();
    int bands = 1;
    if (m_profile.line_exposure && rate_px > 0.0) {
        // A band of n rows rendered at its middle row's time is at most
        // (n - 1) / 2 rows of time off.
        double rows = 2.0 * m_profile.band_error_px / (rate_px * row_ms);
        int per_band = rows >= m_height ? m_height : static_cast<int>(std::floor(rows)) + 1;
        bands = (m_height + per_band - 1) / per_band;
        bands = std::clamp(bands, 1, std::min(m_profile.max_bands, m_height));
    }
    BandPlan plan;
    int max_rows = 0;
    for (int b = 0; b < bands; ++b) {
        int r0 = b * m_height / bands, r1 = (b + 1) * m_height / bands;
        double t = motion.frame_start_ms + 0.5 * (r0 + r1 - 1) * row_ms;
        plan.bands.push_back({r0, r1, t});
        max_rows = std::max(max_rows, r1 - r0);
    }
    // A global shutter exposes every row at the middle row's time.
    plan.max_error_px = m_profile.line_exposure ? 0.5 * (max_rows - 1) * row_ms * rate_px : 0.0;
    return plan;
}

void CmosModel::ExposeLines(const RowRenderer& render, const FrameMotion& motion,
                            RgbImage& out) const {
    if (out.width != m_width || out.height != m_height) out = RgbImage(m_width, m_height);
    for (const BandPlan::Band& band : PlanBands(motion).bands) {
        render(band.time_ms, band.row_begin, band.row_end, out);
    }
}

void CmosModel::ExposeLinesInBands(const RowRenderer& render, const FrameMotion& motion,
                                   int band_count, RgbImage& out) const {
    if (out.width != m_width || out.height != m_height) out = RgbImage(m_width, m_height);
    const double row_ms = m_profile.frame_period_ms / m_height;
    int bands = std::clamp(band_count, 1, m_height);
    for (int b = 0; b < bands; ++b) {
        int r0 = b * m_height / bands, r1 = (b + 1) * m_height / bands;
        render(motion.frame_start_ms + 0.5 * (r0 + r1 - 1) * row_ms, r0, r1, out);
    }
}

void CmosModel::MotionBlurLength(const FrameMotion& motion, const CameraSettings& settings,
                                 double& length_x, double& length_y) const {
    length_x = length_y = 0.0;
    if (!m_profile.motion_blur) return;
    double shutter_ms = ShutterSeconds(settings.shutter) * 1000.0;
    double px_per_deg = m_focal_px * PI / 180.0;
    length_x = std::min(std::abs(motion.pan_deg_per_ms) * shutter_ms * px_per_deg,
                        static_cast<double>(m_width));
    length_y =
        std::min(std::abs(motion.tilt_deg_per_ms) * shutter_ms * px_per_deg * (m_mm_x / m_mm_y),
                 static_cast<double>(m_height));
}

void CmosModel::MotionBlur(const FrameMotion& motion, const CameraSettings& settings,
                           RgbImage& image) const {
    std::vector<std::uint8_t> scratch;
    MotionBlur(motion, settings, image, scratch);
}

void CmosModel::MotionBlur(const FrameMotion& motion, const CameraSettings& settings,
                           RgbImage& image, std::vector<std::uint8_t>& scratch) const {
    double lx, ly;
    MotionBlurLength(motion, settings, lx, ly);
    if (!std::isfinite(lx) || !std::isfinite(ly)) return;
    int nx = static_cast<int>(std::lround(lx)), ny = static_cast<int>(std::lround(ly));
    std::vector<int> line;
    if (nx > 1) {
        // Rows: prefix sums over the interleaved row with its edge pixels
        // repeated; each output byte is one difference of two sums.
        const int w = image.width, before = (nx - 1) / 2, after = nx - 1 - before;
        const int padded = (w + nx - 1) * 3;
        line.resize(static_cast<std::size_t>(padded + 3));
        const std::uint32_t inverse =
            (65536u + static_cast<std::uint32_t>(nx) / 2) / static_cast<std::uint32_t>(nx);
        for (int y = 0; y < image.height; ++y) {
            std::uint8_t* row = image.Row(y);
            int* sum = line.data();
            sum[0] = sum[1] = sum[2] = 0;
            int j = 0;
            for (int k = 0; k < before; ++k, j += 3) {
                for (int c = 0; c < 3; ++c) sum[j + 3 + c] = sum[j + c] + row[c];
            }
            for (int x = 0; x < w; ++x, j += 3) {
                for (int c = 0; c < 3; ++c) sum[j + 3 + c] = sum[j + c] + row[x * 3 + c];
            }
            for (int k = 0; k < after; ++k, j += 3) {
                for (int c = 0; c < 3; ++c) sum[j + 3 + c] = sum[j + c] + row[(w - 1) * 3 + c];
            }
            const int span = nx * 3;
            for (int i = 0; i < w * 3; ++i) {
                std::uint32_t v =
                    (static_cast<std::uint32_t>(sum[i + span] - sum[i]) * inverse + 32768u) >> 16;
                row[i] = static_cast<std::uint8_t>(v > 255 ? 255 : v);
            }
        }
    }
    if (ny > 1) BoxColumns(image, ny, scratch, line);
}

void CmosModel::ChannelGains(const CameraSettings& settings, double gains[3]) const {
    gains[0] = gains[1] = gains[2] = 1.0;
    if (!m_profile.exposure) return;
    double level = ShutterSeconds(settings.shutter) / m_profile.reference_shutter_s *
                   GainFactor(settings.gain);
    double scene[3], balance[3];
    KelvinRgb(m_profile.scene_kelvin, scene);
    KelvinRgb(WhiteBalanceKelvin(settings.white_balance), balance);
    for (int c = 0; c < 3; ++c) gains[c] = level * scene[c] / balance[c];
}

namespace {

// Channel gains in Q8, and whether they are all one (the default settings).
bool GainsQ8(const double gains[3], std::uint32_t q8[3]) {
    bool unit = true;
    for (int c = 0; c < 3; ++c) {
        q8[c] = static_cast<std::uint32_t>(std::lround(std::clamp(gains[c], 0.0, 15.99) * 256.0));
        unit = unit && q8[c] == 256;
    }
    return unit;
}

// dst = src * channel gains (Q8), src and dst may be the same.
void ScaleChannels(const std::uint8_t* src, std::size_t pixels, const std::uint32_t g[3],
                   std::uint8_t* dst) {
    for (std::size_t i = 0; i < pixels; ++i) {
        for (int c = 0; c < 3; ++c) {
            std::uint32_t o = (src[i * 3 + c] * g[c] + 128) >> 8;
            dst[i * 3 + c] = static_cast<std::uint8_t>(o > 255 ? 255 : o);
        }
    }
}

}  // namespace

void CmosModel::ApplyGainsAndVignetting(const RgbImage& in, const double gains[3], bool vignette,
                                        RgbImage& out) const {
    if (out.width != m_width || out.height != m_height) out = RgbImage(m_width, m_height);
    const std::size_t n = static_cast<std::size_t>(m_width) * m_height;
    std::uint32_t g[3];
    bool unit = GainsQ8(gains, g);
    const std::uint8_t* src = in.rgb.data();
    if (vignette) {
        kernels::Scale(src, m_vignette3_q12.data(), n * 3, out.rgb.data());
        src = out.rgb.data();
    }
    if (!unit) {
        ScaleChannels(src, n, g, out.rgb.data());
    } else if (src != out.rgb.data()) {
        std::memcpy(out.rgb.data(), src, n * 3);
    }
}

void CmosModel::RemapWithGains(const RgbImage& in, const double gains[3], bool vignette,
                               RgbImage& out) const {
    if (out.width != m_width || out.height != m_height) out = RgbImage(m_width, m_height);
    const std::size_t n = static_cast<std::size_t>(m_width) * m_height;
    std::uint32_t g[3];
    bool unit = GainsQ8(gains, g);
    const std::uint16_t* w = vignette ? m_weights_vignette.data() : m_weights_plain.data();
    const std::size_t stride = static_cast<std::size_t>(m_width) * 3;
#ifdef AIBO_CMOS_SSE41
    static const bool sse41 = __builtin_cpu_supports("sse4.1");
    if (sse41) {
        kernels::RemapSse41(in.rgb.data(), in.rgb.size(), stride, m_src_offset.data(), w, n, g,
                            unit, out.rgb.data());
        return;
    }
#endif
    if (unit) {
        kernels::Remap<true>(in.rgb.data(), stride, m_src_offset.data(), w, n, g, out.rgb.data());
    } else {
        kernels::Remap<false>(in.rgb.data(), stride, m_src_offset.data(), w, n, g, out.rgb.data());
    }
}

void CmosModel::ApplyExposure(const CameraSettings& settings, RgbImage& image) const {
    double gains[3];
    ChannelGains(settings, gains);
    std::uint32_t g[3];
    if (!GainsQ8(gains, g)) {
        ScaleChannels(image.rgb.data(), image.rgb.size() / 3, g, image.rgb.data());
    }
}

void CmosModel::Distort(const RgbImage& ideal, RgbImage& out) const {
    const double ones[3] = {1.0, 1.0, 1.0};
    if (!m_profile.distortion) {
        out = ideal;
        return;
    }
    RemapWithGains(ideal, ones, false, out);
}

void CmosModel::Vignette(RgbImage& image) const {
    if (!m_profile.vignetting) return;
    kernels::Scale(image.rgb.data(), m_vignette3_q12.data(), image.rgb.size(), image.rgb.data());
}

void CmosModel::Blur(RgbImage& image, CmosBuffers& buffers) const {
    if (!m_profile.blur) return;
    const int w = image.width, h = image.height, rad = m_profile.blur_radius_px;
    const int row_len = w * 3;
    RgbImage& tmp = buffers.a;
    if (tmp.width != w || tmp.height != h) tmp = RgbImage(w, h);
    const std::uint16_t* wt = m_blur_weights.data();
    // Rows: each copied into a buffer with its edge pixels repeated `rad`
    // times on either side, so the whole row takes the vectorised taps.
    std::vector<std::uint8_t>& pad = buffers.pad;
    const int margin = rad * 3;
    pad.resize(static_cast<std::size_t>(row_len + 2 * margin));
    for (int y = 0; y < h; ++y) {
        const std::uint8_t* s = image.Row(y);
        std::uint8_t* p = pad.data();
        for (int k = 0; k < rad; ++k) {
            std::memcpy(p + k * 3, s, 3);
            std::memcpy(p + margin + row_len + k * 3, s + row_len - 3, 3);
        }
        std::memcpy(p + margin, s, static_cast<std::size_t>(row_len));
        std::uint8_t* d = tmp.Row(y);
        if (rad == 4) {
            kernels::BlurTaps<4, 3>(p + margin, wt, 0, row_len, d);
            continue;
        }
        for (int i = 0; i < row_len; ++i) {
            int sum = 128;
            for (int k = -rad; k <= rad; ++k) sum += wt[k + rad] * p[margin + i + k * 3];
            d[i] = static_cast<std::uint8_t>(sum >> 8);
        }
    }
    // Columns: whole rows at a time, edge rows repeated.
    std::vector<const std::uint8_t*> rows(static_cast<std::size_t>(2 * rad + 1));
    for (int y = 0; y < h; ++y) {
        for (int k = -rad; k <= rad; ++k) {
            rows[static_cast<std::size_t>(k + rad)] = tmp.Row(std::clamp(y + k, 0, h - 1));
        }
        std::uint8_t* d = image.Row(y);
        if (rad == 4) {
            kernels::BlurColumns<4>(rows.data(), wt, row_len, d);
            continue;
        }
        for (int i = 0; i < row_len; ++i) {
            int sum = 128;
            for (int k = 0; k <= 2 * rad; ++k) sum += wt[k] * rows[static_cast<std::size_t>(k)][i];
            d[i] = static_cast<std::uint8_t>(sum >> 8);
        }
    }
}

void CmosModel::ToYCrCbWithNoise(const RgbImage& image, const CameraSettings& settings,
                                 std::uint64_t frame_index, YCrCbImage& out) const {
    const int w = image.width, h = image.height;
    if (out.Width() != w || out.Height() != h) out = YCrCbImage(w, h);
    const std::size_t n = static_cast<std::size_t>(w) * h;
    // Element noise is common to a pixel's three channels, so it moves Y
    // alone: Cr and Cb are differences from Y.
    kernels::ToYCrCb(image.rgb.data(), n, out.y.data.data(), out.cr.data.data(),
                     out.cb.data.data());
    const bool noise = m_profile.noise, fpn = m_profile.fixed_pattern;
    const int gain_q8 =
        m_profile.exposure ? static_cast<int>(std::lround(GainFactor(settings.gain) * 256.0)) : 256;
    const std::int16_t* table = GaussTable().data();
    if (m_profile.chroma_noise) AddChromaNoise(gain_q8 / 256.0, frame_index, out);
    if (!noise && !fpn) return;
    std::uint64_t state = m_profile.seed ^ (frame_index * 0xD1B54A32D192ED03ull);
    SplitMix(state);
    std::vector<std::int16_t> z(static_cast<std::size_t>(w) + 5, 0);
    for (int y = 0; y < h; ++y) {
        if (noise) {
            // Five 12-bit draws from each 64-bit word.
            for (int x = 0; x < w; x += 5) {
                std::uint64_t bits = SplitMix(state);
                for (int k = 0; k < 5; ++k) {
                    z[static_cast<std::size_t>(x + k)] =
                        table[(bits >> (k * GAUSS_BITS)) & (GAUSS_SIZE - 1)];
                }
            }
        }
        std::size_t row = static_cast<std::size_t>(y) * w;
        kernels::AddNoise(z.data(), m_sigma_q8.data() + row, m_fpn_q8.data() + row, gain_q8, w,
                          out.y.data.data() + row);
    }
}

void CmosModel::AddChromaNoise(double gain, std::uint64_t frame_index, YCrCbImage& out) const {
    // One draw per photosite colour and 2 x 2 quad (the colour filter array's
    // red, two greens and blue), through BT.601 into Cr and Cb. The table's
    // normals are Q10; the coefficients are Q16 levels per Q10 unit, so one
    // quad's Cr or Cb offset is a sum of three products and a rounding shift.
    const double q = gain * 65536.0 / static_cast<double>(1 << GAUSS_Q);
    const double sr = m_profile.cfa_sigma_r * q, sg = m_profile.cfa_sigma_g * q * 0.5,
                 sb = m_profile.cfa_sigma_b * q;
    auto fixed = [](double v) { return static_cast<std::int32_t>(std::lround(v)); };
    const std::int32_t cr_r = fixed(0.713 * 0.701 * sr), cr_g = fixed(-0.713 * 0.587 * sg),
                       cr_b = fixed(-0.713 * 0.114 * sb), cb_r = fixed(-0.564 * 0.299 * sr),
                       cb_g = fixed(-0.564 * 0.587 * sg), cb_b = fixed(0.564 * 0.886 * sb);
    const std::int16_t* table = GaussTable().data();
    std::uint64_t state = (m_profile.seed * 0x9E3779B97F4A7C15ull) ^
                          (frame_index * 0xC2B2AE3D27D4EB4Full) ^ 0x5851F42D4C957F2Dull;
    SplitMix(state);
    const int w = out.Width(), h = out.Height();
    // Per quad row: the offsets drawn (serial, the generator's order), then
    // added to both rows' pixels in a loop the compiler vectorises.
    std::vector<std::int16_t> dcr(static_cast<std::size_t>(w), 0), dcb(dcr);
    for (int y = 0; y + 1 < h; y += 2) {
        for (int x = 0; x + 1 < w; x += 2) {
            const std::uint64_t bits = SplitMix(state);
            const std::int32_t zr = table[bits & (GAUSS_SIZE - 1)];
            const std::int32_t zg = table[(bits >> GAUSS_BITS) & (GAUSS_SIZE - 1)] +
                                    table[(bits >> (2 * GAUSS_BITS)) & (GAUSS_SIZE - 1)];
            const std::int32_t zb = table[(bits >> (3 * GAUSS_BITS)) & (GAUSS_SIZE - 1)];
            const auto r =
                static_cast<std::int16_t>((cr_r * zr + cr_g * zg + cr_b * zb + (1 << 15)) >> 16);
            const auto b =
                static_cast<std::int16_t>((cb_r * zr + cb_g * zg + cb_b * zb + (1 << 15)) >> 16);
            dcr[static_cast<std::size_t>(x)] = dcr[static_cast<std::size_t>(x) + 1] = r;
            dcb[static_cast<std::size_t>(x)] = dcb[static_cast<std::size_t>(x) + 1] = b;
        }
        for (int k = 0; k < 2; ++k) {
            const std::size_t row = static_cast<std::size_t>(y + k) * w;
            kernels::AddOffsets(dcr.data(), w, out.cr.data.data() + row);
            kernels::AddOffsets(dcb.data(), w, out.cb.data.data() + row);
        }
    }
}

void CmosModel::Process(const RgbImage& exposed, const CameraSettings& settings,
                        const FrameMotion& motion, YCrCbImage& out, CmosBuffers& buffers) const {
    double lx, ly;
    MotionBlurLength(motion, settings, lx, ly);
    const RgbImage* src = &exposed;
    if (std::lround(lx) > 1 || std::lround(ly) > 1) {
        buffers.a = exposed;
        MotionBlur(motion, settings, buffers.a, buffers.pad);
        src = &buffers.a;
    }
    double gains[3];
    ChannelGains(settings, gains);
    std::uint32_t g[3];
    bool unit = GainsQ8(gains, g);
    if (m_profile.distortion) {
        RemapWithGains(*src, gains, m_profile.vignetting, buffers.b);
        src = &buffers.b;
    } else if (m_profile.vignetting || !unit || m_profile.blur) {
        ApplyGainsAndVignetting(*src, gains, m_profile.vignetting, buffers.b);
        src = &buffers.b;
    }
    if (m_profile.blur) Blur(buffers.b, buffers);
    ToYCrCbWithNoise(*src, settings, motion.frame_index, out);
}

void CmosModel::Frame(const RowRenderer& render, const CameraSettings& settings,
                      const FrameMotion& motion, YCrCbImage& out, CmosBuffers& buffers) const {
    ExposeLines(render, motion, buffers.exposed);
    Process(buffers.exposed, settings, motion, out, buffers);
}

}  // namespace camera
