// The watchdog: an object's entry that never returns (a `for (;;) {}` in a timer handler)
// would hold the robot's one thread for ever, and with it SIGINT, SIGTERM and every other
// object. A thread of its own watches the kernel's running entry (Kernel::RunningEntry).
//
// Virtual time stands still while an entry runs (it advances between dispatches), so the
// limit is the wall time one entry may take: a default far above what any handler of a
// 2004 robot program needs on a PC (an entry of the ERS-210 had a fraction of its 8 ms
// frame), changed with aibo-robot --watchdog SECONDS (0: off). An entry past the limit is
// reported as the object's crash: the object, the entry, a backtrace of the stuck thread,
// exit status EXIT_OBJECT_CRASHED. After SIGINT or SIGTERM an entry has INTERRUPT_GRACE_S to
// return before the same report ends the run, so that a signal ends every run within about
// a second whatever a handler does.
#pragma once

#include <pthread.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "aperios/kernel.h"

namespace aperios {

struct WatchdogOptions {
    // Wall seconds one entry may run; 0: no limit (a signal still ends a stuck entry).
    double entry_limit_s = 30.0;
};

constexpr double INTERRUPT_GRACE_S = 1.0;

class Watchdog {
public:
    // Watches kernel's entries from a thread of its own; the calling thread is the one that
    // runs them (and is signalled to report when one is stuck).
    Watchdog(const Kernel& kernel, WatchdogOptions options);
    ~Watchdog();
    Watchdog(const Watchdog&) = delete;
    Watchdog& operator=(const Watchdog&) = delete;

    // SIGINT or SIGTERM arrived: from now on an entry has INTERRUPT_GRACE_S. Safe to call
    // from a signal handler.
    static void NoteInterrupt();

private:
    void Watch();

    const Kernel& m_kernel;
    WatchdogOptions m_options;
    pthread_t m_runner_thread;
    std::mutex m_mutex;
    std::condition_variable m_wake;
    bool m_done = false;
    std::thread m_thread;
};

}  // namespace aperios
