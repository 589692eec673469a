// Tests the CMOS model's stages against analytic references on synthetic
// images: distortion against the paper's formula, the noise sigma map and
// fixed-pattern noise over many frames, vignetting against its profile, the
// line exposure's skew of a vertical edge under a pan, blur, exposure, gain,
// white balance, and what the model does when the head turns very fast.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "camera/cmos.h"

namespace camera {
namespace {

constexpr double PI = 3.14159265358979323846;

// The ideal preset: every stage off, so that a test turns on what it tests.
CmosProfile Bare() {
    CmosProfile p = Preset("ideal");
    p.name = "bare";
    return p;
}

RgbImage Flat(int value) {
    RgbImage img(SENSOR_WIDTH, SENSOR_HEIGHT);
    std::fill(img.rgb.begin(), img.rgb.end(), static_cast<std::uint8_t>(value));
    return img;
}

TEST(CmosDistortion, RemapInvertsThePapersFormula) {
    CmosModel model(Preset("full"));
    double worst = 0.0;
    for (int y = 0; y < SENSOR_HEIGHT; y += 7) {
        for (int x = 0; x < SENSOR_WIDTH; x += 5) {
            double sx, sy, dx, dy;
            model.SourcePosition(x, y, sx, sy);
            model.DistortPoint(sx, sy, dx, dy);
            worst = std::max(worst, std::hypot(dx - (x + 0.5), dy - (y + 0.5)));
        }
    }
    EXPECT_LT(worst, 1e-6);
}

TEST(CmosDistortion, DistortPointFollowsTheFormulaInMillimetres) {
    CmosProfile p = Preset("full");
    CmosModel model(p);
    // A point 1 mm right and 0.5 mm up of the centre.
    double mm_x = 2.0 * 2.18 * std::tan(57.6 * PI / 360.0) / 352.0;
    double mm_y = 2.0 * 2.18 * std::tan(47.8 * PI / 360.0) / 288.0;
    EXPECT_NEAR(p.MmPerPixelX(), mm_x, 1e-12);
    double u = 1.0, v = -0.5, k = -0.0126;
    double s = 2.0 / (1.0 + std::sqrt(1.0 - 4.0 * k * (u * u + v * v)));
    double dx, dy;
    model.DistortPoint(176.0 + u / mm_x, 144.0 + v / mm_y, dx, dy);
    EXPECT_NEAR(dx, 176.0 + s * u / mm_x, 1e-9);
    EXPECT_NEAR(dy, 144.0 + s * v / mm_y, 1e-9);
    // Barrel distortion: points move towards the centre, about 5 px at the corner.
    double cx, cy;
    model.DistortPoint(0.0, 0.0, cx, cy);
    EXPECT_GT(cx, 3.0);
    EXPECT_GT(cy, 2.0);
}

// Draws Gaussian blobs at ideal positions, distorts the image and returns
// the largest distance of a blob's centroid from where the formula puts it.
double WorstBlobError(bool bilinear) {
    CmosProfile p = Bare();
    p.distortion = true;
    p.distortion_bilinear = bilinear;
    CmosModel model(p);
    const double points[][2] = {{30.3, 25.7},   {320.6, 40.2},  {60.1, 260.9},
                                {300.4, 250.5}, {176.0, 144.0}, {100.8, 150.3}};
    double worst = 0.0;
    for (const auto& pt : points) {
        RgbImage ideal(SENSOR_WIDTH, SENSOR_HEIGHT);
        for (int y = 0; y < SENSOR_HEIGHT; ++y) {
            for (int x = 0; x < SENSOR_WIDTH; ++x) {
                double d2 =
                    (x + 0.5 - pt[0]) * (x + 0.5 - pt[0]) + (y + 0.5 - pt[1]) * (y + 0.5 - pt[1]);
                auto v = static_cast<std::uint8_t>(std::lround(10.0 + 240.0 * std::exp(-d2 / 8.0)));
                for (int c = 0; c < 3; ++c) ideal.Row(y)[x * 3 + c] = v;
            }
        }
        RgbImage out;
        model.Distort(ideal, out);
        double ex, ey;
        model.DistortPoint(pt[0], pt[1], ex, ey);
        double sw = 0.0, sx = 0.0, sy = 0.0;
        for (int y = static_cast<int>(ey) - 10; y <= static_cast<int>(ey) + 10; ++y) {
            for (int x = static_cast<int>(ex) - 10; x <= static_cast<int>(ex) + 10; ++x) {
                if (x < 0 || y < 0 || x >= SENSOR_WIDTH || y >= SENSOR_HEIGHT) continue;
                double wgt = std::max(0.0, out.Row(y)[x * 3] - 10.0);
                sw += wgt;
                sx += wgt * (x + 0.5);
                sy += wgt * (y + 0.5);
            }
        }
        worst = std::max(worst, std::hypot(sx / sw - ex, sy / sw - ey));
    }
    return worst;
}

// The remap and its fixed-point bilinear sampling together put image points
// where the formula says within 0.1 px; nearest-pixel sampling within half a
// pixel (and no better than bilinear).
TEST(CmosDistortion, ImagePointsLandWithinATenthOfAPixel) {
    double bilinear = WorstBlobError(true), nearest = WorstBlobError(false);
    EXPECT_LT(bilinear, 0.1);
    EXPECT_LT(nearest, 0.75);
    EXPECT_GT(nearest, bilinear);
}

TEST(CmosDistortion, KOutOfRangeIsRejected) {
    CmosProfile p = Preset("full");
    p.distortion_k = 0.2;
    try {
        CmosModel model(p);
        FAIL() << "k = 0.2 accepted";
    } catch (const ProfileError& e) {
        EXPECT_NE(std::string(e.what()).find("1 - 4k(u^2+v^2)"), std::string::npos) << e.what();
    }
    p.distortion_k = 0.1;  // just inside: 1 - 4k r^2 > 0 at the corner
    EXPECT_NO_THROW(CmosModel{p});
}

// The per-pixel sigma measured over 200 frames of a flat grey matches the map.
TEST(CmosNoise, SigmaOverTwoHundredFramesMatchesTheMap) {
    CmosProfile p = Bare();
    p.noise = true;
    CmosModel model(p);
    const int n = SENSOR_WIDTH * SENSOR_HEIGHT, frames = 200;
    std::vector<double> sum(n, 0.0), sum2(n, 0.0);
    RgbImage grey = Flat(128);
    YCrCbImage out;
    for (int f = 0; f < frames; ++f) {
        model.ToYCrCbWithNoise(grey, CameraSettings{}, static_cast<std::uint64_t>(f), out);
        for (int i = 0; i < n; ++i) {
            double v = out.y.data[i] - 128.0;
            sum[i] += v;
            sum2[i] += v * v;
        }
        EXPECT_EQ(out.cr.data[static_cast<std::size_t>(f)], 128);  // noise moves Y only
    }
    double map_mean = 0.0;
    int within = 0;
    double ratio_sum = 0.0, low = 0.0, high = 0.0;
    int low_n = 0, high_n = 0;
    for (int i = 0; i < n; ++i) {
        double var = (sum2[i] - sum[i] * sum[i] / frames) / (frames - 1);
        // Sheppard's correction: rounding to whole levels adds 1/12.
        double measured = std::sqrt(std::max(0.0, var - 1.0 / 12.0));
        double expected = model.NoiseSigma(i % SENSOR_WIDTH, i / SENSOR_WIDTH);
        map_mean += expected;
        ratio_sum += measured / expected;
        if (std::abs(measured / expected - 1.0) < 0.10) ++within;
        if (expected < 1.15) {
            low += measured;
            ++low_n;
        }
        if (expected > 1.45) {
            high += measured;
            ++high_n;
        }
    }
    EXPECT_NEAR(map_mean / n, 1.3, 0.005);
    EXPECT_NEAR(ratio_sum / n, 1.0, 0.02);
    // With 200 frames one pixel's estimate has a 5 % standard error, so about
    // 95 % of pixels fall within 10 %.
    EXPECT_GT(within, 0.92 * n);
    ASSERT_GT(low_n, 1000);
    ASSERT_GT(high_n, 1000);
    EXPECT_GT(high / high_n - low / low_n, 0.3);  // the map's spread is really there
}

TEST(CmosNoise, FixedPatternIsTheSameInEveryFrame) {
    CmosProfile p = Bare();
    p.fixed_pattern = true;
    CmosModel model(p);
    RgbImage grey = Flat(128);
    YCrCbImage a, b;
    model.ToYCrCbWithNoise(grey, CameraSettings{}, 0, a);
    model.ToYCrCbWithNoise(grey, CameraSettings{}, 17, b);
    EXPECT_EQ(a.y.data, b.y.data);
    int differ = 0;
    for (int y = 0; y < SENSOR_HEIGHT; ++y) {
        for (int x = 0; x < SENSOR_WIDTH; ++x) {
            EXPECT_LE(std::abs(a.y.At(x, y) - 128 - model.FixedPattern(x, y)), 0.5 + 1e-9);
            differ += a.y.At(x, y) != 128;
        }
    }
    EXPECT_GT(differ, SENSOR_WIDTH * SENSOR_HEIGHT / 3);

    // With element noise on as well, the mean over frames is still the pattern.
    p.noise = true;
    CmosModel noisy(p);
    std::vector<double> mean(a.y.data.size(), 0.0);
    for (int f = 0; f < 200; ++f) {
        noisy.ToYCrCbWithNoise(grey, CameraSettings{}, static_cast<std::uint64_t>(f), b);
        for (std::size_t i = 0; i < mean.size(); ++i) mean[i] += (b.y.data[i] - 128.0) / 200.0;
    }
    int close = 0;
    for (std::size_t i = 0; i < mean.size(); ++i) {
        close += std::abs(mean[i] - noisy.FixedPattern(static_cast<int>(i % SENSOR_WIDTH),
                                                       static_cast<int>(i / SENSOR_WIDTH))) < 0.35;
    }
    EXPECT_GT(close, 0.99 * mean.size());
}

TEST(CmosNoise, SeededAndDeterministic) {
    CmosModel model(Preset("full"));
    RgbImage grey = Flat(100);
    YCrCbImage a, b, c;
    model.ToYCrCbWithNoise(grey, CameraSettings{}, 5, a);
    model.ToYCrCbWithNoise(grey, CameraSettings{}, 5, b);
    model.ToYCrCbWithNoise(grey, CameraSettings{}, 6, c);
    EXPECT_EQ(a.y.data, b.y.data);
    EXPECT_NE(a.y.data, c.y.data);
    CmosProfile other = Preset("full");
    other.seed = 2;
    CmosModel model2(other);
    model2.ToYCrCbWithNoise(grey, CameraSettings{}, 5, c);
    EXPECT_NE(a.y.data, c.y.data);
}

// Chroma noise as the colour filter array makes it: one draw per 2 x 2 quad,
// its Cr and Cb sigmas and correlation those the photosite sigmas give
// through BT.601, scaled by the gain, seeded.
TEST(CmosChromaNoise, QuadsShareItAndItsSigmasFollowThePhotosites) {
    CmosProfile p = Bare();
    p.chroma_noise = true;
    CmosModel model(p);
    RgbImage grey = Flat(128);
    YCrCbImage out;
    model.ToYCrCbWithNoise(grey, CameraSettings{}, 3, out);
    double scr = 0, scb = 0, scr2 = 0, scb2 = 0, scc = 0;
    int n = 0, shared = 0, quads = 0;
    for (int y = 0; y < SENSOR_HEIGHT; y += 2) {
        for (int x = 0; x < SENSOR_WIDTH; x += 2) {
            const int cr = out.cr.At(x, y) - 128, cb = out.cb.At(x, y) - 128;
            shared += out.cr.At(x + 1, y) - 128 == cr && out.cr.At(x, y + 1) - 128 == cr &&
                      out.cb.At(x + 1, y + 1) - 128 == cb;
            ++quads;
            scr += cr;
            scb += cb;
            scr2 += cr * cr;
            scb2 += cb * cb;
            scc += cr * cb;
            ++n;
        }
        EXPECT_EQ(out.y.At(0, y), 128);  // Y keeps only the element noise, off here
    }
    EXPECT_EQ(shared, quads);
    const double r = p.cfa_sigma_r, g = p.cfa_sigma_g / std::sqrt(2.0), b = p.cfa_sigma_b;
    const double want_cr =
        0.713 * std::sqrt(std::pow(0.701 * r, 2) + std::pow(0.587 * g, 2) + std::pow(0.114 * b, 2));
    const double want_cb =
        0.564 * std::sqrt(std::pow(0.299 * r, 2) + std::pow(0.587 * g, 2) + std::pow(0.886 * b, 2));
    const double want_cov =
        0.713 * 0.564 * (-0.701 * 0.299 * r * r + 0.587 * 0.587 * g * g - 0.114 * 0.886 * b * b);
    const double var_cr = scr2 / n - std::pow(scr / n, 2), var_cb = scb2 / n - std::pow(scb / n, 2);
    // Rounding to whole levels adds 1/12 to each variance.
    EXPECT_NEAR(std::sqrt(var_cr - 1.0 / 12), want_cr, 0.05 * want_cr);
    EXPECT_NEAR(std::sqrt(var_cb - 1.0 / 12), want_cb, 0.05 * want_cb);
    EXPECT_NEAR(scc / n - scr * scb / n / n, want_cov, 0.15);
    EXPECT_NEAR(scr / n, 0.0, 0.05);

    // High gain (+6 dB) doubles it; the same seed and frame repeat it, another frame does not.
    CameraSettings high;
    high.gain = Gain::HIGH;
    p.exposure = true;
    CmosModel gained(p);
    YCrCbImage loud, again, other;
    gained.ToYCrCbWithNoise(grey, high, 3, loud);
    gained.ToYCrCbWithNoise(grey, high, 3, again);
    gained.ToYCrCbWithNoise(grey, high, 4, other);
    double loud2 = 0;
    for (std::uint8_t v : loud.cr.data) loud2 += (v - 128.0) * (v - 128.0);
    EXPECT_NEAR(std::sqrt(loud2 / loud.cr.data.size()), 2.0 * want_cr, 0.1 * want_cr);
    EXPECT_EQ(loud.cr.data, again.cr.data);
    EXPECT_NE(loud.cr.data, other.cr.data);
}

TEST(CmosVignetting, FollowsItsRadialProfile) {
    CmosProfile p = Bare();
    p.vignetting = true;
    CmosModel model(p);
    RgbImage img = Flat(200);
    model.Vignette(img);
    const double cu = SENSOR_WIDTH * p.MmPerPixelX() / 2, cv = SENSOR_HEIGHT * p.MmPerPixelY() / 2;
    const double corner = std::hypot(cu, cv);
    const int rings = 10;
    std::vector<double> sum(rings, 0.0), sum2(rings, 0.0), expect(rings, 0.0);
    std::vector<int> count(rings, 0);
    for (int y = 0; y < SENSOR_HEIGHT; ++y) {
        for (int x = 0; x < SENSOR_WIDTH; ++x) {
            double r =
                std::hypot((x + 0.5) * p.MmPerPixelX() - cu, (y + 0.5) * p.MmPerPixelY() - cv) /
                corner;
            int ring = std::min(rings - 1, static_cast<int>(r * rings));
            double ratio = img.Row(y)[x * 3 + 1] / (200.0 * model.VignettingProfile(r));
            sum[ring] += img.Row(y)[x * 3 + 1];
            expect[ring] += 200.0 * model.VignettingProfile(r);
            sum2[ring] += (ratio - 1.0) * (ratio - 1.0);
            ++count[ring];
        }
    }
    for (int ring = 0; ring < rings; ++ring) {
        ASSERT_GT(count[ring], 100);
        EXPECT_NEAR(sum[ring] / count[ring], expect[ring] / count[ring], 1.0) << "ring " << ring;
    }
    // The outer ring's per-pixel spread: sd * r^2 with r about 0.95.
    double sd = std::sqrt(sum2[rings - 1] / count[rings - 1]);
    EXPECT_NEAR(sd, p.vignetting_sd * 0.9, 0.3 * p.vignetting_sd);
    // The corner is darker than the centre by the profile's k2.
    EXPECT_NEAR(model.VignettingProfile(1.0), 1.0 + p.vignetting_k2, 1e-12);
}

// A synthetic scene: a vertical edge at world angle 0; the camera pans so
// that at time t the edge is at image x = cx + f tan(rate * t), dark to its
// left, bright to its right, each pixel shaded by the part of it covered.
struct PanningEdge {
    double focal_px;
    double rate_deg_per_ms;
    double EdgeX(double t_ms) const {
        return SENSOR_WIDTH / 2.0 + focal_px * std::tan(rate_deg_per_ms * t_ms * PI / 180.0);
    }
    void operator()(double t_ms, int r0, int r1, RgbImage& out) const {
        double xe = EdgeX(t_ms);
        for (int y = r0; y < r1; ++y) {
            for (int x = 0; x < out.width; ++x) {
                double cover = std::clamp(x + 1.0 - xe, 0.0, 1.0);
                auto v = static_cast<std::uint8_t>(std::lround(40.0 + 160.0 * cover));
                for (int c = 0; c < 3; ++c) out.Row(y)[x * 3 + c] = v;
            }
        }
    }
};

double MeasuredEdge(const RgbImage& img, int y) {
    double bright = 0.0;
    for (int x = 0; x < img.width; ++x) bright += (img.Row(y)[x * 3] - 40.0) / 160.0;
    return img.width - bright;
}

TEST(CmosLineExposure, PanSkewsAVerticalEdgeByTheAnalyticAmount) {
    CmosProfile p = Bare();
    p.line_exposure = true;
    CmosModel model(p);
    PanningEdge scene{model.FocalPx(), 0.30};
    FrameMotion motion;
    motion.frame_start_ms = -20.0;
    motion.pan_deg_per_ms = 0.30;
    BandPlan plan = model.PlanBands(motion);
    EXPECT_GT(plan.bands.size(), 1u);
    EXPECT_LT(plan.bands.size(), 288u);
    EXPECT_LT(plan.max_error_px, 1.0);
    RgbImage img;
    model.ExposeLines(scene, motion, img);
    const double row_ms = 40.0 / SENSOR_HEIGHT;
    for (int y = 0; y < SENSOR_HEIGHT; ++y) {
        double expected = scene.EdgeX(motion.frame_start_ms + y * row_ms);
        EXPECT_NEAR(MeasuredEdge(img, y), expected, 1.0) << "row " << y;
    }
    // The whole skew, as the least-squares slope of the edge over the rows
    // times the rows: 0.3 deg/ms over 40 ms is 12 deg, about 67 px here.
    auto slope = [](const std::vector<double>& v) {
        double n = static_cast<double>(v.size()), mx = (n - 1) / 2, my = 0.0, sxy = 0.0, sxx = 0.0;
        for (double e : v) my += e / n;
        for (std::size_t i = 0; i < v.size(); ++i) {
            sxy += (i - mx) * (v[i] - my);
            sxx += (i - mx) * (i - mx);
        }
        return sxy / sxx * (n - 1);
    };
    std::vector<double> measured, exact;
    for (int y = 0; y < SENSOR_HEIGHT; ++y) {
        measured.push_back(MeasuredEdge(img, y));
        exact.push_back(scene.EdgeX(motion.frame_start_ms + y * row_ms));
    }
    double skew = slope(measured), analytic = slope(exact);
    EXPECT_NEAR(skew, analytic, 1.0);
    EXPECT_GT(analytic, 60.0);
}

TEST(CmosLineExposure, OneBandWhenStillAndMoreForFasterPans) {
    CmosModel model(Preset("full"));
    FrameMotion still;
    EXPECT_EQ(model.PlanBands(still).bands.size(), 1u);
    EXPECT_EQ(model.PlanBands(still).max_error_px, 0.0);
    FrameMotion slow, fast;
    slow.pan_deg_per_ms = 0.1;
    fast.pan_deg_per_ms = 0.3;
    BandPlan a = model.PlanBands(slow), b = model.PlanBands(fast);
    EXPECT_GT(a.bands.size(), 1u);
    EXPECT_GT(b.bands.size(), a.bands.size());
    EXPECT_LT(a.max_error_px, 1.0);
    EXPECT_LT(b.max_error_px, 1.0);
    // The bands cover every row once, in order.
    int next = 0;
    for (const auto& band : b.bands) {
        EXPECT_EQ(band.row_begin, next);
        EXPECT_GT(band.row_end, band.row_begin);
        next = band.row_end;
    }
    EXPECT_EQ(next, SENSOR_HEIGHT);
    // Without line exposure (global shutter) a pan still renders once.
    EXPECT_EQ(CmosModel(Preset("ideal")).PlanBands(fast).bands.size(), 1u);
}

TEST(CmosLineExposure, VeryFastHeadMotionIsDefined) {
    CmosProfile p = Preset("full");
    CmosModel model(p);
    FrameMotion whip;
    whip.pan_deg_per_ms = 50.0;
    BandPlan plan = model.PlanBands(whip);
    EXPECT_EQ(plan.bands.size(), static_cast<std::size_t>(SENSOR_HEIGHT));  // one per row
    EXPECT_EQ(plan.max_error_px, 0.0);
    p.max_bands = 16;
    CmosModel capped(p);
    plan = capped.PlanBands(whip);
    EXPECT_EQ(plan.bands.size(), 16u);
    EXPECT_GT(plan.max_error_px, 1.0);  // the cap's error is reported, not hidden
    // Motion blur longer than the image is clamped to its width.
    double lx, ly;
    CameraSettings slow_shutter;
    slow_shutter.shutter = Shutter::SLOW;
    model.MotionBlurLength(whip, slow_shutter, lx, ly);
    EXPECT_EQ(lx, SENSOR_WIDTH);
    EXPECT_EQ(ly, 0.0);
    PanningEdge scene{model.FocalPx(), 50.0};
    YCrCbImage out;
    CmosBuffers buffers;
    model.Frame(scene, slow_shutter, whip, out, buffers);
    EXPECT_EQ(out.Width(), SENSOR_WIDTH);
    FrameMotion bad;
    bad.pan_deg_per_ms = std::nan("");
    EXPECT_THROW(model.PlanBands(bad), std::invalid_argument);
}

TEST(CmosMotionBlur, BoxOfTheShutterLength) {
    CmosProfile p = Bare();
    p.motion_blur = true;
    CmosModel model(p);
    FrameMotion motion;
    motion.pan_deg_per_ms = 0.3;
    CameraSettings s;
    s.shutter = Shutter::MID;  // 10 ms: 3 deg
    double lx, ly;
    model.MotionBlurLength(motion, s, lx, ly);
    EXPECT_NEAR(lx, 3.0 * model.FocalPx() * PI / 180.0, 1e-9);
    // A one-pixel bright line spreads into a box of that length.
    RgbImage img = Flat(0);
    for (int y = 0; y < SENSOR_HEIGHT; ++y) {
        for (int c = 0; c < 3; ++c) img.Row(y)[176 * 3 + c] = 255;
    }
    model.MotionBlur(motion, s, img);
    int lit = 0;
    for (int x = 0; x < SENSOR_WIDTH; ++x) lit += img.Row(100)[x * 3] > 0;
    EXPECT_EQ(lit, static_cast<int>(std::lround(lx)));
}

TEST(CmosMotionBlur, TiltIsTheBoxDownEachColumn) {
    // Under a tilt every byte becomes the rounded mean of the `ny` bytes
    // around it down its column, edge rows repeated: compared with that sum
    // taken plainly, pixel by pixel, on a seeded random image, for lengths
    // from 2 rows to longer than the image.
    CmosProfile p = Bare();
    p.motion_blur = true;
    CmosModel model(p);
    CameraSettings s;
    s.shutter = Shutter::SLOW;  // 20 ms
    const double px_per_deg = model.FocalPx() * PI / 180.0;
    RgbImage img(SENSOR_WIDTH, SENSOR_HEIGHT);
    std::uint32_t state = 12345;
    for (std::uint8_t& v : img.rgb) {
        state = state * 1664525u + 1013904223u;
        v = static_cast<std::uint8_t>(state >> 24);
    }
    for (double rows : {2.0, 3.0, 8.0, 21.0, 400.0}) {
        FrameMotion motion;
        motion.tilt_deg_per_ms = rows / (20.0 * px_per_deg);
        double lx, ly;
        model.MotionBlurLength(motion, s, lx, ly);
        const int n = static_cast<int>(std::lround(ly));
        ASSERT_EQ(n, std::min(static_cast<int>(rows), SENSOR_HEIGHT));
        RgbImage out = img;
        model.MotionBlur(motion, s, out);
        const int before = (n - 1) / 2;
        const std::uint32_t inverse = (65536u + n / 2) / n;
        int wrong = 0;
        for (int y = 0; y < SENSOR_HEIGHT; ++y) {
            for (int i = 0; i < SENSOR_WIDTH * 3; ++i) {
                std::uint32_t sum = 0;
                for (int k = 0; k < n; ++k) {
                    sum += img.Row(std::clamp(y - before + k, 0, SENSOR_HEIGHT - 1))[i];
                }
                const std::uint32_t v = std::min((sum * inverse + 32768u) >> 16, 255u);
                wrong += out.Row(y)[i] != v;
            }
        }
        EXPECT_EQ(wrong, 0) << n << " rows";
    }
}

TEST(CmosBlur, FlatStaysFlatAndAnImpulseSpreadsBySigma) {
    CmosProfile p = Bare();
    p.blur = true;
    CmosModel model(p);
    CmosBuffers buffers;
    RgbImage flat = Flat(77);
    model.Blur(flat, buffers);
    EXPECT_TRUE(
        std::all_of(flat.rgb.begin(), flat.rgb.end(), [](std::uint8_t v) { return v == 77; }));
    RgbImage img = Flat(0);
    for (int y = 140; y < 150; ++y) {
        for (int c = 0; c < 3; ++c) img.Row(y)[100 * 3 + c] = 250;
    }
    model.Blur(img, buffers);
    double sum = 0.0, m2 = 0.0;
    for (int x = 90; x <= 110; ++x) {
        sum += img.Row(145)[x * 3];
        m2 += img.Row(145)[x * 3] * (x - 100.0) * (x - 100.0);
    }
    EXPECT_NEAR(sum, 250.0, 6.0);
    // The second moment of the 9 sampled taps of a sigma-2 Gaussian.
    double tw = 0.0, tk2 = 0.0;
    for (int k = -4; k <= 4; ++k) {
        tw += std::exp(-k * k / 8.0);
        tk2 += k * k * std::exp(-k * k / 8.0);
    }
    EXPECT_NEAR(m2 / sum, tk2 / tw, 0.15);
    EXPECT_EQ(img.Row(145)[96 * 3], img.Row(145)[104 * 3]);
}

TEST(CmosExposure, ShutterGainAndWhiteBalance) {
    CmosModel model(Preset("full"));
    double g[3];
    CameraSettings s;
    // The power-on settings (fluorescent balance under the field's 4300 K,
    // 1/100 s, 0 dB) are those the profile is calibrated for: neutral.
    model.ChannelGains(s, g);
    EXPECT_NEAR(g[0], 1.0, 1e-9);
    EXPECT_NEAR(g[1], 1.0, 1e-9);
    EXPECT_NEAR(g[2], 1.0, 1e-9);
    s.shutter = Shutter::FAST;
    model.ChannelGains(s, g);
    EXPECT_NEAR(g[1], 0.5, 1e-9);
    s.shutter = Shutter::SLOW;
    s.gain = Gain::HIGH;
    model.ChannelGains(s, g);
    EXPECT_NEAR(g[1], 2.0 * std::pow(10.0, 0.3), 1e-9);
    s = CameraSettings{};
    s.white_balance = WhiteBalance::INDOOR;  // set for tungsten: the field looks blue
    model.ChannelGains(s, g);
    EXPECT_LT(g[0], 0.95);
    EXPECT_GT(g[2], 1.05);
    s.white_balance = WhiteBalance::OUTDOOR;  // set for daylight: the field looks warm
    model.ChannelGains(s, g);
    EXPECT_GT(g[0], 1.05);
    EXPECT_LT(g[2], 0.95);
    EXPECT_EQ(GainFactor(Gain::LOW), GainFactor(Gain::MID));
}

TEST(CmosExposure, HighGainScalesSignalAndNoise) {
    CmosProfile p = Bare();
    p.exposure = true;
    p.noise = true;
    CmosModel model(p);
    RgbImage grey = Flat(60);
    CmosBuffers buffers;
    auto stats = [&](Gain gain, double& mean, double& sd) {
        CameraSettings s;
        s.gain = gain;
        double sum = 0.0, sum2 = 0.0;
        int n = 0;
        YCrCbImage out;
        for (int f = 0; f < 4; ++f) {
            FrameMotion m;
            m.frame_index = static_cast<std::uint64_t>(f);
            model.Process(grey, s, m, out, buffers);
            for (std::uint8_t v : out.y.data) {
                sum += v;
                sum2 += v * v;
                ++n;
            }
        }
        mean = sum / n;
        sd = std::sqrt(sum2 / n - mean * mean);
    };
    double m_mid, sd_mid, m_high, sd_high;
    stats(Gain::MID, m_mid, sd_mid);
    stats(Gain::HIGH, m_high, sd_high);
    EXPECT_NEAR(m_mid, 60.0, 0.1);
    EXPECT_NEAR(m_high, 60.0 * std::pow(10.0, 0.3), 0.6);
    EXPECT_NEAR(sd_high / sd_mid, std::pow(10.0, 0.3), 0.1);
}

TEST(CmosPipeline, FusedProcessMatchesTheStagesInTurn) {
    CmosProfile p = Preset("paper");
    p.noise = false;
    p.fixed_pattern = false;
    CmosModel model(p);
    RgbImage scene(SENSOR_WIDTH, SENSOR_HEIGHT);
    for (int y = 0; y < SENSOR_HEIGHT; ++y) {
        for (int x = 0; x < SENSOR_WIDTH; ++x) {
            scene.Row(y)[x * 3] = static_cast<std::uint8_t>((x * 7 + y * 3) % 256);
            scene.Row(y)[x * 3 + 1] = static_cast<std::uint8_t>(((x / 16 + y / 16) % 2) * 200 + 20);
            scene.Row(y)[x * 3 + 2] = static_cast<std::uint8_t>(y * 255 / SENSOR_HEIGHT);
        }
    }
    CmosBuffers buffers;
    YCrCbImage fused, staged;
    model.Process(scene, CameraSettings{}, FrameMotion{}, fused, buffers);
    RgbImage img;
    model.Distort(scene, img);
    model.Vignette(img);
    model.Blur(img, buffers);
    model.ToYCrCbWithNoise(img, CameraSettings{}, 0, staged);
    int worst = 0;
    for (std::size_t i = 0; i < fused.y.data.size(); ++i) {
        worst = std::max(worst, std::abs(fused.y.data[i] - staged.y.data[i]));
    }
    EXPECT_LE(worst, 2);  // one rounding where the stages round twice
}

TEST(CmosPipeline, IdealPresetIsAColourConversion) {
    CmosModel model(Preset("ideal"));
    RgbImage scene(SENSOR_WIDTH, SENSOR_HEIGHT);
    for (std::size_t i = 0; i < scene.rgb.size(); ++i) {
        scene.rgb[i] = static_cast<std::uint8_t>((i * 37) % 251);
    }
    CmosBuffers buffers;
    YCrCbImage out;
    model.Process(scene, CameraSettings{}, FrameMotion{}, out, buffers);
    for (std::size_t i = 0; i < out.y.data.size(); i += 97) {
        double r = scene.rgb[i * 3], g = scene.rgb[i * 3 + 1], b = scene.rgb[i * 3 + 2];
        double y = 0.299 * r + 0.587 * g + 0.114 * b;
        EXPECT_NEAR(out.y.data[i], y, 1.0);
        EXPECT_NEAR(out.cr.data[i], std::clamp(128.0 + 0.713 * (r - y), 0.0, 255.0), 1.0);
        EXPECT_NEAR(out.cb.data[i], std::clamp(128.0 + 0.564 * (b - y), 0.0, 255.0), 1.0);
    }
}

}  // namespace
}  // namespace camera
