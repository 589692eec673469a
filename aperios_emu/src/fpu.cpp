// The robot's floating-point traps on the x86 FPU (x87 and SSE).
#include "aperios/fpu.h"

#include <ucontext.h>

#include <cstdint>
#include <cstring>

namespace aperios {

#if defined(__x86_64__)

namespace {

// The exception bits, in the same positions in the x87 status and control words and in
// MXCSR's flags; MXCSR holds its masks 7 bits higher.
constexpr std::uint32_t EXC_INVALID = 0x01;
constexpr std::uint32_t EXC_DENORMAL = 0x02;
constexpr std::uint32_t EXC_DIVIDE = 0x04;
constexpr std::uint32_t EXC_OVERFLOW = 0x08;
constexpr std::uint32_t EXC_UNDERFLOW = 0x10;
constexpr std::uint32_t EXC_INEXACT = 0x20;
constexpr std::uint32_t EXC_ALL = 0x3f;
constexpr int MXCSR_MASK_SHIFT = 7;
constexpr std::uint32_t MXCSR_DAZ = 1u << 6;
constexpr std::uint32_t MXCSR_FTZ = 1u << 15;
// What the robot traps (see fpu.h).
constexpr std::uint32_t ROBOT_TRAPS = EXC_DENORMAL;
// The power-on defaults: everything masked, round to nearest; x87 in extended precision.
constexpr std::uint16_t X87_DEFAULT = 0x037f;
constexpr std::uint32_t MXCSR_DEFAULT = 0x1f80;

struct Saved {
    std::uint16_t x87_control;
    std::uint32_t mxcsr;
};
static_assert(sizeof(Saved) <= sizeof(FpuState), "FpuState too small");

std::uint16_t GetX87Control() {
    std::uint16_t cw;
    asm volatile("fnstcw %0" : "=m"(cw));
    return cw;
}

std::uint32_t GetMxcsr() {
    std::uint32_t m;
    asm volatile("stmxcsr %0" : "=m"(m));
    return m;
}

// The flags go first: an x87 flag whose trap is then unmasked would fire at the next x87
// instruction, whoever raised it.
void SetMode(std::uint16_t x87_control, std::uint32_t mxcsr) {
    asm volatile("fnclex");
    asm volatile("fldcw %0" : : "m"(x87_control));
    asm volatile("ldmxcsr %0" : : "m"(mxcsr));
}

void Save(FpuState* state) {
    Saved s{GetX87Control(), GetMxcsr()};
    std::memcpy(state->bytes, &s, sizeof(s));
}

void Restore(const FpuState& state) {
    Saved s;
    std::memcpy(&s, state.bytes, sizeof(s));
    // The flags the guarded code raised are dropped with it.
    SetMode(s.x87_control, s.mxcsr & ~EXC_ALL);
}

// The first unmasked exception among flags, as a person reads it.
const char* Kind(std::uint32_t raised) {
    if (raised & EXC_INVALID) return "invalid operation";
    if (raised & EXC_DENORMAL) return "denormalized operand";
    if (raised & EXC_DIVIDE) return "division by zero";
    if (raised & EXC_OVERFLOW) return "overflow";
    if (raised & EXC_UNDERFLOW) return "underflow";
    if (raised & EXC_INEXACT) return "inexact result";
    return nullptr;
}

}  // namespace

RobotFpuMode::RobotFpuMode() {
    Save(&m_saved);
    const std::uint16_t x87 = static_cast<std::uint16_t>(GetX87Control() & ~ROBOT_TRAPS);
    std::uint32_t mxcsr = GetMxcsr();
    mxcsr &= ~(EXC_ALL | MXCSR_DAZ | (ROBOT_TRAPS << MXCSR_MASK_SHIFT));
    mxcsr |= MXCSR_FTZ;
    SetMode(x87, mxcsr);
}

RobotFpuMode::~RobotFpuMode() { Restore(m_saved); }

HostFpuMode::HostFpuMode() {
    Save(&m_saved);
    SetMode(X87_DEFAULT, MXCSR_DEFAULT);
}

HostFpuMode::~HostFpuMode() { Restore(m_saved); }

bool RobotFpuTrapsEnabled() {
    const std::uint32_t sse_unmasked = ~(GetMxcsr() >> MXCSR_MASK_SHIFT) & EXC_ALL;
    const std::uint32_t x87_unmasked = ~GetX87Control() & EXC_ALL;
    return sse_unmasked == ROBOT_TRAPS && x87_unmasked == ROBOT_TRAPS;
}

const char* FpuTrapKind(const void* ucontext) {
    if (ucontext == nullptr) return nullptr;
    const auto* uc = static_cast<const ucontext_t*>(ucontext);
    const auto* fp = uc->uc_mcontext.fpregs;
    if (fp == nullptr) return nullptr;
    const std::uint32_t sse = fp->mxcsr & ~(fp->mxcsr >> MXCSR_MASK_SHIFT) & EXC_ALL;
    const std::uint32_t x87 = fp->swd & ~fp->cwd & EXC_ALL;
    if (const char* kind = Kind(sse)) return kind;
    return Kind(x87);
}

#else  // not x86-64: robot code runs in the host's mode, which traps nothing.

RobotFpuMode::RobotFpuMode() : m_saved{} {}
RobotFpuMode::~RobotFpuMode() {}
HostFpuMode::HostFpuMode() : m_saved{} {}
HostFpuMode::~HostFpuMode() {}
bool RobotFpuTrapsEnabled() { return false; }
const char* FpuTrapKind(const void*) { return nullptr; }

#endif

}  // namespace aperios
