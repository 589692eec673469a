// The META chunk's JSON (meta.h).
#include "sense_log/meta.h"

#include <nlohmann/json.hpp>

namespace sense_log {

namespace {

const char* const META_FORMAT = "aibo sense log";

}  // namespace

std::string EncodeMeta(const LogMeta& meta) {
    nlohmann::ordered_json j;
    j["format"] = META_FORMAT;
    j["source"] = meta.source;
    j["tree"] = meta.tree;
    j["duration_s"] = meta.duration_s;
    j["image_vector_bytes"] = meta.image_vector_bytes;
    j["hold_s"] = meta.hold_s;
    return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

bool DecodeMeta(const std::string& text, LogMeta* meta, std::string* error) {
    nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object() || j.value("format", "") != META_FORMAT) {
        *error = "expected the JSON of a sense log's meta chunk (\"format\": \"aibo sense log\")";
        return false;
    }
    try {
        meta->source = j.value("source", "robot");
        meta->tree = j.value("tree", "");
        meta->duration_s = j.value("duration_s", 0.0);
        meta->image_vector_bytes = j.value("image_vector_bytes", std::uint64_t{0});
        meta->hold_s = j.value("hold_s", 0.0);
    } catch (const nlohmann::json::exception& e) {
        *error = std::string("the meta chunk: ") + e.what();
        return false;
    }
    if (meta->source != "robot" && meta->source != "images") {
        *error = "the meta chunk: expected source \"robot\" or \"images\", found \"" +
                 meta->source + "\"";
        return false;
    }
    return true;
}

}  // namespace sense_log
