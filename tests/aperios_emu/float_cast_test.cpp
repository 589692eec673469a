// Tests robot code's conversions from float to integer: compiled as the SDK compiles robot
// code (-fsanitize=float-cast-overflow, tests/aperios_emu/fpu.cmake), a conversion out of
// the robot's range ends the process with the robot's FPU exception, naming the line; one
// that C leaves undefined but the robot's FPU converts goes on (aperios/fpu.h).
#include <gtest/gtest.h>

#include "aperios/crash.h"

namespace {

volatile float g_value;
volatile unsigned g_unsigned;
volatile short g_short;
volatile long long g_long_long;

// noinline, so that each conversion is where its line says.
__attribute__((noinline)) void ToUnsigned() { g_unsigned = static_cast<unsigned>(g_value); }
__attribute__((noinline)) void ToShort() { g_short = static_cast<short>(g_value); }
__attribute__((noinline)) void ToLongLong() { g_long_long = static_cast<long long>(g_value); }

TEST(FloatCastDeathTest, OutOfTheRobotsRangeEndsTheRunNamingTheLine) {
    EXPECT_EXIT(
        {
            g_value = 8589934592.0f;
            ToUnsigned();
            _exit(0);
        },
        ::testing::ExitedWithCode(aperios::EXIT_OBJECT_CRASHED),
        "Floating point exception \\(conversion out of range\\): 8\\.58993e\\+09 to "
        "'unsigned int' at .*float_cast_test\\.cpp:17:");
}

// C leaves these undefined; the robot converted them (to a 32-bit int first; long long in
// software), and so does the emulator, with the same results.
TEST(FloatCast, WithinTheRobotsRangeGoesOnWithTheRobotsResult) {
    g_value = -5.0f;
    ToUnsigned();
    EXPECT_EQ(g_unsigned, 4294967291u);
    g_value = 40000.0f;
    ToShort();
    EXPECT_EQ(g_short, -25536);
    g_value = 1.0e12f;
    ToLongLong();
    EXPECT_EQ(g_long_long, 999999995904LL);
}

}  // namespace
