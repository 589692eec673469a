// What the camera lab's tests do with aibo-import-images: run it on a file or a folder, and
// read back the times of the images in the log it wrote.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "integration/robot_run.h"
#include "sense_log/log.h"

namespace camera_lab_test {

// aibo-import-images INPUT --out LOG, run in scratch.
inline aibo_test::RunResult ImportImages(const std::filesystem::path& input,
                                         const std::filesystem::path& log,
                                         const std::filesystem::path& scratch) {
    return aibo_test::RunCommand(std::string(AIBO_BIN_DIR) + "/aibo-import-images '" +
                                     input.string() + "' --out '" + log.string() + "'",
                                 scratch, 60);
}

// The times of the log's images, in its index's order; empty when it cannot be read.
inline std::vector<std::int64_t> ImageTimes(const std::filesystem::path& log) {
    sense_log::Reader reader;
    std::string error;
    std::vector<std::int64_t> times;
    if (!reader.Open(log.string(), &error)) return times;
    for (const sense_log::IndexEntry& e : reader.Index()) {
        if (e.kind == sense_log::KIND_IMAGE) times.push_back(e.time_us);
    }
    return times;
}

}  // namespace camera_lab_test
