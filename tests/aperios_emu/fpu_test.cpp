// Tests the robot's floating-point mode: robot entries trap a denormalized operand, a NaN
// operand and a conversion out of range, and flush tiny results to zero, as Aperios's FPU
// does; making a NaN, carrying and comparing one, overflow and division by zero do not trap
// (aperios/fpu.h says how x86 is made to); system objects' entries, and everything outside
// entries, run in the host's mode; each guard restores the mode it found.
#include "aperios/fpu.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>
#include <xmmintrin.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>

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

// A SIGFPE handler as the crash handler's: a trap the robot does not take goes on, the
// robot's own is named and ends the process.
void SayKind(int, siginfo_t*, void* ucontext) {
    const char* kind = nullptr;
    if (ResolveRobotFpuTrap(ucontext, &kind)) return;
    char line[128];
    int n = std::snprintf(line, sizeof(line), "trap: %s\n", kind ? kind : "(none)");
    if (write(STDERR_FILENO, line, static_cast<size_t>(n)) < 0) _exit(2);
    _exit(1);
}

// Runs operation in the robot's mode and exits with what it returns (0 for no trap).
void Trap(int (*operation)()) {
    struct sigaction sa;
    std::memset(&sa, 0, sizeof(sa));
    sa.sa_sigaction = SayKind;
    sa.sa_flags = SA_SIGINFO;
    sigaction(SIGFPE, &sa, nullptr);
    InstallRobotFpuStepHandler();
    int status;
    {
        RobotFpuMode robot;
        status = operation();
    }
    _exit(status);
}

bool Signalling(float f) {
    std::uint32_t v;
    std::memcpy(&v, &f, 4);
    return std::isnan(f) && (v & 0x00400000u) == 0;
}

bool Signalling(double d) {
    std::uint64_t v;
    std::memcpy(&v, &d, 8);
    return std::isnan(d) && (v & 0x0008000000000000ull) == 0;
}

volatile float g_three = 3.0f;
volatile float g_minus_one = -1.0f;
volatile double g_double;
volatile __m128 g_vector;

TEST(RobotFpuModeDeathTest, MakingANanGoesOnAndMarksIt) {
    // 0/0: the robot answers with a NaN; here it is marked as signalling.
    EXPECT_EXIT(Trap([] {
                    g_result = g_zero / g_zero;
                    HostFpuMode host;
                    return Signalling(g_result) ? 0 : 7;
                }),
                ::testing::ExitedWithCode(0), "");
    // The root of a negative number too.
    EXPECT_EXIT(Trap([] {
                    g_result = std::sqrt(g_minus_one);
                    HostFpuMode host;
                    return Signalling(g_result) ? 0 : 7;
                }),
                ::testing::ExitedWithCode(0), "");
}

TEST(RobotFpuModeDeathTest, UsingAMadeNanTraps) {
    EXPECT_EXIT(Trap([] {
                    g_result = g_zero / g_zero;
                    g_result = g_result * g_three;
                    return 0;
                }),
                ::testing::ExitedWithCode(1), "trap: not-a-number operand");
    // Carried to double, it keeps its mark and still traps when used.
    EXPECT_EXIT(Trap([] {
                    g_result = g_zero / g_zero;
                    g_double = g_result;
                    {
                        HostFpuMode host;
                        if (!Signalling(static_cast<double>(g_double))) return 7;
                    }
                    g_double = g_double + 1.0;
                    return 0;
                }),
                ::testing::ExitedWithCode(1), "trap: not-a-number operand");
    // Four lanes at once: one made, then used.
    EXPECT_EXIT(Trap([] {
                    __m128 a = _mm_set_ps(1.0f, 2.0f, g_zero, 4.0f);
                    __m128 b = _mm_set_ps(1.0f, 1.0f, g_zero, 2.0f);
                    __m128 q = _mm_div_ps(a, b);
                    float lanes[4];
                    _mm_storeu_ps(lanes, q);
                    {
                        HostFpuMode host;
                        if (lanes[0] != 2.0f || !Signalling(lanes[1]) || lanes[2] != 2.0f ||
                            lanes[3] != 1.0f)
                            return 7;
                    }
                    g_vector = _mm_mul_ps(q, b);
                    return 0;
                }),
                ::testing::ExitedWithCode(1), "trap: not-a-number operand");
}

// The trap's handler reads a memory operand where the instruction says: base, index and scale,
// displacement, RIP-relative, the REX registers. Each operation multiplies 3 by a signalling
// NaN held in memory, so it traps only if the handler found the NaN there.
const std::uint32_t SIGNALLING_BITS = 0x7f800001u;
alignas(16) std::uint32_t g_memory_nan[4] = {SIGNALLING_BITS, SIGNALLING_BITS, SIGNALLING_BITS,
                                             SIGNALLING_BITS};
// A signalling NaN at index 4 of numbers, for base + index * 4 + 8 with index 2.
alignas(16) std::uint32_t g_memory_mixed[8] = {0x40400000u, 0x40400000u, 0x40400000u,
                                               0x40400000u, SIGNALLING_BITS, 0x40400000u,
                                               0x40400000u, 0x40400000u};
alignas(16) double g_memory_double_nan[2];
alignas(16) float g_memory_operands[8] = {3, 3, 3, 3, 3, 3, 3, 3};

TEST(RobotFpuModeDeathTest, AMarkedNanInMemoryTrapsWhereverTheOperandSays) {
    // (%rax)
    EXPECT_EXIT(Trap([] {
                    float x = 3.0f;
                    asm volatile("mulss (%1), %0" : "+x"(x) : "r"(g_memory_nan) : "memory");
                    g_result = x;
                    return 0;
                }),
                ::testing::ExitedWithCode(1), "trap: not-a-number operand");
    // 8(%base,%index,4): index 2 and 8 bytes on, element 4, the NaN (element 2 is 3.0).
    EXPECT_EXIT(Trap([] {
                    float x = 3.0f;
                    long index = 2;
                    asm volatile("mulss 8(%1,%2,4), %0"
                                 : "+x"(x)
                                 : "r"(g_memory_mixed), "r"(index)
                                 : "memory");
                    g_result = x;
                    return 0;
                }),
                ::testing::ExitedWithCode(1), "trap: not-a-number operand");
    // RIP-relative, and REX: xmm9 multiplied by memory through r9.
    EXPECT_EXIT(Trap([] {
                    float x = 3.0f;
                    asm volatile("mulss %1, %0" : "+x"(x) : "m"(g_memory_nan[0]));
                    g_result = x;
                    return 0;
                }),
                ::testing::ExitedWithCode(1), "trap: not-a-number operand");
    EXPECT_EXIT(Trap([] {
                    float out;
                    asm volatile(
                        "movss %1, %%xmm9\n\t"
                        "movq %2, %%r9\n\t"
                        "mulss (%%r9), %%xmm9\n\t"
                        "movss %%xmm9, %0"
                        : "=m"(out)
                        : "m"(g_memory_operands[0]), "r"(g_memory_nan)
                        : "xmm9", "r9", "memory");
                    g_result = out;
                    return 0;
                }),
                ::testing::ExitedWithCode(1), "trap: not-a-number operand");
    // Packed doubles (0x66 prefix), the NaN in the second lane.
    EXPECT_EXIT(Trap([] {
                    const std::uint64_t bits = 0x7ff0000000000001ull;
                    g_memory_double_nan[0] = 1.0;
                    std::memcpy(&g_memory_double_nan[1], &bits, 8);
                    __m128d x = _mm_set1_pd(3.0);
                    asm volatile("mulpd (%1), %0" : "+x"(x) : "r"(g_memory_double_nan) : "memory");
                    g_vector = _mm_castpd_ps(x);
                    return 0;
                }),
                ::testing::ExitedWithCode(1), "trap: not-a-number operand");
    // And the same operand read right does not trap where it holds a number.
    EXPECT_EXIT(Trap([] {
                    float x = 2.0f;
                    long index = 2;
                    asm volatile("mulss 8(%1,%2,4), %0"
                                 : "+x"(x)
                                 : "r"(g_memory_operands), "r"(index)
                                 : "memory");
                    return x == 6.0f ? 0 : 7;
                }),
                ::testing::ExitedWithCode(0), "");
}

TEST(RobotFpuModeDeathTest, ComparingAMadeNanAnswersUnordered) {
    EXPECT_EXIT(Trap([] {
                    g_result = g_zero / g_zero;
                    const float nan = g_result;
                    const bool unordered = nan != nan && !(nan < 1.0f) && !(nan >= 1.0f);
                    return unordered ? 0 : 7;
                }),
                ::testing::ExitedWithCode(0), "");
}

TEST(RobotFpuModeDeathTest, ConvertingOutOfRangeOrANanToIntegerTraps) {
    EXPECT_EXIT(Trap([] {
                    g_int = static_cast<int>(g_huge);
                    return 0;
                }),
                ::testing::ExitedWithCode(1), "trap: conversion out of range");
    EXPECT_EXIT(Trap([] {
                    g_result = g_zero / g_zero;
                    g_int = static_cast<int>(g_result);
                    return 0;
                }),
                ::testing::ExitedWithCode(1), "trap: conversion out of range");
}

// What stays as before: a denormalized operand traps, overflow does not, and a NaN that no
// instruction made in the robot's mode (a constant) is quiet and runs through (fpu.h).
TEST(RobotFpuModeDeathTest, DenormalsTrapOverflowDoesNotAQuietNanRunsThrough) {
    EXPECT_EXIT(Trap([] {
                    g_result = g_denormal * 3.0f;
                    return 0;
                }),
                ::testing::ExitedWithCode(1), "trap: denormalized operand");
    EXPECT_EXIT(Trap([] {
                    g_result = g_big * g_big;
                    return std::isinf(g_result) ? 0 : 7;
                }),
                ::testing::ExitedWithCode(0), "");
    EXPECT_EXIT(Trap([] {
                    volatile float quiet = std::numeric_limits<float>::quiet_NaN();
                    g_result = quiet * g_three;
                    return std::isnan(g_result) ? 0 : 7;
                }),
                ::testing::ExitedWithCode(0), "");
}

// The robot's range for a conversion (fpu.h): 32-bit in hardware, long long in software.
TEST(RobotConversion, TrapsOutsideTheRobotsRangeNotCs) {
    EXPECT_TRUE(RobotConversionTraps(8589934590.0, 32, false, "'unsigned int'"));
    EXPECT_FALSE(RobotConversionTraps(4294967295.0, 32, false, "'unsigned int'"));
    EXPECT_FALSE(RobotConversionTraps(-5.0, 32, false, "'unsigned int'"));  // C: undefined
    EXPECT_TRUE(RobotConversionTraps(-3.0e9, 32, false, "'unsigned int'"));
    EXPECT_TRUE(RobotConversionTraps(2147483648.0, 32, true, "'int'"));
    EXPECT_FALSE(RobotConversionTraps(2147483647.9, 32, true, "'int'"));
    EXPECT_FALSE(RobotConversionTraps(-2147483648.9, 32, true, "'int'"));
    EXPECT_TRUE(RobotConversionTraps(-2147483649.0, 32, true, "'int'"));
    EXPECT_FALSE(RobotConversionTraps(40000.0, 16, true, "'short int'"));  // C: undefined
    EXPECT_TRUE(RobotConversionTraps(3.0e9, 64, true, "'long int'"));      // 32 bits on the robot
    EXPECT_FALSE(RobotConversionTraps(1.0e12, 64, true, "'long long int'"));
    EXPECT_TRUE(RobotConversionTraps(std::nan(""), 32, true, "'int'"));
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
