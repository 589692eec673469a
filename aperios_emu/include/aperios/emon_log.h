// EMON.LOG: what the robot's exception monitor leaves on the memory stick.
//
// On a CPU exception the robot stops every object, runs the commands of
// /OPEN-R/SYSTEM/CONF/EMON.CFG and turns itself off. The default EMON.CFG writes the output
// of `exception`, `cp0`, `cp1`, `objs` and `dstack -max 0x4000 -r 0x40` to
// /MS/OPEN-R/EMON.LOG (Programmer's Guide 5.2.2.1); the format of each is in 5.2.5, and
// Sony's emonLogParser finds the crashing object from "[object info] context:" and the
// line of "[object list]" with that context ID (5.2.3).
//
// The emulator writes the same sections with what it honestly knows; a value it does not
// have is written "----------", as the monitor itself writes registers it cannot show.
// What stands for what:
// - exception code: the MIPS Cause ExcCode the host's signal stands for (a read segfault is
//   2 "TLB exception (load or instruction fetch)", a floating-point trap 15, ...), and
//   Cause holds it (ExcCode << 2); the floating-point trap's kind (from the x86 FPU) follows
//   in parentheses;
// - time stamp: the kernel's virtual time in microseconds (the robot's is its own clock);
// - badvaddr, epc, sp and the register dump: host x86-64 addresses and registers, named as
//   x86-64 names them (there are no MIPS registers to show: no gp, no ra);
// - context ID: the object's OID (the emulator has one context per object); thread ID: the
//   host thread every object runs on; execution space ID: the host address its code is
//   loaded at;
// - fp_csr: the robot's mode as the emulator keeps it (FS set, no IEEE trap enabled), with
//   the unimplemented-operation cause (E) set for a floating-point trap, which is what the
//   robot's FPU reports for the cases the emulator traps (aperios/fpu.h).
// Only CPU exceptions write it: abort(), an uncaught exception, exit() and the watchdog are
// reported on stderr alone. EMON.CFG is not read: the default commands are what is written.
#pragma once

#include <cstdint>

namespace aperios {

class Kernel;

// One CPU exception as the emulator saw it.
struct EmonFault {
    int exception_code = 0;          // MIPS Cause ExcCode
    const char* fpu_kind = nullptr;  // for exception 15: "invalid operation", ...
    bool has_badvaddr = false;       // a memory fault: badvaddr holds its address (host)
    std::uintptr_t badvaddr = 0;
    const void* ucontext = nullptr;  // the signal's ucontext_t: epc, sp, registers
};

// The MIPS name of an exception code ("TLB exception (store)", ...); "unknown exception"
// for codes that have none.
const char* EmonExceptionName(int code);

// Writes EMON.LOG to fd for a fault in kernel k's running object (k may be null), stack
// bounds [stack_lo, stack_hi) of the faulting thread when known (else both 0). Formats into
// fixed buffers and writes with write(2): it runs in a signal handler.
void WriteEmonLog(int fd, const EmonFault& fault, const Kernel* k, std::uintptr_t stack_lo,
                  std::uintptr_t stack_hi);

}  // namespace aperios
