// ms_path.cpp: case-insensitive mapping of /MS robot paths onto a host folder.
#include "aperios/ms_path.h"
#include "aperios/ascii.h"

#include <atomic>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace aperios {
namespace fs = std::filesystem;
namespace {

// The components of a robot path below /MS, with "." dropped and ".." applied;
// nullopt when the path is not under /MS or ".." climbs above it.
std::optional<std::vector<std::string>> ComponentsBelowMs(std::string_view robot_path) {
    if (!MsPath::IsRobotPath(robot_path)) return std::nullopt;
    std::vector<std::string> components;
    std::string_view rest = robot_path.substr(3);  // Past "/MS".
    while (!rest.empty()) {
        size_t slash = rest.find('/');
        std::string_view part = rest.substr(0, slash);
        rest = slash == std::string_view::npos ? std::string_view() : rest.substr(slash + 1);
        if (part.empty() || part == ".") continue;
        if (part == "..") {
            if (components.empty()) return std::nullopt;
            components.pop_back();
            continue;
        }
        components.emplace_back(part);
    }
    return components;
}

// The entry of dir named name ignoring case. An exact spelling wins; among
// several case-insensitive matches (possible only on a case-sensitive host)
// the smallest name wins, so the answer does not depend on directory order.
std::optional<fs::path> FindEntry(const fs::path& dir, const std::string& name) {
    std::error_code ec;
    fs::path exact = dir / name;
    // symlink_status, so that a dangling link is still found (for lstat, unlink).
    if (fs::exists(fs::symlink_status(exact, ec))) return exact;

    std::optional<fs::path> best;
    fs::directory_iterator it(dir, ec);
    for (; !ec && it != fs::directory_iterator(); it.increment(ec)) {
        fs::path entry_name = it->path().filename();
        if (!EqualsIgnoringCase(entry_name.native(), name)) continue;
        if (!best || entry_name.native() < best->filename().native()) best = it->path();
    }
    return best;
}

// Walks components[0, count) from root, each matched ignoring case.
std::optional<fs::path> Walk(const fs::path& root, const std::vector<std::string>& components,
                             size_t count) {
    std::error_code ec;
    if (!fs::exists(root, ec)) return std::nullopt;
    fs::path current = root;
    for (size_t i = 0; i < count; ++i) {
        std::optional<fs::path> next = FindEntry(current, components[i]);
        if (!next) return std::nullopt;
        current = std::move(*next);
    }
    return current;
}

std::atomic<const MsPath*>& ProcessRootSlot() {
    static std::atomic<const MsPath*> slot{nullptr};
    return slot;
}

}  // namespace

MsPath::MsPath(fs::path ms_root) {
    std::error_code ec;
    fs::path absolute = fs::absolute(ms_root, ec);
    m_root = (ec ? std::move(ms_root) : std::move(absolute)).lexically_normal();
    // lexically_normal keeps a trailing separator ("/tmp/ms/"), which would
    // double up when components are appended.
    if (m_root.has_relative_path() && !m_root.has_filename()) m_root = m_root.parent_path();
}

std::optional<fs::path> MsPath::Resolve(std::string_view robot_path) const {
    std::optional<std::vector<std::string>> components = ComponentsBelowMs(robot_path);
    if (!components) return std::nullopt;
    return Walk(m_root, *components, components->size());
}

std::optional<fs::path> MsPath::ResolveForCreate(std::string_view robot_path) const {
    std::optional<std::vector<std::string>> components = ComponentsBelowMs(robot_path);
    if (!components) return std::nullopt;
    if (components->empty()) return Walk(m_root, *components, 0);

    std::optional<fs::path> parent = Walk(m_root, *components, components->size() - 1);
    std::error_code ec;
    if (!parent || !fs::is_directory(*parent, ec)) return std::nullopt;
    const std::string& last = components->back();
    if (std::optional<fs::path> existing = FindEntry(*parent, last)) return existing;
    return *parent / last;
}

bool MsPath::IsRobotPath(std::string_view p) {
    if (p.size() < 3 || !EqualsIgnoringCase(p.substr(0, 3), "/MS")) return false;
    return p.size() == 3 || p[3] == '/';
}

void SetProcessMsRoot(std::optional<fs::path> ms_root) {
    const MsPath* next = ms_root ? new MsPath(std::move(*ms_root)) : nullptr;
    // The old root is freed rather than leaked; callers promise no wrapper is
    // using it (the runner sets the root once, before objects run). The new one
    // is never freed, so wrappers called from static destructors still work.
    delete ProcessRootSlot().exchange(next);
}

const MsPath* ProcessMsRoot() { return ProcessRootSlot().load(); }

}  // namespace aperios
