// The layers read one way: the object runtime (aperios_emu/) knows nothing of what is built on
// it. No file of aperios_emu/ includes a header of the OPEN-R layer's sources (openr_emu/src/),
// of the camera (camera_model/) or of the world (world_server/); the robot executable
// (robot/) is where they meet.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>

namespace fs = std::filesystem;

namespace {

// Every header below `dir`, by the path its users include it with: relative to `dir`, and
// to each of its include/ or src/ folders.
std::set<std::string> HeadersBelow(const fs::path& dir) {
    std::set<std::string> names;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        if (!entry.is_regular_file() || entry.path().extension() != ".h") continue;
        const fs::path rel = fs::relative(entry.path(), dir);
        names.insert(rel.generic_string());
        for (fs::path base = rel.parent_path(); !base.empty(); base = base.parent_path()) {
            if (base.filename() == "include" || base.filename() == "src") {
                names.insert(fs::relative(entry.path(), dir / base).generic_string());
            }
        }
    }
    return names;
}

TEST(Layers, TheRuntimeIncludesNothingOfTheLayersAboveIt) {
    const fs::path root = AIBO_SOURCE_DIR;
    std::set<std::string> above;
    for (const fs::path& dir :
         {root / "openr_emu/src", root / "camera_model", root / "world_server"}) {
        std::set<std::string> names = HeadersBelow(dir);
        above.insert(names.begin(), names.end());
    }
    ASSERT_GT(above.count("world/protocol.h"), 0u);
    ASSERT_GT(above.count("net/ip_stack.h"), 0u);
    const std::set<std::string> own = HeadersBelow(root / "aperios_emu");
    const std::regex include("^\\s*#\\s*include\\s*\"([^\"]+)\"");
    int files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(root / "aperios_emu")) {
        const std::string ext = entry.path().extension().string();
        if (!entry.is_regular_file() || (ext != ".cpp" && ext != ".h" && ext != ".c")) continue;
        ++files;
        std::ifstream in(entry.path());
        std::string line;
        for (int n = 1; std::getline(in, line); ++n) {
            std::smatch m;
            if (!std::regex_search(line, m, include)) continue;
            const std::string name = m[1];
            EXPECT_TRUE(above.count(name) == 0 || own.count(name) > 0)
                << entry.path().string() << ":" << n << " includes \"" << name << "\"";
        }
    }
    EXPECT_GT(files, 10);
}

}  // namespace
