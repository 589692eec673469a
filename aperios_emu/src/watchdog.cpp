// The watchdog's thread and the report it has the stuck thread write (watchdog.h).
#include "aperios/watchdog.h"

#include <signal.h>

#include <chrono>
#include <cstdio>

#include "aperios/crash.h"

namespace aperios {

namespace {

// The signal the watchdog sends the stuck thread; its handler writes the report there, so
// that the backtrace is the stuck entry's.
const int REPORT_SIGNAL = SIGUSR2;

std::atomic<bool> g_interrupted{false};
// What the report says; written by the watchdog thread before it signals.
char g_reason[256];

void OnReportSignal(int) { ReportObjectFault(g_reason); }

}  // namespace

void Watchdog::NoteInterrupt() { g_interrupted.store(true, std::memory_order_relaxed); }

Watchdog::Watchdog(const Kernel& kernel, WatchdogOptions options)
    : m_kernel(kernel), m_options(options), m_runner_thread(pthread_self()) {
    // With the limit off the thread still runs: SIGINT and SIGTERM must end a stuck entry.
    struct sigaction sa {};
    sa.sa_handler = OnReportSignal;
    sa.sa_flags = SA_ONSTACK;
    sigemptyset(&sa.sa_mask);
    sigaction(REPORT_SIGNAL, &sa, nullptr);
    m_thread = std::thread([this] { Watch(); });
}

Watchdog::~Watchdog() {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_done = true;
    }
    m_wake.notify_all();
    if (m_thread.joinable()) m_thread.join();
}

void Watchdog::Watch() {
    using Clock = std::chrono::steady_clock;
    const auto POLL = std::chrono::milliseconds(50);
    std::uint64_t seen = 0;
    Clock::time_point since = Clock::now();
    bool interrupted = false;
    Clock::time_point interrupted_at;
    std::unique_lock<std::mutex> lock(m_mutex);
    while (!m_wake.wait_for(lock, POLL, [this] { return m_done; })) {
        const Clock::time_point now = Clock::now();
        const std::uint64_t running = m_kernel.RunningEntry();
        if (running != seen) {
            seen = running;
            since = now;
        }
        if (!interrupted && g_interrupted.load(std::memory_order_relaxed)) {
            interrupted = true;
            interrupted_at = now;
        }
        if (running == 0) continue;
        const double in_entry = std::chrono::duration<double>(now - since).count();
        const double since_signal = std::chrono::duration<double>(now - interrupted_at).count();
        if (m_options.entry_limit_s > 0.0 && in_entry > m_options.entry_limit_s) {
            std::snprintf(g_reason, sizeof(g_reason),
                          "no return within %g s of wall time (the watchdog; aibo-robot "
                          "--watchdog SECONDS sets the limit)",
                          m_options.entry_limit_s);
        } else if (interrupted && since_signal > INTERRUPT_GRACE_S &&
                   in_entry > INTERRUPT_GRACE_S) {
            std::snprintf(g_reason, sizeof(g_reason),
                          "interrupted (SIGINT or SIGTERM), and no return within %g s of it",
                          INTERRUPT_GRACE_S);
        } else {
            continue;
        }
        pthread_kill(m_runner_thread, REPORT_SIGNAL);
        // The report ends the process; should the stuck thread block the signal, end anyway.
        m_wake.wait_for(lock, std::chrono::seconds(2), [this] { return m_done; });
        if (m_done) return;
        std::fprintf(stderr, "aibo-robot: the stuck thread did not report; exiting\n");
        _exit(EXIT_OBJECT_CRASHED);
    }
}

}  // namespace aperios
