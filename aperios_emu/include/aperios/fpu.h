// The floating-point unit as robot code sees it.
//
// On the robot a floating-point exception ends the run like any other CPU exception
// (Programmer's Guide 5.2.1 lists "Floating-point exception" among the CPU exceptions that
// shut the system down). Aperios runs objects with none of the IEEE traps enabled and with
// denormalized results flushed to zero: the exception monitor's cp1 dump shows fp_csr
// 0x01000000, only FS set (Programmer's Guide 5.2.5, "cp1"). What still traps there is the
// R4000's unimplemented operation, which no enable bit masks: a denormalized or NaN operand,
// and a float to integer conversion out of range; Sony's sample Crash provokes exactly
// these ("overflow on convert", "use not-a-number source", "use denormalized number source").
//
// The x86 FPU traps nothing by default. RobotFpuMode gives robot code the part of the
// robot's behaviour that x86 can give exactly: the denormal-operand trap, with results
// flushed to zero as FS does. x86 has no trap for a quiet NaN operand, nor one for a
// conversion out of range apart from its invalid-operation trap, and that one also fires
// where the robot goes on: at a NaN's making (0/0, inf-inf), which the robot's FPU, its V
// enable off, answers with a NaN. Libraries do that on purpose (libxml2's xmlXPathInit makes
// its NaN constant as 0.0/0.0 at start-up; Tekkotsu's ERS-210 build runs it in a global
// constructor), so with that trap on, programs that ran on the robot would stop here. So
// Sony's Crash cases "use not-a-number source" and "overflow on convert" run through here
// (a NaN, and the x86 conversion's 0x80000000), and "use denormalized number source" traps as
// on the robot. Overflow and division by zero give infinity on both, untrapped.
//
// The emulator's own code (rendering, physics, the world link) must never trap: the kernel
// puts robot objects' entries under RobotFpuMode and system objects' entries under
// HostFpuMode, each restoring the mode it found when it ends. Both are per thread, as the
// FPU's control registers are.
#pragma once

namespace aperios {

// The floating-point environment saved by one mode guard (x87 environment and MXCSR).
struct FpuState {
    alignas(16) unsigned char bytes[32];
};

// While alive, the calling thread's FPU traps as the robot's does (see above).
class RobotFpuMode {
public:
    RobotFpuMode();
    ~RobotFpuMode();
    RobotFpuMode(const RobotFpuMode&) = delete;
    RobotFpuMode& operator=(const RobotFpuMode&) = delete;

private:
    FpuState m_saved;
};

// While alive, the calling thread's FPU traps nothing (the host's default), even inside a
// robot entry: for emulator code that a robot entry calls.
class HostFpuMode {
public:
    HostFpuMode();
    ~HostFpuMode();
    HostFpuMode(const HostFpuMode&) = delete;
    HostFpuMode& operator=(const HostFpuMode&) = delete;

private:
    FpuState m_saved;
};

// Whether the calling thread's FPU now traps as the robot's does (for tests).
bool RobotFpuTrapsEnabled();

// What a floating-point trap was, from the FPU state its signal handler received
// (ucontext_t*): "invalid operation", "denormalized operand", ..., or null when unknown.
const char* FpuTrapKind(const void* ucontext);

}  // namespace aperios
