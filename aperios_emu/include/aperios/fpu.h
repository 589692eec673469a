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
// The x86 FPU traps nothing by default, and x86 has no trap for a quiet NaN operand. So
// RobotFpuMode gives robot code the robot's three traps this way:
// - A denormalized operand: x86's denormal-operand trap, with results flushed to zero as FS
//   does. Exact.
// - A NaN operand: x86's invalid-operation trap (SSE only) is on, and it fires both where the robot
//   makes a NaN (0/0, inf-inf, 0*inf, the root of a negative: the robot, its V enable off, answers
//   with a NaN and goes on) and where an operand is a signalling NaN. The trap's handler
//   (ResolveRobotFpuTrap) decodes the SSE instruction: where a NaN is made, it lets the instruction
//   run once more with the trap off (single-stepped) and marks the NaN it made as signalling (on
//   the step's SIGTRAP: InstallRobotFpuStepHandler); where an arithmetic operand is such a marked
//   NaN, that is the robot's trap. Moves keep the mark; a NaN carried from float to double or
//   through min/max keeps it too; comparisons with it answer "unordered" without a trap (assumed:
//   the R4000's C.cond compares quiet NaNs itself). Libraries do make NaNs on purpose (libxml2's
//   xmlXPathInit makes its NaN constant as 0.0/0.0 at start-up): making one goes on as on the
//   robot; only using it stops the run. Not covered: a NaN that was never made by an instruction in
//   robot mode (a constant, one read from a file, one made in the emulator's own code) is a quiet
//   NaN and runs through, and x87 code (long double) traps only denormals.
// - A float to integer conversion out of range: robot code is compiled with
//   -fsanitize=float-cast-overflow (the SDK's compiler wrappers, openr_add_object), whose check
//   calls __ubsan_handle_float_cast_overflow, defined by the emulator: it takes the robot's range,
//   not C's (the robot converts to a 32-bit int in hardware: a 32-bit target traps outside [-2^31,
//   2^31), an unsigned one outside [-2^31, 2^32), as GCC converts to unsigned where the target has
//   only a signed conversion; long is 32 bits on the robot; long long went through libgcc's
//   software conversion, which never trapped), and ends the run naming the source line. Host code
//   converting out of the x86 64-bit range in robot mode takes the invalid trap, also reported.
//   The wrappers add the flag to compiles only (`-c`), so that no sanitizer runtime is linked:
//   a command that compiles and links at once gets no conversion checks.
// Overflow and division by zero give infinity on both, untrapped.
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

// For a SIGFPE handler (ucontext: its ucontext_t*): true when the trap is one the robot does
// not take (a NaN made, a marked NaN carried or compared): the instruction is set up to run
// again with the trap off and the handler should return. False: the robot's trap; *kind
// then says which ("not-a-number operand", "conversion out of range", "denormalized
// operand", ...).
bool ResolveRobotFpuTrap(void* ucontext, const char** kind);

// Installs the SIGTRAP handler that ends what ResolveRobotFpuTrap began (marks the NaN, puts
// the trap back); a SIGTRAP that is not its own is passed on to the handler found before.
void InstallRobotFpuStepHandler();

// A float to integer conversion of robot code (as -fsanitize=float-cast-overflow reports it):
// whether the robot's FPU would trap on it. to_bits, to_signed, to_name: the target type's
// width on the host, signedness and C name ('long int' was 32 bits on the robot).
bool RobotConversionTraps(double value, int to_bits, bool to_signed, const char* to_name);

}  // namespace aperios
