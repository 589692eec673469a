// FirstTime: whether a key is met for the first time in this process, for the
// one-line-per-call warnings of calls the emulator does not provide or cannot
// serve (so a program that repeats a call cannot flood the log). Thread-safe;
// each caller keeps its own set.
#pragma once

#include <mutex>
#include <set>
#include <string>

namespace aperios {

class FirstTime {
public:
    bool operator()(const std::string& key) {
        std::lock_guard<std::mutex> lock(m_mutex);
        return m_seen.insert(key).second;
    }

private:
    std::mutex m_mutex;
    std::set<std::string> m_seen;
};

}  // namespace aperios
