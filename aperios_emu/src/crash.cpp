// Crash reports: signal handlers and the terminate handler.
#include "aperios/crash.h"

#include <cxxabi.h>
#include <dlfcn.h>
#include <execinfo.h>
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <ucontext.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <typeinfo>

#include "aperios/emon_log.h"
#include "aperios/fpu.h"
#include "aperios/kernel.h"

namespace aperios {

namespace {

const char* g_program = "aibo-robot";
// Where EMON.LOG goes (host path), empty for none; and the robot's name for it.
char g_emon_log[4096];
const char* const EMON_LOG_ROBOT_PATH = "/MS/OPEN-R/EMON.LOG";
// The stack of the thread that installed the handlers (the kernel's), for EMON.LOG's dump.
std::uintptr_t g_stack_lo = 0;
std::uintptr_t g_stack_hi = 0;
pthread_t g_kernel_thread;

void WriteAll(const char* text) {
    size_t n = std::strlen(text);
    while (n > 0) {
        ssize_t w = write(STDERR_FILENO, text, n);
        if (w <= 0) return;
        text += w;
        n -= static_cast<size_t>(w);
    }
}

// One frame: function (demangled) and the file it is in, robot objects named
// by their path on the memory stick rather than the loader's /proc/self/fd.
void WriteFrame(int index, void* address, const Kernel* k) {
    Dl_info info;
    std::memset(&info, 0, sizeof(info));
    char line[768];
    if (dladdr(address, &info) == 0) {
        std::snprintf(line, sizeof(line), "  #%-2d %p\n", index, address);
        WriteAll(line);
        return;
    }
    const char* file = info.dli_fname ? info.dli_fname : "?";
    if (k != nullptr) {
        for (OID oid : k->Objects()) {
            const ObjectInfo* object = k->Object(oid);
            if (!object->image.empty() && object->image == file) file = object->file.c_str();
        }
    }
    int status = 0;
    char* name =
        info.dli_sname ? abi::__cxa_demangle(info.dli_sname, nullptr, nullptr, &status) : nullptr;
    const char* function = name ? name : (info.dli_sname ? info.dli_sname : "??");
    std::uintptr_t base =
        reinterpret_cast<std::uintptr_t>(info.dli_saddr ? info.dli_saddr : info.dli_fbase);
    std::snprintf(line, sizeof(line), "  #%-2d %p in %s+0x%lx (%s)\n", index, address, function,
                  static_cast<unsigned long>(reinterpret_cast<std::uintptr_t>(address) - base),
                  file);
    std::free(name);
    WriteAll(line);
}

// What the report is doing, for a fault inside it.
const char* volatile g_report_stage = "backtrace";

// A fault while the report walks a broken stack: the report so far stands, and the status is
// still the object's.
void OnFaultInReport(int) {
    char line[128];
    std::snprintf(line, sizeof(line), "  (%s cut short: the stack cannot be walked)\n",
                  g_report_stage);
    WriteAll(line);
    _exit(EXIT_OBJECT_CRASHED);
}

// The robot's exception monitor writes EMON.LOG for a CPU exception (aperios/emon_log.h).
void WriteEmonLogFile(const EmonFault& fault, const Kernel* k) {
    if (g_emon_log[0] == 0) return;
    g_report_stage = "EMON.LOG";
    int fd = open(g_emon_log, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) {
        char line[256];
        std::snprintf(line, sizeof(line), "%s: cannot write %s: %s\n", g_program,
                      EMON_LOG_ROBOT_PATH, strerror(errno));
        WriteAll(line);
        return;
    }
    const bool own_stack = pthread_equal(pthread_self(), g_kernel_thread) != 0;
    WriteEmonLog(fd, fault, k, own_stack ? g_stack_lo : 0, own_stack ? g_stack_hi : 0);
    close(fd);
    char line[128];
    std::snprintf(line, sizeof(line), "%s: exception monitor log written to %s\n", g_program,
                  EMON_LOG_ROBOT_PATH);
    WriteAll(line);
}

// Not strictly async-signal-safe (it formats with snprintf), but the process
// is about to end and a readable report is worth the risk.
// fault: the CPU exception it was, null for faults that are none (abort, exit, ...).
[[noreturn]] void Report(const char* what, const EmonFault* fault = nullptr) {
    struct sigaction guard;
    std::memset(&guard, 0, sizeof(guard));
    guard.sa_handler = OnFaultInReport;
    guard.sa_flags = SA_ONSTACK | SA_NODEFER;
    sigemptyset(&guard.sa_mask);
    sigset_t faults;
    sigemptyset(&faults);
    for (int sig : {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT}) {
        sigaction(sig, &guard, nullptr);
        sigaddset(&faults, sig);
    }
    // Inside the handler of the first fault its signal is blocked, and a second one would
    // kill the process outright.
    pthread_sigmask(SIG_UNBLOCK, &faults, nullptr);
    std::fflush(stdout);
    char line[1024];
    const Kernel* k = ActiveKernel();
    const ObjectInfo* object = k != nullptr ? k->CurrentObject() : nullptr;
    if (object != nullptr) {
        std::snprintf(
            line, sizeof(line), "%s: object %s (%s, oid %08lx) crashed in entry %s: %s\n",
            g_program, object->name.c_str(), object->file.c_str(),
            static_cast<unsigned long>(reinterpret_cast<std::uintptr_t>(object->oid.GetAddress())),
            k->CurrentEntryName(), what);
    } else {
        std::snprintf(line, sizeof(line), "%s: crashed outside any robot object: %s\n", g_program,
                      what);
    }
    WriteAll(line);
    WriteAll("backtrace:\n");
    void* frames[64];
    int n = backtrace(frames, 64);
    for (int i = 0; i < n; ++i) WriteFrame(i, frames[i], k);
    if (fault != nullptr) WriteEmonLogFile(*fault, k);
    _exit(EXIT_OBJECT_CRASHED);
}

// Whether the faulting access was a write (x86-64's page-fault error code, bit 1).
bool WasWrite(const void* ucontext) {
#if defined(__x86_64__)
    if (ucontext == nullptr) return false;
    return (static_cast<const ucontext_t*>(ucontext)->uc_mcontext.gregs[REG_ERR] & 2) != 0;
#else
    (void)ucontext;
    return false;
#endif
}

// The MIPS exception the host's signal stands for (EmonExceptionName).
int MipsExceptionCode(int sig, const siginfo_t* info, const void* ucontext) {
    const bool write = WasWrite(ucontext);
    switch (sig) {
        case SIGSEGV:
            if (info->si_code == SEGV_ACCERR && write) return 1;  // TLB modification
            return write ? 3 : 2;
        case SIGBUS:
            if (info->si_code == BUS_ADRALN) return write ? 5 : 4;
            return 7;
        case SIGILL: return 10;
        case SIGFPE:
            // Integer division: MIPS code checks its divisor with a trap instruction.
            if (info->si_code == FPE_INTDIV || info->si_code == FPE_INTOVF) return 13;
            return 15;
        default: return 0;
    }
}

// What kind of floating-point trap: from the FPU's own state, else from the signal.
const char* FpeKind(const siginfo_t* info, const void* ucontext) {
    switch (info->si_code) {
        case FPE_INTDIV: return "integer division by zero";
        case FPE_INTOVF: return "integer overflow";
        default: break;
    }
    if (const char* kind = FpuTrapKind(ucontext)) return kind;
    switch (info->si_code) {
        case FPE_FLTINV: return "invalid operation";
        case FPE_FLTDIV: return "division by zero";
        case FPE_FLTOVF: return "overflow";
        case FPE_FLTUND: return "underflow";
        case FPE_FLTRES: return "inexact result";
        default: return "unknown kind";
    }
}

void OnSignal(int sig, siginfo_t* info, void* ucontext) {
    char what[160];
    EmonFault fault;
    fault.exception_code = MipsExceptionCode(sig, info, ucontext);
    fault.ucontext = ucontext;
    if (sig == SIGSEGV || sig == SIGBUS) {
        std::snprintf(what, sizeof(what), "%s at address %p", strsignal(sig), info->si_addr);
        fault.has_badvaddr = true;
        fault.badvaddr = reinterpret_cast<std::uintptr_t>(info->si_addr);
    } else if (sig == SIGFPE) {
        const char* kind = FpeKind(info, ucontext);
        // The invalid-operation trap is also taken where the robot goes on (aperios/fpu.h).
        if (info->si_code != FPE_INTDIV && info->si_code != FPE_INTOVF) {
            const char* robot_kind = nullptr;
            if (ResolveRobotFpuTrap(ucontext, &robot_kind)) return;
            if (robot_kind != nullptr) kind = robot_kind;
        }
        std::snprintf(what, sizeof(what), "%s (%s) at instruction %p", strsignal(sig), kind,
                      info->si_addr);
        if (fault.exception_code == 15) fault.fpu_kind = kind;
    } else {
        std::snprintf(what, sizeof(what), "%s", strsignal(sig));
    }
    Report(what, sig == SIGABRT ? nullptr : &fault);
}

void OnTerminate() {
    char what[512] = "std::terminate called";
    if (std::exception_ptr e = std::current_exception()) {
        const std::type_info* type = abi::__cxa_current_exception_type();
        int status = 0;
        char* name = type ? abi::__cxa_demangle(type->name(), nullptr, nullptr, &status) : nullptr;
        const char* type_name = name ? name : (type ? type->name() : "unknown");
        try {
            std::rethrow_exception(e);
        } catch (const std::exception& ex) {
            std::snprintf(what, sizeof(what), "uncaught exception %s: %s", type_name, ex.what());
        } catch (...) {
            std::snprintf(what, sizeof(what), "uncaught exception of type %s", type_name);
        }
        std::free(name);
    }
    Report(what);
}

// exit() called by an object ends the whole robot with the object's status, which would read
// as the runner's own (2: bad input): it is the object's fault, and reported as such.
void OnExit(int status, void*) {
    const Kernel* k = ActiveKernel();
    if (k == nullptr || k->CurrentObject() == nullptr) return;
    char what[64];
    std::snprintf(what, sizeof(what), "the object called exit(%d)", status);
    Report(what);
}

}  // namespace

void ReportObjectFault(const char* what) { Report(what); }

void ReportFpuException(const char* kind, const char* detail, void* ucontext) {
    char what[640];
    std::snprintf(what, sizeof(what), "%s (%s): %s", strsignal(SIGFPE), kind, detail);
    EmonFault fault;
    fault.exception_code = 15;
    fault.fpu_kind = kind;
    fault.ucontext = ucontext;
    Report(what, &fault);
}

void SetEmonLogFile(const std::filesystem::path& host_path) {
    std::snprintf(g_emon_log, sizeof(g_emon_log), "%s", host_path.c_str());
}

void InstallCrashHandlers(const char* program) {
    g_program = program;
    g_kernel_thread = pthread_self();
    pthread_attr_t attr;
    if (pthread_getattr_np(pthread_self(), &attr) == 0) {
        void* base = nullptr;
        size_t size = 0;
        if (pthread_attr_getstack(&attr, &base, &size) == 0) {
            g_stack_lo = reinterpret_cast<std::uintptr_t>(base);
            g_stack_hi = g_stack_lo + size;
        }
        pthread_attr_destroy(&attr);
    }
    // A stack overflow leaves no stack for the handler; give it its own.
    static char alt_stack[64 * 1024];
    stack_t ss;
    ss.ss_sp = alt_stack;
    ss.ss_size = sizeof(alt_stack);
    ss.ss_flags = 0;
    sigaltstack(&ss, nullptr);
    struct sigaction sa;
    std::memset(&sa, 0, sizeof(sa));
    sa.sa_sigaction = OnSignal;
    sa.sa_flags = SA_SIGINFO | SA_ONSTACK | SA_RESETHAND;
    sigemptyset(&sa.sa_mask);
    for (int sig : {SIGSEGV, SIGBUS, SIGILL, SIGABRT}) sigaction(sig, &sa, nullptr);
    // A floating-point trap may be one the robot does not take, after which the handler
    // returns and must stay (aperios/fpu.h).
    sa.sa_flags = SA_SIGINFO | SA_ONSTACK;
    sigaction(SIGFPE, &sa, nullptr);
    InstallRobotFpuStepHandler();
    std::set_terminate(OnTerminate);
    on_exit(OnExit, nullptr);
}

}  // namespace aperios
