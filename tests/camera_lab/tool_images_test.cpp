// Tests the images of real ERS-210 tools (camera_lab/tool_images.h, aibo-import-images):
// Sony's ImageObserver/ImageCapture layer H dumps come into a log's image vectors byte for
// byte, their BMPs (24-bit, bottom-up, the samples' own colour formula) within a level or
// two, the layer M and L dumps and BMPs beside a layer H dump are left out; Tekkotsu's
// LogNode folders come in at their logged times with Y, Cb, Cr from the PNG's channels;
// BMP files decode (padding, bottom-up and top-down, palettes); and bad input names the
// file (and the index's line) and what was expected.
#include <gtest/gtest.h>

#include <OPENR/ODataFormats.h>
#include <camera/cmos.h>
#include <camera/image_file.h>
#include <camera/multires.h>
#include <camera/png.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "camera_lab/image_set.h"
#include "camera_lab/round_trip.h"
#include "camera_lab/tool_images.h"
#include "import_images.h"
#include "integration/robot_run.h"
#include "sense_log/log.h"

namespace {

namespace fs = std::filesystem;

void PutU32(std::string& b, std::uint32_t v) {
    for (int k = 0; k < 4; ++k) b.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}
void PutU16(std::string& b, std::uint32_t v) {
    b.push_back(static_cast<char>(v & 0xff));
    b.push_back(static_cast<char>((v >> 8) & 0xff));
}

// A 24-bit BMP (bottom-up unless top_down), or 8-bit with a grey palette.
std::string Bmp(const camera::RgbImage& image, bool top_down, int bits = 24) {
    const std::size_t row = (static_cast<std::size_t>(image.width) * (bits / 8) + 3) / 4 * 4;
    const std::uint32_t palette = bits == 8 ? 256 * 4 : 0;
    std::string b = "BM";
    PutU32(b, static_cast<std::uint32_t>(54 + palette + row * image.height));
    PutU32(b, 0);
    PutU32(b, 54 + palette);
    PutU32(b, 40);
    PutU32(b, static_cast<std::uint32_t>(image.width));
    PutU32(b, static_cast<std::uint32_t>(top_down ? -image.height : image.height));
    PutU16(b, 1);
    PutU16(b, static_cast<std::uint32_t>(bits));
    for (int k = 0; k < 6; ++k) PutU32(b, 0);
    for (std::uint32_t i = 0; i < palette / 4; ++i) {
        for (int k = 0; k < 3; ++k) b.push_back(static_cast<char>(i));
        b.push_back(0);
    }
    for (int y = 0; y < image.height; ++y) {
        const int src = top_down ? y : image.height - 1 - y;
        std::string r;
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.Row(src) + 3 * x;
            if (bits == 8) {
                r.push_back(static_cast<char>(p[0]));
            } else {
                r.push_back(static_cast<char>(p[2]));
                r.push_back(static_cast<char>(p[1]));
                r.push_back(static_cast<char>(p[0]));
            }
        }
        r.resize(row, '\0');
        b += r;
    }
    return b;
}

// The conversion Sony's samples write their BMPs with (tool_images.h), each channel
// truncated.
camera::RgbImage SonyBmpColours(const camera::YCrCbImage& image) {
    camera::RgbImage rgb(image.Width(), image.Height());
    const double k = 255.0 / 128.0;
    auto byte = [](double v) { return static_cast<std::uint8_t>(v < 0 ? 0 : v > 255 ? 255 : v); };
    for (std::size_t i = 0; i < image.y.data.size(); ++i) {
        const double y = image.y.data[i], cr = image.cr.data[i] - 128.0,
                     cb = image.cb.data[i] - 128.0;
        rgb.rgb[3 * i] = byte(y + k * cr);
        rgb.rgb[3 * i + 1] = byte(y - 0.51 * k * cr - 0.19 * k * cb);
        rgb.rgb[3 * i + 2] = byte(y + k * cb);
    }
    return rgb;
}

std::vector<std::uint8_t> LayerH(const camera::YCrCbImage& sensor) {
    std::vector<std::uint8_t> h(camera::MultiresLayerBytes(176, 144)),
        m(camera::MultiresLayerBytes(88, 72)), l(camera::MultiresLayerBytes(44, 36));
    camera::MultiresFilter(sensor, h.data(), m.data(), l.data());
    return h;
}

camera::YCrCbImage Frame(std::uint64_t index) {
    const camera::CmosModel model(camera::Preset("full"));
    // A checkerboard in colour-ish greys: edges for the high-pass bands.
    return camera_lab::RenderThroughModel(
               model, camera_lab::Checkerboard(352, 288, 24, 3, 7, 60, 190), 1, index, "board")
        .frames[0];
}

class ToolImages : public ::testing::Test {
protected:
    void SetUp() override { scratch = aibo_test::ScratchDir("tool-images"); }
    void TearDown() override { fs::remove_all(scratch); }
    fs::path scratch;
};

TEST_F(ToolImages, BmpDecodesPaddedRowsBothWaysUpAndPalettes) {
    camera::RgbImage image(5, 3);
    for (std::size_t i = 0; i < image.rgb.size(); ++i)
        image.rgb[i] = static_cast<std::uint8_t>(i * 7);
    for (bool top_down : {false, true}) {
        const camera::RgbImage back = camera::DecodeImage(Bmp(image, top_down), "x.bmp");
        EXPECT_EQ(back.width, 5);
        EXPECT_EQ(back.height, 3);
        EXPECT_EQ(back.rgb, image.rgb) << "top down " << top_down;
    }
    camera::RgbImage grey(6, 2);
    for (int i = 0; i < 12; ++i) {
        for (int k = 0; k < 3; ++k)
            grey.rgb[static_cast<std::size_t>(3 * i + k)] = static_cast<std::uint8_t>(20 * i);
    }
    EXPECT_EQ(camera::DecodeImage(Bmp(grey, false, 8), "g.bmp").rgb, grey.rgb);
    const std::string cut = Bmp(image, false).substr(0, 60);
    try {
        camera::DecodeImage(cut, "cut.bmp");
        ADD_FAILURE() << "a cut BMP was read";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()),
                  "cut.bmp: byte 54: expected 48 bytes of pixels, the file ends sooner");
    }
}

// ImageCapture's files for one picture: layer H's raw dump comes in exactly, and the
// BMP and the M and L dumps beside it are left out.
TEST_F(ToolImages, SonyLayerHDumpComesIntoTheLogByteForByte) {
    const camera::YCrCbImage sensor = Frame(3);
    const std::vector<std::uint8_t> h = LayerH(sensor);
    const fs::path dir = scratch / "capture";
    fs::create_directories(dir);
    aibo_test::WriteFile(dir / "LAYH0000.RAW", std::string(h.begin(), h.end()));
    aibo_test::WriteFile(dir / "LAYM0000.RAW", std::string(6 * 88 * 72, '\x80'));
    aibo_test::WriteFile(dir / "LAYL0000.RAW", std::string(6 * 44 * 36, '\x80'));
    camera::YCrCbImage h_planes = camera::LayerPlanes(h.data(), 176, 144);
    aibo_test::WriteFile(dir / "RGBH0000.BMP", Bmp(SonyBmpColours(h_planes), false));
    std::vector<std::string> notes;
    const std::vector<camera_lab::ToolImage> images =
        camera_lab::ReadToolImages(dir.string(), camera_lab::ToolImageOptions(), &notes);
    ASSERT_EQ(images.size(), 1u);
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("1 BMP(s) and 2 other layers' dump(s) beside them left out"),
              std::string::npos)
        << notes[0];
    // Six bands rebuild the sensor's Y within 1 level.
    int worst = 0;
    for (std::size_t i = 0; i < sensor.y.data.size(); ++i) {
        worst = std::max(worst, std::abs(int(images[0].sensor.y.data[i]) - int(sensor.y.data[i])));
    }
    EXPECT_LE(worst, 1);

    const fs::path log = scratch / "capture.slog";
    const auto r = camera_lab_test::ImportImages(dir, log, scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("left out"), std::string::npos) << r.err;
    sense_log::Reader reader;
    std::string error, payload;
    ASSERT_TRUE(reader.Open(log.string(), &error)) << error;
    const long at = reader.Find(sense_log::KIND_IMAGE);
    ASSERT_GE(at, 0);
    ASSERT_TRUE(reader.Read(static_cast<std::size_t>(at), &payload, &error)) << error;
    auto* vector = reinterpret_cast<OFbkImageVectorData*>(payload.data());
    const std::uint8_t* logged = vector->GetData(ofbkimageLAYER_H);
    // Every byte of layer H but the tag at the start of the last row.
    const std::size_t tag_row = static_cast<std::size_t>(143) * 6 * 176;
    for (std::size_t i = 0; i < h.size(); ++i) {
        if (i >= tag_row && i < tag_row + camera::TAG_BYTES) continue;
        ASSERT_EQ(logged[i], h[i]) << "byte " << i;
    }
}

TEST_F(ToolImages, SonyThreeBandDumpAndBmpsComeInAtLayerHsPixels) {
    const camera::YCrCbImage sensor = Frame(4);
    const std::vector<std::uint8_t> h = LayerH(sensor);
    const camera::YCrCbImage planes = camera::LayerPlanes(h.data(), 176, 144);
    std::string three;
    for (int y = 0; y < 144; ++y) {
        three.append(reinterpret_cast<const char*>(planes.y.data.data()) + 176 * y, 176);
        three.append(reinterpret_cast<const char*>(planes.cr.data.data()) + 176 * y, 176);
        three.append(reinterpret_cast<const char*>(planes.cb.data.data()) + 176 * y, 176);
    }
    const camera::YCrCbImage doubled = camera_lab::SonyRawLayerH(three, "old.raw");
    EXPECT_EQ(camera_lab::ToLayerH(doubled, "doubled").y.data, planes.y.data);
    EXPECT_EQ(camera_lab::ToLayerH(doubled, "doubled").cb.data, planes.cb.data);

    // The BMP's formula inverted: within 2 levels where no channel clipped (its
    // truncation leaves up to a level in each channel).
    const camera::YCrCbImage back = camera_lab::FromSonyBmp(SonyBmpColours(planes));
    int worst = 0;
    for (std::size_t i = 0; i < planes.y.data.size(); ++i) {
        worst = std::max({worst, std::abs(int(back.y.data[i]) - int(planes.y.data[i])),
                          std::abs(int(back.cr.data[i]) - int(planes.cr.data[i])),
                          std::abs(int(back.cb.data[i]) - int(planes.cb.data[i]))});
    }
    EXPECT_LE(worst, 2);

    aibo_test::WriteFile(scratch / "LAYM0000.RAW", std::string(6 * 88 * 72, '\x80'));
    try {
        camera_lab::LoadImageSet((scratch / "LAYM0000.RAW").string());
        ADD_FAILURE() << "layer M alone was read";
    } catch (const camera_lab::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("LAYM0000.RAW: a layer M dump; only layer H's"),
                  std::string::npos)
            << e.what();
    }
    aibo_test::WriteFile(scratch / "odd.raw", std::string(1000, '\0'));
    try {
        camera_lab::LoadImageSet((scratch / "odd.raw").string());
        ADD_FAILURE() << "a raw file of no layer's size was read";
    } catch (const camera_lab::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("odd.raw: expected a raw layer dump"),
                  std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("found 1000 bytes"), std::string::npos) << e.what();
    }
}

// A Tekkotsu LogNode folder: the index's PNGs, Y Cb Cr in the channels, at their times.
TEST_F(ToolImages, TekkotsuLogComesInAtItsTimes) {
    const fs::path dir = scratch / "log000";
    fs::create_directories(dir);
    std::string index;
    const int times[] = {0, 33, 66};
    std::vector<camera::YCrCbImage> planes;
    for (int i = 0; i < 3; ++i) {
        const std::vector<std::uint8_t> h = LayerH(Frame(10 + static_cast<std::uint64_t>(i)));
        planes.push_back(camera::LayerPlanes(h.data(), 176, 144));
        camera::RgbImage png(176, 144);
        for (std::size_t k = 0; k < planes.back().y.data.size(); ++k) {
            png.rgb[3 * k] = planes.back().y.data[k];
            png.rgb[3 * k + 1] = planes.back().cb.data[k];
            png.rgb[3 * k + 2] = planes.back().cr.data[k];
        }
        char name[32];
        std::snprintf(name, sizeof name, "log%06d.png", times[i]);
        camera::WritePng((dir / name).string(), png);
        index += std::string(name) + "\t" + std::to_string(2 * i) + "\t" + std::to_string(i) +
                 "\t" + std::to_string(times[i]) + "\n";
        std::snprintf(name, sizeof name, "log%06d.pos", times[i] + 1);
        aibo_test::WriteFile(dir / name, "#POS\n");
        index += std::string(name) + "\t" + std::to_string(2 * i + 1) + "\t" + std::to_string(i) +
                 "\t" + std::to_string(times[i] + 1) + "\n";
    }
    aibo_test::WriteFile(dir / "log.txt", index);
    EXPECT_TRUE(camera_lab::IsTekkotsuLog(dir.string()));
    std::vector<std::string> notes;
    const auto images =
        camera_lab::ReadToolImages(dir.string(), camera_lab::ToolImageOptions(), &notes);
    ASSERT_EQ(images.size(), 3u);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(images[static_cast<std::size_t>(i)].time_us, times[i] * 1000);
        const camera::YCrCbImage h =
            camera_lab::ToLayerH(images[static_cast<std::size_t>(i)].sensor, "h");
        EXPECT_EQ(h.y.data, planes[static_cast<std::size_t>(i)].y.data);
        EXPECT_EQ(h.cr.data, planes[static_cast<std::size_t>(i)].cr.data);
    }
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("3 sensor file(s) (.pos) left out"), std::string::npos);

    const fs::path log = scratch / "tekkotsu.slog";
    auto r = camera_lab_test::ImportImages(dir, log, scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(camera_lab_test::ImageTimes(log), (std::vector<std::int64_t>{0, 33000, 66000}));

    // A bad line of the index, and a file listed in it that is not there.
    aibo_test::WriteFile(dir / "log.txt", index + "log000099.png\t9\tnine\n");
    r = camera_lab_test::ImportImages(dir, log, scratch);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find((dir / "log.txt").string() +
                         ":7: expected FILE<tab>COUNT<tab>FRAME<tab>TIME_MS"),
              std::string::npos)
        << r.err;
    aibo_test::WriteFile(dir / "log.txt", index + "log000099.jpg\t9\t9\t99\n");
    r = camera_lab_test::ImportImages(dir, log, scratch);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find(":7: log000099.jpg: no such file in"), std::string::npos) << r.err;
}

}  // namespace
