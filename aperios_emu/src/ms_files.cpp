// ms_files.cpp: the path mapping behind the libc file entry points of
// ms_files.c, which every file call of the robot's process reaches.
//
// A /MS path maps with aperios::ProcessMsRoot(): Resolve for a file that must
// exist, ResolveForCreate when the call may create one, since the stick is
// FAT and robot code spells names in any case. Mapping itself makes file
// calls (std::filesystem stats and lists the stick's folders); those reach
// ms_files.c again and pass straight through, even where the stick's host
// folder is itself named /MS.
#include "aperios/ms_files.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>

#include "aperios/ms_path.h"

namespace {

thread_local bool t_mapping = false;

class MappingGuard {
public:
    MappingGuard() { t_mapping = true; }
    ~MappingGuard() { t_mapping = false; }
    MappingGuard(const MappingGuard&) = delete;
    MappingGuard& operator=(const MappingGuard&) = delete;
};

}  // namespace

// No exception may leave here: the callers are C and C++ code that expects errno.
extern "C" int AperiosMapMsPath(const char* path, int create, char** host) {
    if (path == nullptr || t_mapping || !aperios::MsPath::IsRobotPath(path)) return 0;
    int saved_errno = errno;
    MappingGuard guard;
    try {
        const aperios::MsPath* root = aperios::ProcessMsRoot();
        std::optional<std::filesystem::path> resolved;
        if (root != nullptr) {
            resolved = create != 0 ? root->ResolveForCreate(path) : root->Resolve(path);
        }
        if (!resolved) {
            errno = ENOENT;
            return -1;
        }
        const std::string& text = resolved->native();
        char* copy = static_cast<char*>(std::malloc(text.size() + 1));
        if (copy == nullptr) {
            errno = ENOMEM;
            return -1;
        }
        std::memcpy(copy, text.c_str(), text.size() + 1);
        *host = copy;
        errno = saved_errno;
        return 1;
    } catch (...) {  // Only allocation can throw here.
        errno = ENOMEM;
        return -1;
    }
}

extern "C" int AperiosIsRobotPath(const char* path) {
    return path != nullptr && aperios::MsPath::IsRobotPath(path) ? 1 : 0;
}

extern "C" int AperiosRobotPathOf(const char* host, char** robot) {
    if (host == nullptr || t_mapping) return 0;
    int saved_errno = errno;
    MappingGuard guard;
    try {
        const aperios::MsPath* root = aperios::ProcessMsRoot();
        if (root == nullptr) return 0;
        std::error_code ec;
        const std::filesystem::path canonical_root = std::filesystem::canonical(root->Root(), ec);
        errno = saved_errno;
        if (ec) return 0;
        const std::string base = canonical_root.native();
        const std::string path(host);
        if (path.compare(0, base.size(), base) != 0 ||
            (path.size() > base.size() && path[base.size()] != '/')) {
            return 0;
        }
        const std::string text = "/MS" + path.substr(base.size());
        char* copy = static_cast<char*>(std::malloc(text.size() + 1));
        if (copy == nullptr) return 0;
        std::memcpy(copy, text.c_str(), text.size() + 1);
        *robot = copy;
        return 1;
    } catch (...) {
        errno = saved_errno;
        return 0;
    }
}
