// Helpers for integration tests: run aibo-robot (or any command) and copy a
// built memory-stick tree into a scratch folder to change it.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace aibo_test {

struct RunResult {
    int exit_code = -1;
    std::string out;
    std::string err;
};

inline std::string Slurp(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// A fresh folder under the system temp dir, removed by the caller's TearDown.
inline std::filesystem::path ScratchDir(const std::string& tag) {
    std::random_device rd;
    auto dir = std::filesystem::temp_directory_path() /
               ("aibo-" + tag + "-" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(dir);
    return dir;
}

// Runs a shell command with a time limit, capturing stdout and stderr.
inline RunResult RunCommand(const std::string& command, const std::filesystem::path& scratch,
                            int timeout_s = 120) {
    auto out = scratch / "stdout.txt";
    auto err = scratch / "stderr.txt";
    std::string line = "timeout " + std::to_string(timeout_s) + " " + command + " >'" +
                       out.string() + "' 2>'" + err.string() + "'";
    int status = std::system(line.c_str());
    RunResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = Slurp(out);
    r.err = Slurp(err);
    return r;
}

inline RunResult RunRobot(const std::filesystem::path& ms, const std::string& args,
                          const std::filesystem::path& scratch) {
    return RunCommand(std::string(AIBO_BIN_DIR) + "/aibo-robot '" + ms.string() + "' " + args,
                      scratch);
}

inline std::filesystem::path BuiltTree(const std::string& robot) {
    return std::filesystem::path(AIBO_BINARY_DIR) / "sample_robots" / robot / "MS";
}

// A test robot's tree (tests/integration/robots/<robot>), as built.
inline std::filesystem::path TestTree(const std::string& robot) {
    return std::filesystem::path(AIBO_BINARY_DIR) / "tests/integration" / robot / "MS";
}

// Copies a built sample's tree to scratch/MS so a test can break it.
inline std::filesystem::path CopyTree(const std::filesystem::path& from,
                                      const std::filesystem::path& scratch) {
    auto to = scratch / "MS";
    std::filesystem::copy(from, to, std::filesystem::copy_options::recursive);
    return to;
}

inline void WriteFile(const std::filesystem::path& path, const std::string& text) {
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

}  // namespace aibo_test
