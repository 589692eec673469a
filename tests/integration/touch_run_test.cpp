// Boots the TouchProbe test robot with aibo-robot --press and checks that
// an OPEN-R object sees the head, chin and back sensors pressed at the
// times the command line gave, for as long as it gave, and that a bad
// --press is refused with a sentence saying what is wrong.
#include <gtest/gtest.h>

#include <regex>

#include "robot_run.h"

namespace aibo_test {
namespace {

class TouchRunTest : public ::testing::Test {
protected:
    void SetUp() override { scratch = ScratchDir("touch"); }
    void TearDown() override { std::filesystem::remove_all(scratch); }

    std::filesystem::path Probe() const {
        return std::filesystem::path(AIBO_BINARY_DIR) / "tests/integration/TouchProbe/MS";
    }

    std::filesystem::path scratch;
};

// The time a line "TouchProbe: NAME VALUE at S s" gives, or -1.
double At(const std::string& out, const std::string& name, const std::string& value) {
    std::smatch m;
    std::regex line("TouchProbe: " + name + " " + value + R"( at (\d+\.\d+) s)");
    return std::regex_search(out, m, line) ? std::stod(m[1]) : -1.0;
}

TEST_F(TouchRunTest, PressesReachTheObjectAtTheirTimes) {
    RunResult r = RunRobot(Probe(),
                           "--duration 3 --press chin@1.0+0.5 --press back@0.5+0.25 "
                           "--press head@2+0.5",
                           scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // Sensor frames come every 32 ms: each change shows within one.
    EXPECT_NEAR(At(r.out, "chin", "1"), 1.0, 0.04) << r.out;
    EXPECT_NEAR(At(r.out, "chin", "0"), 1.5, 0.04) << r.out;
    EXPECT_NEAR(At(r.out, "back", "1"), 0.5, 0.04) << r.out;
    EXPECT_NEAR(At(r.out, "back", "0"), 0.75, 0.04) << r.out;
    EXPECT_NEAR(At(r.out, "head", "980665"), 2.0, 0.04) << r.out;
    EXPECT_NEAR(At(r.out, "head", "0"), 2.5, 0.04) << r.out;
}

TEST_F(TouchRunTest, NothingPressedReadsNothing) {
    RunResult r = RunRobot(Probe(), "--duration 1", scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out.find("TouchProbe:"), std::string::npos) << r.out;
}

TEST_F(TouchRunTest, ABadPressIsRefused) {
    RunResult r = RunRobot(Probe(), "--duration 1 --press tail@1+1", scratch);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(
        r.err.find("aibo-robot: --press: unknown sensor 'tail' (head, head-front, chin or back)"),
        std::string::npos)
        << r.err;
}

}  // namespace
}  // namespace aibo_test
