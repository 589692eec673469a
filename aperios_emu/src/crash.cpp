// Crash reports: signal handlers and the terminate handler.
#include "aperios/crash.h"

#include <cxxabi.h>
#include <dlfcn.h>
#include <execinfo.h>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <typeinfo>

#include "aperios/kernel.h"

namespace aperios {

namespace {

const char* g_program = "aibo-robot";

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

// A fault while the report walks a broken stack: the report so far stands, and the status is
// still the object's.
void OnFaultInReport(int) {
    WriteAll("  (backtrace cut short: the stack cannot be walked)\n");
    _exit(EXIT_OBJECT_CRASHED);
}

// Not strictly async-signal-safe (it formats with snprintf), but the process
// is about to end and a readable report is worth the risk.
[[noreturn]] void Report(const char* what) {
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
    _exit(EXIT_OBJECT_CRASHED);
}

void OnSignal(int sig, siginfo_t* info, void*) {
    char what[128];
    if (sig == SIGSEGV || sig == SIGBUS) {
        std::snprintf(what, sizeof(what), "%s at address %p", strsignal(sig), info->si_addr);
    } else {
        std::snprintf(what, sizeof(what), "%s", strsignal(sig));
    }
    Report(what);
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

void InstallCrashHandlers(const char* program) {
    g_program = program;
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
    for (int sig : {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT}) sigaction(sig, &sa, nullptr);
    std::set_terminate(OnTerminate);
    on_exit(OnExit, nullptr);
}

}  // namespace aperios
