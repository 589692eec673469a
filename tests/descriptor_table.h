// FullDescriptorTable: the process's descriptor table filled (under a limit of at most 512)
// until opening fails, for tests of what a server does when it runs out. The descriptors
// and the limit come back with Release() or at the end of the scope, also when an
// assertion ends the test early.
#pragma once

#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <vector>

namespace aibo_test {

class FullDescriptorTable {
public:
    FullDescriptorTable() {
        if (getrlimit(RLIMIT_NOFILE, &m_old_limit) != 0) return;
        rlimit low = m_old_limit;
        low.rlim_cur = std::min<rlim_t>(m_old_limit.rlim_cur, 512);
        if (setrlimit(RLIMIT_NOFILE, &low) != 0) return;
        m_limited = true;
        for (int fd = open("/dev/null", O_RDONLY); fd >= 0; fd = dup(fd)) m_fillers.push_back(fd);
        m_full = errno == EMFILE;
    }
    ~FullDescriptorTable() { Release(); }
    FullDescriptorTable(const FullDescriptorTable&) = delete;
    FullDescriptorTable& operator=(const FullDescriptorTable&) = delete;

    // Every open failed for want of a descriptor.
    bool Full() const { return m_full; }

    void Release() {
        for (int fd : m_fillers) close(fd);
        m_fillers.clear();
        if (m_limited) setrlimit(RLIMIT_NOFILE, &m_old_limit);
        m_limited = false;
    }

private:
    rlimit m_old_limit{};
    bool m_limited = false;
    bool m_full = false;
    std::vector<int> m_fillers;
};

}  // namespace aibo_test
