// Tests the JPEGs of real ERS-210 tools (camera_lab/jpeg.h through camera_lab/tool_images.h
// and aibo-import-images): libjpeg's YCbCr to RGB conversion is inverted exactly where no
// channel clipped; W3AIBO's layer H (176 x 144) and rebuilt (352 x 288) JPEGs, made here
// with OpenCV's encoder, come into a log's image vectors within JPEG's loss of the Y, Cb,
// Cr they hold; Tekkotsu's LogNode JPEGs come in at their logged times; the same files
// make an image set for aibo-calibrate and aibo-compare; a truncated or corrupt JPEG or
// one of another size is refused naming the file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "camera_lab/image_set.h"
#include "camera_lab/jpeg.h"
#include "camera_lab/tool_images.h"
#include "import_images.h"
#include "integration/robot_run.h"
#include "sense_log/log.h"

namespace {

namespace fs = std::filesystem;

int Clamp(double v) { return std::clamp(static_cast<int>(std::floor(v + 0.5)), 0, 255); }

// A picture with smooth colour ramps and sharp coloured patches, in RGB.
camera::RgbImage Picture(int width, int height, int seed) {
    camera::RgbImage rgb(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            std::uint8_t* p = rgb.rgb.data() + 3 * (static_cast<std::size_t>(y) * width + x);
            p[0] = static_cast<std::uint8_t>(60 + (130 * x) / width + seed);
            p[1] = static_cast<std::uint8_t>(50 + (120 * y) / height);
            p[2] = static_cast<std::uint8_t>(170 - (100 * x) / width);
            // A pink ball and a blue goal, edges on no 8 x 8 block's border.
            const int dx = x - width / 3, dy = y - height / 2;
            if (dx * dx + dy * dy < (width / 8) * (width / 8)) {
                p[0] = 230, p[1] = 90, p[2] = 160;
            }
            if (x > 2 * width / 3 + 3 && y > height / 5 + 3 && y < height / 2) {
                p[0] = 40, p[1] = 90, p[2] = 200;
            }
        }
    }
    return rgb;
}

// What a JFIF encoder stores for an RGB picture: its Y, Cb, Cr by JFIF's formula,
// which is what W3AIBO's and Tekkotsu's components are to the reader.
camera::YCrCbImage JfifComponents(const camera::RgbImage& rgb) {
    camera::YCrCbImage out(rgb.width, rgb.height);
    for (std::size_t i = 0; i < out.y.data.size(); ++i) {
        const double r = rgb.rgb[3 * i], g = rgb.rgb[3 * i + 1], b = rgb.rgb[3 * i + 2];
        const double y = 0.299 * r + 0.587 * g + 0.114 * b;
        out.y.data[i] = static_cast<std::uint8_t>(Clamp(y));
        out.cb.data[i] = static_cast<std::uint8_t>(Clamp(128 + (b - y) / 1.772));
        out.cr.data[i] = static_cast<std::uint8_t>(Clamp(128 + (r - y) / 1.402));
    }
    return out;
}

std::string EncodeJpeg(const camera::RgbImage& rgb, int quality) {
    cv::Mat bgr(rgb.height, rgb.width, CV_8UC3);
    for (int y = 0; y < rgb.height; ++y) {
        for (int x = 0; x < rgb.width; ++x) {
            const std::uint8_t* p =
                rgb.rgb.data() + 3 * (static_cast<std::size_t>(y) * rgb.width + x);
            bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(p[2], p[1], p[0]);
        }
    }
    std::vector<unsigned char> out;
    EXPECT_TRUE(cv::imencode(".jpg", bgr, out, {cv::IMWRITE_JPEG_QUALITY, quality}));
    return std::string(out.begin(), out.end());
}

std::string EncodeGreyJpeg(const camera::Plane8& plane) {
    const cv::Mat grey(plane.height, plane.width, CV_8U,
                       const_cast<std::uint8_t*>(plane.data.data()));
    std::vector<unsigned char> out;
    EXPECT_TRUE(cv::imencode(".jpg", grey, out, {cv::IMWRITE_JPEG_QUALITY, 90}));
    return std::string(out.begin(), out.end());
}

struct Difference {
    double mean = 0;
    int worst = 0;
    double within_4 = 0;  // the fraction of pixels within 4 levels
};

// Over the planes, rows [0, rows) (all where rows < 0).
Difference Compare(const camera::Plane8& a, const camera::Plane8& b, int rows = -1) {
    Difference d;
    const std::size_t n = rows < 0 ? a.data.size() : static_cast<std::size_t>(rows) * a.width;
    for (std::size_t i = 0; i < n; ++i) {
        const int e = std::abs(int(a.data[i]) - int(b.data[i]));
        d.mean += e;
        d.worst = std::max(d.worst, e);
        d.within_4 += e <= 4;
    }
    d.mean /= static_cast<double>(n);
    d.within_4 /= static_cast<double>(n);
    return d;
}

// JPEG's loss at quality 90 on this picture: about a level on average; more at the
// patches' edges, most for chroma subsampled 2 x 2, where a block across an edge takes
// the mean of both sides.
void ExpectWithinJpegLoss(const camera::YCrCbImage& got, const camera::YCrCbImage& want,
                          const std::string& what, int rows = -1) {
    const Difference y = Compare(got.y, want.y, rows), cr = Compare(got.cr, want.cr, rows),
                     cb = Compare(got.cb, want.cb, rows);
    EXPECT_LT(y.mean, 1.5) << what;
    EXPECT_LT(cr.mean, 1.5) << what;
    EXPECT_LT(cb.mean, 1.5) << what;
    EXPECT_LE(y.worst, 20) << what;
    EXPECT_GT(std::min({y.within_4, cr.within_4, cb.within_4}), 0.95) << what;
}

class Jpeg : public ::testing::Test {
protected:
    void SetUp() override { scratch = aibo_test::ScratchDir("jpeg"); }
    void TearDown() override { fs::remove_all(scratch); }
    fs::path scratch;
};

// libjpeg's conversion, the fixed-point rounding it uses (jdcolor.c), each channel clipped.
TEST(JpegColour, LibjpegsRgbInvertsToTheComponents) {
    int exact = 0, one_clipped = 0;
    for (int y : {16, 60, 128, 200, 240}) {
        for (int cb = 0; cb < 256; cb += 3) {
            for (int cr = 0; cr < 256; cr += 3) {
                const int r = Clamp(y + 1.402 * (cr - 128));
                const int g = Clamp(y - 0.34414 * (cb - 128) - 0.71414 * (cr - 128));
                const int b = Clamp(y + 1.772 * (cb - 128));
                const camera_lab::CrCb back = camera_lab::CrCbFromJfifRgb(y, r, g, b);
                const bool r_ok = r > 0 && r<255, g_ok = g> 0 && g<255, b_ok = b> 0 && b < 255;
                if (r_ok && g_ok && b_ok) {
                    ++exact;
                    ASSERT_EQ(back.cr, cr) << y << " " << cb << " " << cr;
                    ASSERT_EQ(back.cb, cb) << y << " " << cb << " " << cr;
                } else if (g_ok && r_ok != b_ok) {
                    ++one_clipped;
                    ASSERT_LE(std::abs(back.cr - cr), 1) << y << " " << cb << " " << cr;
                    ASSERT_LE(std::abs(back.cb - cb), 2) << y << " " << cb << " " << cr;
                }
            }
        }
    }
    EXPECT_GT(exact, 1000);
    EXPECT_GT(one_clipped, 1000);
}

// W3AIBO's layer H JPEG: into a log through aibo-import-images, the image vector's
// layer H within JPEG's loss of the components the file holds.
TEST_F(Jpeg, W3aiboLayerHComesIntoTheLogWithinJpegsLoss) {
    const camera::RgbImage picture = Picture(176, 144, 0);
    const camera::YCrCbImage want = JfifComponents(picture);
    const fs::path file = scratch / "layerh.jpg";
    aibo_test::WriteFile(file, EncodeJpeg(picture, 90));
    std::vector<std::string> notes;
    const auto images =
        camera_lab::ReadToolImages(file.string(), camera_lab::ToolImageOptions(), &notes);
    ASSERT_EQ(images.size(), 1u);
    EXPECT_EQ(images[0].time_us, -1);
    ExpectWithinJpegLoss(camera_lab::ToLayerH(images[0].sensor, "h"), want, "read");
    // Read as the components, the pink ball's Cr stays pink: JFIF's Cr of (230, 90, 160).
    const camera::YCrCbImage h = camera_lab::ToLayerH(images[0].sensor, "h");
    EXPECT_NEAR(h.cr.At(176 / 3, 72), want.cr.At(176 / 3, 72), 2);
    EXPECT_GT(h.cr.At(176 / 3, 72), 170);

    const fs::path log = scratch / "w3aibo.slog";
    const auto r = camera_lab_test::ImportImages(file, log, scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // Layer H of the log's image vector as aibo-compare reads it.
    const camera_lab::ImageSet logged =
        camera_lab::ImageSetFromLog(log.string(), camera_lab::LogLayer::LAYER_H);
    ASSERT_EQ(logged.frames.size(), 1u);
    // All rows but the last, whose first pixels are the tag's.
    ExpectWithinJpegLoss(logged.frames[0], want, "logged", 143);
}

// W3AIBO's rebuilt image (/layerhr): 352 x 288, chroma subsampled 2 x 2 as its libjpeg
// defaults do; the image set aibo-calibrate and aibo-compare read is the same.
TEST_F(Jpeg, W3aiboRebuiltImageMakesAnImageSet) {
    const fs::path dir = scratch / "w3aibo";
    fs::create_directories(dir);
    std::vector<camera::YCrCbImage> want;
    for (int i = 0; i < 2; ++i) {
        const camera::RgbImage picture = Picture(352, 288, 5 * i);
        want.push_back(JfifComponents(picture));
        aibo_test::WriteFile(dir / ("layerhr" + std::to_string(i) + ".jpg"),
                             EncodeJpeg(picture, 90));
    }
    const camera_lab::ImageSet set = camera_lab::LoadImageSet(dir.string());
    ASSERT_EQ(set.frames.size(), 2u);
    EXPECT_EQ(set.Width(), 352);
    EXPECT_EQ(set.Height(), 288);
    for (int i = 0; i < 2; ++i) {
        ExpectWithinJpegLoss(set.frames[static_cast<std::size_t>(i)],
                             want[static_cast<std::size_t>(i)],
                             set.names[static_cast<std::size_t>(i)]);
    }
}

// A Tekkotsu LogNode folder of JPEGs (compression "jpeg"): at their logged times; a
// one-channel JPEG comes in as Y with Cr = Cb = 128, and says so.
TEST_F(Jpeg, TekkotsuJpegLogComesInAtItsTimes) {
    const fs::path dir = scratch / "log001";
    fs::create_directories(dir);
    const int times[] = {100, 133, 166};
    std::string index;
    std::vector<camera::YCrCbImage> want;
    for (int i = 0; i < 3; ++i) {
        const camera::RgbImage picture = Picture(176, 144, 10 * i);
        want.push_back(JfifComponents(picture));
        char name[32];
        std::snprintf(name, sizeof name, "log%06d.jpg", times[i]);
        aibo_test::WriteFile(dir / name,
                             i < 2 ? EncodeJpeg(picture, 90) : EncodeGreyJpeg(want.back().y));
        index += std::string(name) + "\t" + std::to_string(i) + "\t" + std::to_string(i) + "\t" +
                 std::to_string(times[i]) + "\n";
    }
    aibo_test::WriteFile(dir / "log.txt", index);
    std::vector<std::string> notes;
    const auto images =
        camera_lab::ReadToolImages(dir.string(), camera_lab::ToolImageOptions(), &notes);
    ASSERT_EQ(images.size(), 3u);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(images[static_cast<std::size_t>(i)].time_us, times[i] * 1000);
    }
    ExpectWithinJpegLoss(camera_lab::ToLayerH(images[0].sensor, "h"), want[0], "first");
    const camera::YCrCbImage grey = camera_lab::ToLayerH(images[2].sensor, "h");
    EXPECT_LT(Compare(grey.y, want[2].y).mean, 1.5);
    EXPECT_TRUE(std::all_of(grey.cr.data.begin(), grey.cr.data.end(),
                            [](std::uint8_t v) { return v == 128; }));
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("1 one-channel JPEG(s) read as Y with Cr = Cb = 128"),
              std::string::npos)
        << notes[0];

    const fs::path log = scratch / "tekkotsu.slog";
    const auto r = camera_lab_test::ImportImages(dir, log, scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(camera_lab_test::ImageTimes(log), (std::vector<std::int64_t>{0, 33000, 66000}));
}

// A JPEG cut short, one with garbage after its start, one of another size.
TEST_F(Jpeg, BadJpegsAreRefusedNamingTheFile) {
    const std::string whole = EncodeJpeg(Picture(176, 144, 0), 90);
    const auto refused = [&](const std::string& file, const std::string& bytes) {
        const fs::path path = scratch / file;
        aibo_test::WriteFile(path, bytes);
        std::vector<std::string> notes;
        try {
            camera_lab::ReadToolImages(path.string(), camera_lab::ToolImageOptions(), &notes);
        } catch (const camera_lab::InputError& e) {
            return std::string(e.what());
        }
        return std::string("read");
    };
    const std::size_t half = whole.size() / 2;
    EXPECT_EQ(refused("cut.jpg", whole.substr(0, half)),
              (scratch / "cut.jpg").string() + ": byte " + std::to_string(half) +
                  ": the file ends before the JPEG's end of image (FF D9): truncated");
    // Cut just before its last two bytes, the end of image marker.
    EXPECT_NE(refused("end.jpg", whole.substr(0, whole.size() - 2)).find("end.jpg: byte"),
              std::string::npos);
    EXPECT_EQ(refused("junk.jpg", whole.substr(0, 2) + "\x12\x34" + whole.substr(2)),
              (scratch / "junk.jpg").string() + ": byte 2: expected a marker (FF xx), found 12");
    EXPECT_EQ(
        refused("small.jpg", EncodeJpeg(Picture(160, 120, 0), 90)),
        (scratch / "small.jpg").string() + ": expected 352 x 288 or 176 x 144, found 160 x 120");

    // aibo-import-images: exit status 2, the file named.
    const auto r =
        camera_lab_test::ImportImages(scratch / "cut.jpg", scratch / "cut.slog", scratch);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("cut.jpg: byte " + std::to_string(half) + ": the file ends before"),
              std::string::npos)
        << r.err;
}

}  // namespace
