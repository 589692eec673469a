// The META chunk of a sense log (docs/record.md): JSON text saying what made
// the log and how a replay reads it.
#pragma once

#include <cstdint>
#include <string>

namespace sense_log {

struct LogMeta {
    std::string source = "robot";  // "robot": recorded by aibo-robot; "images": imported
    std::string tree;              // the recorded tree, or the imported folder
    double duration_s = 0;         // the recorded run's --duration (0: until it ended)
    std::uint64_t image_vector_bytes = 0;
    double hold_s = 0;  // imported: how long each image is shown
};
std::string EncodeMeta(const LogMeta& meta);
// False, with what was wrong, if the text is not a sense log's META.
bool DecodeMeta(const std::string& text, LogMeta* meta, std::string* error);

}  // namespace sense_log
