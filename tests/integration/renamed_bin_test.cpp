// Boots the SwapObj test robot after renaming it in its linked BIN, as
// Tekkotsu's strswap renames MMCombo: every "SwapObj" in the file becomes
// "SwapTwo". The loader must repair the symbol hash tables (or the object's
// own renamed symbols are undefined), and the object's strcmp(objectName,
// "SwapTwo") must be decided at run time, not folded by the compiler.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <vector>

#include "robot_run.h"

namespace aibo_test {
namespace {

namespace fs = std::filesystem;

int SwapBytes(const fs::path& file, const std::string& from, const std::string& to) {
    std::vector<char> bytes;
    {
        std::ifstream in(file, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    int count = 0;
    for (auto at = bytes.begin();
         (at = std::search(at, bytes.end(), from.begin(), from.end())) != bytes.end();
         at += static_cast<long>(from.size())) {
        std::copy(to.begin(), to.end(), at);
        ++count;
    }
    std::ofstream(file, std::ios::binary).write(bytes.data(), static_cast<long>(bytes.size()));
    return count;
}

TEST(RenamedBinTest, ABinRenamedAfterLinkingLoadsAndRunsAsItsNewName) {
    fs::path scratch = ScratchDir("renamed_bin");
    fs::path ms = CopyTree(fs::path(AIBO_BINARY_DIR) / "tests/integration/SwapObj/MS", scratch);
    fs::path bin = ms / "OPEN-R/MW/OBJS/SWAPOBJ.BIN";
    fs::path plain = scratch / "swapobj.so";
    std::string gunzip = "gzip -dc '" + bin.string() + "' > '" + plain.string() + "'";
    ASSERT_EQ(std::system(gunzip.c_str()), 0);
    // The class's symbols, the stub's service names and objectName itself.
    EXPECT_GE(SwapBytes(plain, "SwapObj", "SwapTwo"), 10);
    std::string gzip = "gzip -c '" + plain.string() + "' > '" + bin.string() + "'";
    ASSERT_EQ(std::system(gzip.c_str()), 0);

    RunResult r = RunRobot(ms, "--duration 0.1", scratch);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("Renamed: the SwapTwo part runs"), std::string::npos) << r.out << r.err;
    fs::remove_all(scratch);
}

}  // namespace
}  // namespace aibo_test
