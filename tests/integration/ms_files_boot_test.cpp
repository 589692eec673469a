// Boots the FileProbe test robot and checks that memory-stick files reached
// through libraries (std::ifstream and std::ofstream in libstdc++, gzopen in
// zlib) map onto the stick tree ignoring case, as the object's own fopen does.
#include <gtest/gtest.h>

#include "robot_run.h"

namespace aibo_test {
namespace {

TEST(MsFilesBootTest, LibrariesOfAnObjectReachTheStick) {
    std::filesystem::path scratch = ScratchDir("ms_files_boot");
    std::filesystem::path ms =
        CopyTree(std::filesystem::path(AIBO_BINARY_DIR) / "tests/integration/FileProbe/MS", scratch);
    WriteFile(ms / "OPEN-R/MW/DATA/P/HELLO.TXT", "hello stick\n");
    std::filesystem::create_directories(ms / "OPEN-R/MW/DATA/E");

    RunResult r = RunRobot(ms, "--duration 0.1", scratch);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("FileProbe: ifstream read 'hello stick'"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("FileProbe: ofstream wrote 'hello stick again'"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("FileProbe: gzopen wrote 17"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("FileProbe: gzopen read 17 'hello stick again'"), std::string::npos)
        << r.out;
    EXPECT_TRUE(std::filesystem::exists(ms / "OPEN-R/MW/DATA/E/COPY.GZ"));
    EXPECT_EQ(Slurp(ms / "OPEN-R/MW/DATA/E/STREAM.TXT"), "hello stick again");
    std::filesystem::remove_all(scratch);
}

}  // namespace
}  // namespace aibo_test
