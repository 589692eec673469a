// Tests the robot's console: OSYSPRINT as printf, OSYSLOG1 in the robot's
// "[oid:...,prio:N] message" format cut at osyslogMAX_SIZE, and OSYSDEBUG
// printing only when built with OPENR_DEBUG.
#include <OPENR/OSyslog.h>

#include <gtest/gtest.h>

#include <string>

#include "aperios/kernel.h"

// In syslog_debug_on.cpp, compiled with OPENR_DEBUG, and here, without.
void DebugPrintWithOpenrDebug(const char* text);
static void DebugPrintWithoutOpenrDebug(const char* text) { OSYSDEBUG(("%s", text)); }

namespace {

class SyslogTest : public ::testing::Test {
protected:
    void SetUp() override {
        aperios::SetActiveKernel(&kernel);
        kernel.SetConsole([this](std::string_view text) { console += text; });
        kernel.SetCurrent(kernel.AddObject("logger", "<test>"));
    }
    void TearDown() override { aperios::SetActiveKernel(nullptr); }

    aperios::Kernel kernel;
    std::string console;
};

TEST_F(SyslogTest, PrintIsPrintf) {
    OSYSPRINT(("%s %d %04x\n", "value", 42, 0xbeef));
    EXPECT_EQ(console, "value 42 beef\n");
}

TEST_F(SyslogTest, LogHasTheRobotsPrefixAndANewline) {
    OSYSLOG1((osyslogERROR, "Bye Bye ..."));
    EXPECT_EQ(console, "[oid:80000040,prio:1] Bye Bye ...\n");
    console.clear();
    OSYSLOG1((osyslogWARNING, "%s failed (%d)", "OpenPrimitive", 6));
    EXPECT_EQ(console, "[oid:80000040,prio:2] OpenPrimitive failed (6)\n");
}

TEST_F(SyslogTest, LogIsCutAtTheRobotsLimit) {
    std::string longer(400, 'x');
    OSYSLOG1((osyslogINFO, "%s", longer.c_str()));
    std::string prefix = "[oid:80000040,prio:3] ";
    ASSERT_EQ(console.size(), prefix.size() + osyslogMAX_SIZE + 1);
    EXPECT_EQ(console.substr(0, prefix.size()), prefix);
    EXPECT_EQ(console.back(), '\n');
}

TEST_F(SyslogTest, DebugPrioritiesPrintTheBareText) {
    osyslog(osyslogDEBUG, "plain");
    osyslog(osyslogDEBUG_NO_NEWLINE, "joined");
    EXPECT_EQ(console, "plain\njoined");
}

TEST_F(SyslogTest, OsysdebugNeedsOpenrDebug) {
    DebugPrintWithoutOpenrDebug("hidden\n");
    EXPECT_EQ(console, "");
    DebugPrintWithOpenrDebug("shown\n");
    EXPECT_EQ(console, "shown\n");
}

}  // namespace
