// What an acceptor does when accept fails (the process is out of file descriptors, the
// kernel out of memory): it waits RETRY before the next try instead of trying again at once,
// which would spin the thread at full speed on the one pending connection the kernel keeps
// offering, and it says so once per LOG_INTERVAL with the count of failures in between.
// Shared by the world server's and the monitor's acceptors.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace world::detail {

class AcceptBackoff {
public:
    static constexpr std::chrono::milliseconds RETRY{100};
    static constexpr std::chrono::milliseconds LOG_INTERVAL{1000};

    // A failed accept at now: the line to log ("" to stay quiet this time).
    std::string OnFailure(const std::string& error, std::chrono::steady_clock::time_point now) {
        ++m_failures;
        if (m_logged && now - m_last_log < LOG_INTERVAL) return {};
        std::string line = "accept failed: " + error;
        if (m_failures > 1) {
            line += " (" + std::to_string(m_failures) + " times since the last report)";
        }
        line += "; retrying every " + std::to_string(RETRY.count()) + " ms";
        m_logged = true;
        m_last_log = now;
        m_failures = 0;
        return line;
    }

    // An accept succeeded: the next failure is reported at once.
    void OnSuccess() {
        m_logged = false;
        m_failures = 0;
    }

private:
    bool m_logged = false;
    std::chrono::steady_clock::time_point m_last_log;
    uint64_t m_failures = 0;
};

}  // namespace world::detail
