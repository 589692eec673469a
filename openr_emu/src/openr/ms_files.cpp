// ms_files.cpp: the file-call wrappers robot objects are linked with, which
// make "/MS/..." paths reach the host folder that stands for the stick.
//
// mkbin links every robot object with one -Wl,--wrap=NAME per call below
// (OPENR_WRAP_SYMBOLS in cmake/OpenR.cmake), so a robot's call to open() lands in
// __wrap_open() here. This file itself is not linked with --wrap, so its calls
// to ::open and the rest reach libc directly.
//
// Each wrapper maps a /MS path with aperios::ProcessMsRoot(): Resolve for a
// file that must exist, ResolveForCreate when the call may create one (open
// with O_CREAT, fopen for writing or appending, mkdir, rename's target), since
// the stick is FAT and robot code spells names in any case. Other paths pass
// through untouched. A /MS path that does not resolve fails the way libc
// would for a missing file: errno = ENOENT and the call's failure value.
#include "aperios/ms_files.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <optional>
#include <string>

#include "aperios/ms_path.h"

namespace {

enum class Access { EXISTING, CREATE };

// The path a call hands to libc. No exception may leave a wrapper: the
// callers are C and C++ robot code that expects errno.
class HostPath {
public:
    HostPath(const char* robot_path, Access access) : m_path(robot_path) {
        // A null path goes to libc as it is, which answers EFAULT as unwrapped.
        if (robot_path == nullptr || !aperios::MsPath::IsRobotPath(robot_path)) return;
        m_valid = false;
        try {
            const aperios::MsPath* root = aperios::ProcessMsRoot();
            std::optional<std::filesystem::path> host;
            if (root != nullptr) {
                host = access == Access::CREATE ? root->ResolveForCreate(robot_path)
                                                : root->Resolve(robot_path);
            }
            if (!host) {
                errno = ENOENT;
                return;
            }
            m_storage = host->string();
            m_path = m_storage.c_str();
            m_valid = true;
        } catch (...) {  // Only allocation can throw here.
            errno = ENOMEM;
        }
    }
    HostPath(const HostPath&) = delete;
    HostPath& operator=(const HostPath&) = delete;

    // False when a /MS path did not resolve; errno is then set.
    bool Valid() const { return m_valid; }
    const char* CStr() const { return m_path; }

private:
    const char* m_path;
    std::string m_storage;
    bool m_valid = true;
};

bool OpenTakesMode(int flags) {
#ifdef O_TMPFILE
    if ((flags & O_TMPFILE) == O_TMPFILE) return true;
#endif
    return (flags & O_CREAT) != 0;
}

// fopen modes "w..." and "a..." create the file; "r..." needs it to exist.
Access FopenAccess(const char* mode) {
    return (mode != nullptr && (mode[0] == 'w' || mode[0] == 'a')) ? Access::CREATE
                                                                   : Access::EXISTING;
}

}  // namespace

extern "C" {

int __wrap_open(const char* path, int flags, ...) {
    mode_t mode = 0;
    if (OpenTakesMode(flags)) {
        va_list args;
        va_start(args, flags);
        // mode_t is promoted to int through "...", as glibc's own open reads it.
        mode = static_cast<mode_t>(va_arg(args, int));
        va_end(args);
    }
    HostPath host(path, (flags & O_CREAT) != 0 ? Access::CREATE : Access::EXISTING);
    if (!host.Valid()) return -1;
    return ::open(host.CStr(), flags, mode);
}

int __wrap_open64(const char* path, int flags, ...) {
    mode_t mode = 0;
    if (OpenTakesMode(flags)) {
        va_list args;
        va_start(args, flags);
        mode = static_cast<mode_t>(va_arg(args, int));
        va_end(args);
    }
    HostPath host(path, (flags & O_CREAT) != 0 ? Access::CREATE : Access::EXISTING);
    if (!host.Valid()) return -1;
    return ::open64(host.CStr(), flags, mode);
}

FILE* __wrap_fopen(const char* path, const char* mode) {
    HostPath host(path, FopenAccess(mode));
    if (!host.Valid()) return nullptr;
    return ::fopen(host.CStr(), mode);
}

FILE* __wrap_fopen64(const char* path, const char* mode) {
    HostPath host(path, FopenAccess(mode));
    if (!host.Valid()) return nullptr;
    return ::fopen64(host.CStr(), mode);
}

DIR* __wrap_opendir(const char* path) {
    HostPath host(path, Access::EXISTING);
    if (!host.Valid()) return nullptr;
    return ::opendir(host.CStr());
}

int __wrap_stat(const char* path, struct stat* buf) {
    HostPath host(path, Access::EXISTING);
    if (!host.Valid()) return -1;
    return ::stat(host.CStr(), buf);
}

int __wrap_lstat(const char* path, struct stat* buf) {
    HostPath host(path, Access::EXISTING);
    if (!host.Valid()) return -1;
    return ::lstat(host.CStr(), buf);
}

int __wrap_access(const char* path, int amode) {
    HostPath host(path, Access::EXISTING);
    if (!host.Valid()) return -1;
    return ::access(host.CStr(), amode);
}

int __wrap_unlink(const char* path) {
    HostPath host(path, Access::EXISTING);
    if (!host.Valid()) return -1;
    return ::unlink(host.CStr());
}

int __wrap_remove(const char* path) {
    HostPath host(path, Access::EXISTING);
    if (!host.Valid()) return -1;
    return ::remove(host.CStr());
}

int __wrap_rename(const char* old_path, const char* new_path) {
    HostPath host_old(old_path, Access::EXISTING);
    if (!host_old.Valid()) return -1;
    HostPath host_new(new_path, Access::CREATE);
    if (!host_new.Valid()) return -1;
    return ::rename(host_old.CStr(), host_new.CStr());
}

int __wrap_mkdir(const char* path, mode_t mode) {
    HostPath host(path, Access::CREATE);
    if (!host.Valid()) return -1;
    return ::mkdir(host.CStr(), mode);
}

int __wrap_rmdir(const char* path) {
    HostPath host(path, Access::EXISTING);
    if (!host.Valid()) return -1;
    return ::rmdir(host.CStr());
}

}  // extern "C"
