// The robot's floating-point traps on the x86 FPU (x87 and SSE).
#include "aperios/fpu.h"

#include <signal.h>
#include <ucontext.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string_view>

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
// What the robot traps (see fpu.h): SSE code also takes the invalid-operation trap, which
// ResolveRobotFpuTrap sorts; x87 code only the denormal one.
constexpr std::uint32_t ROBOT_SSE_TRAPS = EXC_DENORMAL | EXC_INVALID;
constexpr std::uint32_t ROBOT_X87_TRAPS = EXC_DENORMAL;
constexpr std::uint64_t EFLAGS_TRAP = 0x100;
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
    const std::uint16_t x87 = static_cast<std::uint16_t>(GetX87Control() & ~ROBOT_X87_TRAPS);
    std::uint32_t mxcsr = GetMxcsr();
    mxcsr &= ~(EXC_ALL | MXCSR_DAZ | (ROBOT_SSE_TRAPS << MXCSR_MASK_SHIFT));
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
    return sse_unmasked == ROBOT_SSE_TRAPS && x87_unmasked == ROBOT_X87_TRAPS;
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

namespace {

// --- The invalid-operation trap, sorted as the robot would (fpu.h). ---------------------

// What an SSE instruction does with NaNs, as far as the robot's traps go.
enum class OpClass {
    Unknown,     // not decoded: run through, as before the trap was on
    Arithmetic,  // add, sub, mul, div, sqrt: a marked NaN operand traps; a NaN made is marked
    Carry,       // min, max, float <-> double: a NaN passes, and keeps its mark
    Compare,     // ucomis, comis, cmp: "unordered", no trap, nothing to mark
    ToInteger,   // float to integer: out of range or NaN, the robot's trap
};

// One decoded SSE instruction with an xmm destination (or flags, or a general register).
struct SseOp {
    OpClass op = OpClass::Unknown;
    int width = 4;      // bytes per source element: 4 float, 8 double
    int lanes = 1;      // source elements read
    int dst_width = 4;  // bytes per destination element
    int dst_lanes = 1;  // destination elements written
    int reg = 0;        // ModRM.reg: the destination xmm register
    bool reg_is_source = false;
    bool rm_is_register = false;
    int rm = 0;                             // the source xmm register when rm_is_register
    const unsigned char* memory = nullptr;  // the source in memory otherwise
};

// The general registers in ModRM's numbering, as gregs indices.
constexpr int GREG_OF[16] = {REG_RAX, REG_RCX, REG_RDX, REG_RBX, REG_RSP, REG_RBP,
                             REG_RSI, REG_RDI, REG_R8,  REG_R9,  REG_R10, REG_R11,
                             REG_R12, REG_R13, REG_R14, REG_R15};

// The SSE and SSE2 instructions x86-64 code uses for float and double (no VEX encodings:
// robot code is built for the baseline x86-64), decoded from the faulting instruction.
// False for anything else.
bool DecodeSse(const ucontext_t* uc, SseOp* out) {
    const greg_t* g = uc->uc_mcontext.gregs;
    const auto* p = reinterpret_cast<const unsigned char*>(g[REG_RIP]);
    int mandatory = 0;  // 0x66, 0xf2 or 0xf3
    int rex = 0;
    for (int i = 0; i < 14; ++i, ++p) {
        const unsigned char b = *p;
        if (b == 0x66 && mandatory == 0) {
            mandatory = 0x66;
        } else if (b == 0xf2 || b == 0xf3) {
            mandatory = b;
        } else if (b == 0x2e || b == 0x3e || b == 0x26 || b == 0x36) {
            // segment prefixes that change nothing in 64-bit mode
        } else {
            break;
        }
    }
    if (*p >= 0x40 && *p <= 0x4f) rex = *p++;
    if (*p++ != 0x0f) return false;
    const unsigned char opcode = *p++;
    SseOp op;
    const bool packed = mandatory == 0 || mandatory == 0x66;
    const bool is_double = mandatory == 0x66 || mandatory == 0xf2;
    op.width = op.dst_width = is_double ? 8 : 4;
    op.lanes = op.dst_lanes = packed ? (is_double ? 2 : 4) : 1;
    bool immediate = false;
    switch (opcode) {
        case 0x58:
        case 0x59:
        case 0x5c:
        case 0x5e:  // add mul sub div
            op.op = OpClass::Arithmetic;
            op.reg_is_source = true;
            break;
        case 0x51:  // sqrt
            op.op = OpClass::Arithmetic;
            break;
        case 0x5d:
        case 0x5f:  // min max
            op.op = OpClass::Carry;
            op.reg_is_source = true;
            break;
        case 0x5a:  // cvtps2pd, cvtpd2ps, cvtss2sd, cvtsd2ss
            op.op = OpClass::Carry;
            op.dst_width = is_double ? 4 : 8;
            if (packed) op.lanes = op.dst_lanes = 2;
            break;
        case 0x2e:
        case 0x2f:  // ucomiss/sd, comiss/sd
            if (mandatory == 0xf2 || mandatory == 0xf3) return false;
            op.op = OpClass::Compare;
            op.width = mandatory == 0x66 ? 8 : 4;
            op.lanes = 1;
            op.reg_is_source = true;
            break;
        case 0xc2:  // cmpps/pd/ss/sd
            op.op = OpClass::Compare;
            op.reg_is_source = true;
            immediate = true;
            break;
        case 0x2c:
        case 0x2d:  // cvt(t)ss2si, cvt(t)sd2si, cvt(t)ps2pi, cvt(t)pd2pi
        case 0x5b:  // cvtps2dq, cvttps2dq (cvtdq2ps cannot trap)
        case 0xe6:  // cvtpd2dq, cvttpd2dq (cvtdq2pd cannot trap)
            op.op = OpClass::ToInteger;
            break;
        default:
            return false;
    }
    const unsigned char modrm = *p++;
    const int mod = modrm >> 6;
    op.reg = ((modrm >> 3) & 7) | ((rex & 4) << 1);
    if (mod == 3) {
        op.rm_is_register = true;
        op.rm = (modrm & 7) | ((rex & 1) << 3);
    } else if (op.op != OpClass::ToInteger) {
        // The memory operand's address: base + index * scale + displacement, or RIP-relative.
        std::uintptr_t address = 0;
        int base = modrm & 7;
        bool rip_relative = false;
        if (base == 4) {
            const unsigned char sib = *p++;
            const int index = ((sib >> 3) & 7) | ((rex & 2) << 2);
            if (index != 4) address += static_cast<std::uintptr_t>(g[GREG_OF[index]]) << (sib >> 6);
            base = sib & 7;
            if (base == 5 && mod == 0) {
                base = -1;  // no base: a 32-bit displacement follows
            }
        } else if (base == 5 && mod == 0) {
            rip_relative = true;
            base = -1;
        }
        if (base >= 0) address += static_cast<std::uintptr_t>(g[GREG_OF[base | ((rex & 1) << 3)]]);
        std::int32_t displacement = 0;
        if (mod == 1) {
            displacement = static_cast<std::int8_t>(*p++);
        } else if (mod == 2 || base < 0) {
            std::memcpy(&displacement, p, 4);
            p += 4;
        }
        if (immediate) ++p;
        if (rip_relative) address = reinterpret_cast<std::uintptr_t>(p);
        address += static_cast<std::uintptr_t>(static_cast<std::intptr_t>(displacement));
        op.memory = reinterpret_cast<const unsigned char*>(address);
    }
    *out = op;
    return true;
}

// The xmm register's bytes in the signal's saved FPU state.
unsigned char* Xmm(ucontext_t* uc, int reg) {
    return reinterpret_cast<unsigned char*>(&uc->uc_mcontext.fpregs->_xmm[reg]);
}

bool IsSignallingNan(const unsigned char* bytes, int width) {
    if (width == 4) {
        std::uint32_t v;
        std::memcpy(&v, bytes, 4);
        return (v & 0x7f800000u) == 0x7f800000u && (v & 0x007fffffu) != 0 && !(v & 0x00400000u);
    }
    std::uint64_t v;
    std::memcpy(&v, bytes, 8);
    return (v & 0x7ff0000000000000ull) == 0x7ff0000000000000ull &&
           (v & 0x000fffffffffffffull) != 0 && !(v & 0x0008000000000000ull);
}

bool AnySignallingNan(const unsigned char* bytes, int width, int lanes) {
    for (int i = 0; i < lanes; ++i) {
        if (IsSignallingNan(bytes + i * width, width)) return true;
    }
    return false;
}

// Marks each NaN among the elements as signalling: the quiet bit off, the payload kept
// non-zero.
void MarkNans(unsigned char* bytes, int width, int lanes) {
    for (int i = 0; i < lanes; ++i) {
        unsigned char* e = bytes + i * width;
        if (width == 4) {
            std::uint32_t v;
            std::memcpy(&v, e, 4);
            if ((v & 0x7f800000u) != 0x7f800000u || (v & 0x007fffffu) == 0) continue;
            v &= ~0x00400000u;
            if ((v & 0x007fffffu) == 0) v |= 1;
            std::memcpy(e, &v, 4);
        } else {
            std::uint64_t v;
            std::memcpy(&v, e, 8);
            if ((v & 0x7ff0000000000000ull) != 0x7ff0000000000000ull ||
                (v & 0x000fffffffffffffull) == 0)
                continue;
            v &= ~0x0008000000000000ull;
            if ((v & 0x000fffffffffffffull) == 0) v |= 1;
            std::memcpy(e, &v, 8);
        }
    }
}

// The step under way on this thread: the instruction runs with the trap off, then its
// destination is marked.
struct PendingStep {
    bool active = false;
    bool mark = false;
    int reg = 0;
    int width = 4;
    int lanes = 1;
};
thread_local PendingStep t_step;

// The xsave header's feature bits follow the 512-byte legacy area when the kernel saved
// with xsave (magic in its software-reserved bytes); the SSE bit must be set for the
// registers written here to be restored.
void KeepSseState(ucontext_t* uc) {
    auto* legacy = reinterpret_cast<unsigned char*>(uc->uc_mcontext.fpregs);
    std::uint32_t magic;
    std::memcpy(&magic, legacy + 464, 4);  // sw_reserved.magic1
    if (magic != 0x46505853u) return;      // FP_XSTATE_MAGIC1
    std::uint64_t features;
    std::memcpy(&features, legacy + 512, 8);
    features |= 2;
    std::memcpy(legacy + 512, &features, 8);
}

// Ends a step begun by ResolveRobotFpuTrap: marks what the instruction made and puts the
// trap back. False when no step was under way (the SIGTRAP is someone else's).
bool FinishRobotFpuStepFor(void* ucontext) {
    if (!t_step.active || ucontext == nullptr) return false;
    auto* uc = static_cast<ucontext_t*>(ucontext);
    t_step.active = false;
    uc->uc_mcontext.gregs[REG_EFL] &= ~static_cast<greg_t>(EFLAGS_TRAP);
    auto* fp = uc->uc_mcontext.fpregs;
    if (t_step.mark) {
        MarkNans(Xmm(uc, t_step.reg), t_step.width, t_step.lanes);
        KeepSseState(uc);
    }
    fp->mxcsr &= ~(EXC_INVALID | (EXC_INVALID << MXCSR_MASK_SHIFT));
    return true;
}

struct sigaction g_previous_trap_handler;

void OnStepTrap(int sig, siginfo_t* info, void* ucontext) {
    if (FinishRobotFpuStepFor(ucontext)) return;
    // Not ours: what was there before.
    if (g_previous_trap_handler.sa_flags & SA_SIGINFO) {
        if (g_previous_trap_handler.sa_sigaction != nullptr) {
            g_previous_trap_handler.sa_sigaction(sig, info, ucontext);
            return;
        }
    } else if (g_previous_trap_handler.sa_handler != SIG_DFL &&
               g_previous_trap_handler.sa_handler != SIG_IGN) {
        g_previous_trap_handler.sa_handler(sig);
        return;
    }
    if (g_previous_trap_handler.sa_handler == SIG_IGN) return;
    signal(SIGTRAP, SIG_DFL);
    raise(SIGTRAP);
}

}  // namespace

bool ResolveRobotFpuTrap(void* ucontext, const char** kind) {
    *kind = FpuTrapKind(ucontext);
    if (ucontext == nullptr) return false;
    auto* uc = static_cast<ucontext_t*>(ucontext);
    auto* fp = uc->uc_mcontext.fpregs;
    if (fp == nullptr) return false;
    const std::uint32_t raised = fp->mxcsr & ~(fp->mxcsr >> MXCSR_MASK_SHIFT) & EXC_ALL;
    // Only SSE's invalid operation is sorted; the rest (denormals, x87) is the robot's trap.
    if (raised != EXC_INVALID) return false;
    SseOp op;
    const bool decoded = DecodeSse(uc, &op);
    bool mark = false;
    if (decoded) {
        if (op.op == OpClass::ToInteger) {
            *kind = "conversion out of range";
            return false;
        }
        const unsigned char* source = op.rm_is_register ? Xmm(uc, op.rm) : op.memory;
        const bool marked_operand =
            AnySignallingNan(source, op.width, op.lanes) ||
            (op.reg_is_source && AnySignallingNan(Xmm(uc, op.reg), op.width, op.lanes));
        if (op.op == OpClass::Arithmetic && marked_operand) {
            *kind = "not-a-number operand";
            return false;
        }
        mark = op.op == OpClass::Arithmetic || op.op == OpClass::Carry;
    }
    // Run the instruction once with the trap off, and come back after it (SIGTRAP).
    t_step.active = true;
    t_step.mark = mark;
    t_step.reg = op.reg;
    t_step.width = op.dst_width;
    t_step.lanes = op.dst_lanes;
    fp->mxcsr |= EXC_INVALID << MXCSR_MASK_SHIFT;
    fp->mxcsr &= ~EXC_INVALID;
    uc->uc_mcontext.gregs[REG_EFL] |= static_cast<greg_t>(EFLAGS_TRAP);
    return true;
}

void InstallRobotFpuStepHandler() {
    static bool installed = false;
    if (installed) return;
    installed = true;
    struct sigaction sa;
    std::memset(&sa, 0, sizeof(sa));
    sa.sa_sigaction = OnStepTrap;
    sa.sa_flags = SA_SIGINFO | SA_ONSTACK;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGTRAP, &sa, &g_previous_trap_handler);
}

#else  // not x86-64: robot code runs in the host's mode, which traps nothing.

RobotFpuMode::RobotFpuMode() : m_saved{} {}
RobotFpuMode::~RobotFpuMode() {}
HostFpuMode::HostFpuMode() : m_saved{} {}
HostFpuMode::~HostFpuMode() {}
bool RobotFpuTrapsEnabled() { return false; }
const char* FpuTrapKind(const void*) { return nullptr; }
bool ResolveRobotFpuTrap(void*, const char** kind) {
    *kind = nullptr;
    return false;
}
void InstallRobotFpuStepHandler() {}

#endif

bool RobotConversionTraps(double value, int to_bits, bool to_signed, const char* to_name) {
    if (std::isnan(value)) return true;
    // long long: libgcc's software conversion on the robot, which never trapped.
    if (to_bits > 32 && std::string_view(to_name).find("long long") != std::string_view::npos)
        return false;
    // Every narrower target is converted to a 32-bit int first (and long was 32 bits).
    // (A conversion truncates, so what lies above -2^31 - 1 still fits.)
    const double low = -2147483649.0;
    const double high = to_signed ? 2147483648.0 : 4294967296.0;
    return !(value > low && value < high);
}

}  // namespace aperios
