// Boots the Narrow test robot and checks the robot's 32-bit habits on the
// 64-bit host: Sony calls taking size_t* answer through an unsigned int*, and
// pointers from malloc (small and large), new, NewSharedMemoryRegion and
// RCRegion survive being kept in an int (aibo-robot's heap lies below 4 GiB).
#include <gtest/gtest.h>

#include "robot_run.h"

namespace aibo_test {
namespace {

TEST(NarrowBootTest, ThirtyTwoBitCallsAndPointerCastsWork) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "the sanitizer's allocator places the heap high";
#endif
    std::filesystem::path scratch = ScratchDir("narrow_boot");
    RunResult r = RunRobot(std::filesystem::path(AIBO_BINARY_DIR) / "tests/integration/Narrow/MS",
                           "--duration 0.1", scratch);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    // oNOT_FOUND, and the size (12345 before) written through the unsigned int*.
    EXPECT_NE(r.out.find("Narrow: page 4096 (0) free 16777216 (0) design 6 size 0"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("Narrow: malloc kept big kept new kept region kept rcregion kept base kept"),
              std::string::npos)
        << r.out;
    std::filesystem::remove_all(scratch);
}

}  // namespace
}  // namespace aibo_test
