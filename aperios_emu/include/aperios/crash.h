// What happens when a robot object crashes.
//
// A segfault, bus error, illegal instruction, floating-point trap or abort()
// inside an object, or an exception no handler takes, ends the run with one
// report on stderr: which object, which of its entries, what happened, and a
// backtrace; then the process exits with EXIT_OBJECT_CRASHED. A CPU exception (a
// segfault, bus error, illegal instruction or floating-point trap) also leaves EMON.LOG on
// the stick, as the robot's exception monitor does (aperios/emon_log.h).
#pragma once

#include <filesystem>

namespace aperios {

constexpr int EXIT_OBJECT_CRASHED = 3;

// Installs the handlers for the process; program prefixes the report. Call it on the thread
// that runs the kernel.
void InstallCrashHandlers(const char* program);

// The host file that stands for /MS/OPEN-R/EMON.LOG; none is written until this is set.
void SetEmonLogFile(const std::filesystem::path& host_path);

// Writes the report for the running object and entry (what: what went wrong) with a
// backtrace of the calling thread, and ends the process with EXIT_OBJECT_CRASHED. For
// faults found by other means than a signal: the watchdog, an object calling exit().
[[noreturn]] void ReportObjectFault(const char* what);

// The same for a floating-point exception found without a signal (a conversion the robot's
// FPU would trap, aperios/fpu.h): exception 15 in EMON.LOG with kind, detail after it in the
// report; ucontext: the registers for EMON.LOG (a ucontext_t*), or null.
[[noreturn]] void ReportFpuException(const char* kind, const char* detail, void* ucontext);

}  // namespace aperios
