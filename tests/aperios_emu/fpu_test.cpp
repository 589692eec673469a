// Tests the robot's floating-point mode: robot entries trap a denormalized operand and flush
// tiny results to zero, as Aperios's FPU does; 0/0 and a conversion out of range do not
// trap (aperios/fpu.h says why); overflow and
// division by zero do not trap; system objects' entries, and everything outside entries,
// run in the host's mode; each guard restores the mode it found.
#include "aperios/fpu.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "aperios/kernel.h"

namespace aperios {
namespace {

#if defined(__x86_64__)

volatile float g_zero = 0.0f;
volatile float g_small = 1.0e-30f;
volatile float g_big = 3.0e38f;
volatile float g_huge = 1.0e10f;
volatile float g_denormal = 1.0e-39f;
volatile float g_result;
volatile int g_int;

TEST(RobotFpuMode, EnablesTheRobotsTrapsAndRestoresTheHostsMode) {
    EXPECT_FALSE(RobotFpuTrapsEnabled());
    {
        RobotFpuMode robot;
        EXPECT_TRUE(RobotFpuTrapsEnabled());
        {
            HostFpuMode host;
            EXPECT_FALSE(RobotFpuTrapsEnabled());
            g_result = g_zero / g_zero;  // no trap in the host's mode
            EXPECT_TRUE(std::isnan(g_result));
        }
        EXPECT_TRUE(RobotFpuTrapsEnabled());
    }
    EXPECT_FALSE(RobotFpuTrapsEnabled());
}

TEST(RobotFpuMode, OverflowAndDivisionByZeroGiveInfinityAndTinyResultsFlushToZero) {
    RobotFpuMode robot;
    g_result = g_big * g_big;
    EXPECT_TRUE(std::isinf(g_result));
    g_result = 1.0f / g_zero;
    EXPECT_TRUE(std::isinf(g_result));
    // 1e-40 is a denormalized float; the robot's FS bit makes it 0.
    g_result = g_small * 1.0e-10f;
    EXPECT_EQ(g_result, 0.0f);
}

// A SIGFPE handler that names the trap and ends the process.
void SayKind(int, siginfo_t*, void* ucontext) {
    const char* kind = FpuTrapKind(ucontext);
    char line[128];
    int n = std::snprintf(line, sizeof(line), "trap: %s\n", kind ? kind : "(none)");
    if (write(STDERR_FILENO, line, static_cast<size_t>(n)) < 0) _exit(2);
    _exit(1);
}

void Trap(void (*operation)()) {
    struct sigaction sa;
    std::memset(&sa, 0, sizeof(sa));
    sa.sa_sigaction = SayKind;
    sa.sa_flags = SA_SIGINFO;
    sigaction(SIGFPE, &sa, nullptr);
    RobotFpuMode robot;
    operation();
    _exit(0);  // no trap
}

// A denormalized operand traps; a NaN's making and a conversion out of range do not (see
// fpu.h: x86's invalid-operation trap would also stop code the robot runs).
TEST(RobotFpuModeDeathTest, TrapsADenormalizedOperandOnly) {
    EXPECT_EXIT(Trap([] { g_result = g_zero / g_zero; }), ::testing::ExitedWithCode(0), "");
    EXPECT_EXIT(Trap([] { g_int = static_cast<int>(g_huge); }), ::testing::ExitedWithCode(0), "");
    EXPECT_EXIT(Trap([] { g_result = g_denormal * 3.0f; }), ::testing::ExitedWithCode(1),
                "trap: denormalized operand");
    EXPECT_EXIT(Trap([] { g_result = g_big * g_big; }), ::testing::ExitedWithCode(0), "");
}

// What each entry saw.
bool g_robot_saw_traps = false;
bool g_system_saw_traps = true;
OID g_system;

void SystemEntry(void*) { g_system_saw_traps = RobotFpuTrapsEnabled(); }

void RobotEntry(void*) {
    g_robot_saw_traps = RobotFpuTrapsEnabled();
    // A robot entry calling into the emulator's own object: that one runs in the host's mode.
    Call(g_system, 5, nullptr, 0, nullptr, 0);
}

TEST(KernelFpuMode, RobotEntriesTrapSystemEntriesDoNot) {
    Kernel kernel;
    SetActiveKernel(&kernel);
    OID robot = kernel.AddObject("robot", "/MS/OPEN-R/MW/OBJS/ROBOT.BIN");
    g_system = kernel.AddObject("OVirtualRobotComm", SYSTEM_OBJECT_FILE);
    kernel.SetEntry(robot, 4, RobotEntry, "Robot");
    kernel.SetEntry(g_system, 5, SystemEntry, "System");
    Send(robot, 4, nullptr, 0);
    kernel.Drain();
    SetActiveKernel(nullptr);
    EXPECT_TRUE(g_robot_saw_traps);
    EXPECT_FALSE(g_system_saw_traps);
    EXPECT_FALSE(RobotFpuTrapsEnabled());
}

#endif

}  // namespace
}  // namespace aperios
