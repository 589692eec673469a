// ms_path.h: maps robot paths ("/MS/OPEN-R/MW/DATA/P/FOUND.WAV") to files in
// the host folder that stands for the memory stick.
//
// The AIBO's memory stick is FAT, so robot code spells names in any case
// ("/MS/open-r/mw/data/p/found.wav" opens the same file), while a Linux host
// file system is case-sensitive. MsPath matches each component against the
// host directory ignoring (ASCII) case, preferring an exact match where one
// exists. `.` and `..` are applied lexically before matching, and a path
// whose `..` would climb above /MS is refused. Symbolic links inside the tree
// are followed like any entry, so a test or runner may link built objects
// into a stick tree.
#pragma once

#include <filesystem>
#include <optional>
#include <string_view>

namespace aperios {

class MsPath {
public:
    // ms_root is the host folder that stands for /MS: it contains OPEN-R/. A
    // relative root is made absolute now, so a later chdir does not move it.
    explicit MsPath(std::filesystem::path ms_root);

    const std::filesystem::path& Root() const { return m_root; }

    // The host path of an existing file or directory; nullopt when the robot
    // path is not under /MS, escapes it, or names nothing. "/MS" itself
    // resolves to the root.
    std::optional<std::filesystem::path> Resolve(std::string_view robot_path) const;

    // The host path to create a file or directory at: the parent must exist
    // (matched ignoring case); the last component keeps the spelling given
    // unless an entry matching it ignoring case already exists, which is then
    // reused, as FAT would.
    std::optional<std::filesystem::path> ResolveForCreate(std::string_view robot_path) const;

    // Whether p is "/MS" or starts with "/MS/", ignoring case.
    static bool IsRobotPath(std::string_view p);

private:
    std::filesystem::path m_root;
};

// The one process-wide setting of this library: the memory stick that the
// process's libc file entry points (aperios_emu/src/ms_files.c)
// map /MS paths through. The runner sets it once at boot, before any object
// is loaded; tests may set it between cases. nullopt clears it, after which
// every /MS path fails with ENOENT. Not safe against concurrent calls: a
// pointer from ProcessMsRoot() stays valid until the next SetProcessMsRoot.
void SetProcessMsRoot(std::optional<std::filesystem::path> ms_root);

// The stick set by SetProcessMsRoot, or nullptr when none is set.
const MsPath* ProcessMsRoot();

}  // namespace aperios
