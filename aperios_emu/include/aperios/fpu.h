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
// The x86 FPU traps nothing by default. RobotFpuMode gives robot code the nearest x86 mode:
// the invalid-operation trap (NaN from 0/0 or inf-inf, a signalling NaN operand, an ordered
// compare with a NaN, a conversion to int out of range) and the denormal-operand trap, with
// results flushed to zero as FS does. What does not match: a quiet NaN operand in arithmetic
// traps on the robot but not here; 0/0 traps here, and may not on the robot; overflow and
// division by zero give infinity on both, untrapped. A float converted to a 32-bit unsigned
// int goes through a 64-bit conversion on x86-64, so it traps only beyond 2^63.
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
