// aibo-import-images: turns image files into a sense log of image vectors, so a
// program's vision runs on them through aibo-robot --replay.
#include <camera/cdt.h>
#include <camera/colour.h>
#include <camera/image.h>
#include <camera/image_file.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "aperios/runner.h"
#include "camera/cdt_state.h"
#include "camera/fbk_image_vector.h"
#include "cli/command_line.h"
#include "sense_log/log.h"
#include "sense_log/meta.h"

namespace {

namespace fs = std::filesystem;

// The sensor's 352 x 288 from an image of that size or of layer H's
// (176 x 144, each pixel doubled): the filter then gives back layer H's own
// pixels, with empty high-pass bands.
camera::YCrCbImage SensorImage(const camera::RgbImage& rgb) {
    const int scale = rgb.width == camera::SENSOR_WIDTH ? 1 : 2;
    camera::YCrCbImage out(camera::SENSOR_WIDTH, camera::SENSOR_HEIGHT);
    for (int y = 0; y < camera::SENSOR_HEIGHT; ++y) {
        const std::uint8_t* row = rgb.Row(y / scale);
        for (int x = 0; x < camera::SENSOR_WIDTH; ++x) {
            const std::uint8_t* p = row + 3 * (x / scale);
            const camera::YCrCb c = camera::RgbToYCrCb(p[0], p[1], p[2]);
            out.y.At(x, y) = c.y;
            out.cr.At(x, y) = c.cr;
            out.cb.At(x, y) = c.cb;
        }
    }
    return out;
}

bool IsImageName(const fs::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".png" || ext == ".ppm" || ext == ".pgm" || ext == ".pnm";
}

}  // namespace

int main(int argc, char** argv) {
    std::string input;
    std::string out_file;
    double hold_s = 1.0;
    cli::CommandLine command_line(
        "aibo-import-images",
        "usage: aibo-import-images DIR|FILE --out LOG [options]\n"
        "Turns PNG or PPM/PGM images of 352 x 288 or 176 x 144 (DIR's, in name order) into\n"
        "the image vectors of a sense log (layers H, M, L as the ERS-210's filter makes\n"
        "them); aibo-robot MS --replay LOG shows them to the tree's objects, each for\n"
        "--hold seconds, its layer C made with the tables the program sets.\n\n",
        2);
    command_line.Value("--out", "LOG", "the sense log to write", [&](const std::string& text) {
        out_file = text;
        return std::string();
    });
    command_line.Value(
        "--hold", "SECONDS", "how long each image is shown (default 1)",
        [&](const std::string& text) -> std::string {
            char* end = nullptr;
            hold_s = std::strtod(text.c_str(), &end);
            if (end == text.c_str() || *end != 0 || !(hold_s >= 0.04) || hold_s > 3600) {
                return "--hold: not a number of seconds from 0.04 to 3600: " + text;
            }
            return "";
        });
    command_line.Positional([&](const std::string& arg) -> std::string {
        if (!input.empty()) return "one DIR or FILE only (" + input + ", " + arg + ")";
        input = arg;
        return "";
    });
    if (std::optional<int> status = command_line.Parse(argc, argv)) return *status;
    if (input.empty() || out_file.empty()) {
        std::fputs(command_line.Help().c_str(), stderr);
        return 2;
    }
    std::vector<fs::path> files;
    std::error_code ec;
    if (fs::is_directory(input, ec)) {
        for (const fs::directory_entry& e : fs::directory_iterator(input, ec)) {
            if (e.is_regular_file() && IsImageName(e.path())) files.push_back(e.path());
        }
        std::sort(files.begin(), files.end());
    } else {
        files.push_back(input);
    }
    if (files.empty()) {
        std::fprintf(stderr, "aibo-import-images: %s: no PNG or PPM/PGM images in it\n",
                     input.c_str());
        return aperios::EXIT_BAD_INPUT;
    }
    sense_log::LogMeta meta;
    meta.source = "images";
    meta.tree = input;
    meta.hold_s = hold_s;
    meta.duration_s = hold_s * static_cast<double>(files.size());
    meta.image_vector_bytes = openr::image::FbkImageVectorBytes();
    sense_log::Writer writer;
    std::string error;
    if (!writer.Open(out_file, &error)) {
        std::fprintf(stderr, "aibo-import-images: %s\n", error.c_str());
        return 1;
    }
    writer.Append(sense_log::KIND_META, 0, sense_log::EncodeMeta(meta));
    std::vector<char> vector(openr::image::FbkImageVectorBytes());
    const camera::CdtEngine no_tables;
    for (std::size_t i = 0; i < files.size(); ++i) {
        camera::RgbImage rgb;
        try {
            rgb = camera::ReadImageFile(files[i].string());
        } catch (const std::exception& e) {
            std::fprintf(stderr, "aibo-import-images: %s\n", e.what());
            return aperios::EXIT_BAD_INPUT;
        }
        const bool sensor_size =
            rgb.width == camera::SENSOR_WIDTH && rgb.height == camera::SENSOR_HEIGHT;
        const bool layer_h_size =
            rgb.width == camera::SENSOR_WIDTH / 2 && rgb.height == camera::SENSOR_HEIGHT / 2;
        if (!sensor_size && !layer_h_size) {
            std::fprintf(stderr,
                         "aibo-import-images: %s: expected 352 x 288 or 176 x 144, found %d x %d\n",
                         files[i].string().c_str(), rgb.width, rgb.height);
            return aperios::EXIT_BAD_INPUT;
        }
        openr::image::FbkFrame frame;
        frame.primitive_id = openr::image::FbkImageSensorID();
        frame.field_counter = static_cast<word>(i + 1);
        auto* v = reinterpret_cast<OFbkImageVectorData*>(vector.data());
        openr::image::WriteFbkImageVector(SensorImage(rgb), no_tables, frame, 0, v);
        writer.Append(sense_log::KIND_IMAGE, static_cast<std::int64_t>(hold_s * 1e6 * i),
                      vector.data(), vector.size());
    }
    writer.Append(sense_log::KIND_END, static_cast<std::int64_t>(meta.duration_s * 1e6), "");
    if (!writer.Close(&error)) {
        std::fprintf(stderr, "aibo-import-images: %s\n", error.c_str());
        return 1;
    }
    std::fprintf(stderr, "aibo-import-images: %zu image(s) into %s, %g s each\n", files.size(),
                 out_file.c_str(), hold_s);
    return 0;
}
