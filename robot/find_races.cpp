// aibo-robot --find-races: child runs under schedule seeds, their outcomes compared.
#include "find_races.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

extern char** environ;

namespace aibo_robot {

namespace {

struct ChildRun {
    int status = -1;
    std::optional<std::string> outcome;
    std::map<std::string, std::string> outcome_of;  // by object
    std::filesystem::path trace;
    std::filesystem::path console;
};

ChildRun RunSeed(const std::string& self, const std::vector<std::string>& args, int seed,
                 const std::filesystem::path& dir) {
    ChildRun run;
    run.trace = dir / ("seed" + std::to_string(seed) + ".trace");
    run.console = dir / ("seed" + std::to_string(seed) + ".out");
    const std::filesystem::path err = dir / ("seed" + std::to_string(seed) + ".err");
    std::vector<std::string> argv_text{self};
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    for (const std::string& a :
         {std::string("--schedule-seed"), std::to_string(seed), std::string("--trace"),
          run.trace.string(), std::string("--trace-hash")}) {
        argv_text.push_back(a);
    }
    std::vector<char*> argv;
    for (std::string& a : argv_text) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, run.console.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t pid = 0;
    int spawned = posix_spawn(&pid, self.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) return run;
    int wstatus = 0;
    if (waitpid(pid, &wstatus, 0) != pid) return run;
    run.status = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : 128 + WTERMSIG(wstatus);
    std::ifstream in(err);
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("outcome hash ", 0) == 0) run.outcome = line.substr(13, 16);
        if (line.rfind("outcome of ", 0) == 0) {
            const std::size_t space = line.rfind(' ');
            run.outcome_of[line.substr(11, space - 11)] = line.substr(space + 1);
        }
    }
    return run;
}

std::vector<std::string> Lines(const std::filesystem::path& path) {
    std::vector<std::string> lines;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) lines.push_back(line);
    return lines;
}

// The first line where a and b part, or none.
std::optional<std::size_t> FirstDifference(const std::vector<std::string>& a,
                                           const std::vector<std::string>& b) {
    const std::size_t n = a.size() < b.size() ? a.size() : b.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (a[i] != b[i]) return i;
    }
    if (a.size() != b.size()) return n;
    return std::nullopt;
}

// The trace's lines of one object ("TIME OBJECT ENTRY SIZE").
std::vector<std::string> OfObject(const std::vector<std::string>& trace, const std::string& name) {
    std::vector<std::string> own;
    for (const std::string& line : trace) {
        const std::size_t first = line.find(' ');
        if (first == std::string::npos) continue;
        const std::size_t second = line.find(' ', first + 1);
        if (line.compare(first + 1, second - first - 1, name) == 0) own.push_back(line);
    }
    return own;
}

void PrintWindow(const char* title, const std::vector<std::string>& lines, std::size_t at) {
    std::printf("  %s:\n", title);
    const std::size_t from = at >= 2 ? at - 2 : 0;
    for (std::size_t i = from; i < at + 4 && i < lines.size(); ++i) {
        std::printf("  %s %s\n", i == at ? ">" : " ", lines[i].c_str());
    }
}

}  // namespace

bool ChildSetsItself(const std::string& name, const std::string& value) {
    if (name == "--trace-hash" || name == "--find-races" || name == "--schedule-seed") return true;
    return name == "--trace" &&
           (value.find('=') == std::string::npos || value.rfind("messages=", 0) == 0);
}

int FindRaces(const std::string& self, const std::vector<std::string>& args, int seeds) {
    std::error_code ec;
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("aibo-races-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir, ec);
    ChildRun base = RunSeed(self, args, 0, dir);
    if (base.status != 0 || !base.outcome) {
        std::fprintf(stderr, "aibo-robot: --find-races: the run with seed 0 failed (status %d)\n",
                     base.status);
        std::filesystem::remove_all(dir, ec);
        return base.status > 0 ? base.status : 1;
    }
    std::printf("seed 0: outcome %s\n", base.outcome->c_str());
    int result = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
        ChildRun run = RunSeed(self, args, seed, dir);
        if (run.status != 0 || !run.outcome) {
            std::fprintf(stderr,
                         "aibo-robot: --find-races: the run with seed %d failed (status %d)\n",
                         seed, run.status);
            result = run.status > 0 ? run.status : 1;
            break;
        }
        if (*run.outcome == *base.outcome) {
            std::printf("seed %d: same outcome\n", seed);
            std::filesystem::remove(run.trace, ec);
            continue;
        }
        std::printf("seed %d: outcome %s differs from seed 0's: a race\n", seed,
                    run.outcome->c_str());
        // Where the messages of an object that says something else first came in another
        // order: its own dispatches, side by side (time, object, entry, size).
        std::vector<std::string> differing;
        for (const auto& [name, hash] : base.outcome_of) {
            auto it = run.outcome_of.find(name);
            if (it == run.outcome_of.end() || it->second != hash) differing.push_back(name);
        }
        for (const auto& [name, hash] : run.outcome_of) {
            if (base.outcome_of.count(name) == 0) differing.push_back(name);
        }
        const std::vector<std::string> trace0 = Lines(base.trace);
        const std::vector<std::string> trace1 = Lines(run.trace);
        for (const std::string& name : differing) {
            const std::vector<std::string> own0 = OfObject(trace0, name);
            const std::vector<std::string> own1 = OfObject(trace1, name);
            if (std::optional<std::size_t> at = FirstDifference(own0, own1)) {
                std::printf(
                    "%s says something else; its messages came in another order at its "
                    "dispatch %zu (time, object, entry, size):\n",
                    name.c_str(), *at + 1);
                PrintWindow("seed 0", own0, *at);
                PrintWindow(("seed " + std::to_string(seed)).c_str(), own1, *at);
            }
        }
        if (std::optional<std::size_t> at = FirstDifference(trace0, trace1)) {
            std::printf("the whole message orders first part at dispatch %zu:\n", *at + 1);
            PrintWindow("seed 0", trace0, *at);
            PrintWindow(("seed " + std::to_string(seed)).c_str(), trace1, *at);
        }
        const std::vector<std::string> out0 = Lines(base.console);
        const std::vector<std::string> out1 = Lines(run.console);
        if (std::optional<std::size_t> at = FirstDifference(out0, out1)) {
            std::printf("the first console line that differs (line %zu):\n", *at + 1);
            std::printf("  seed 0:  %s\n", *at < out0.size() ? out0[*at].c_str() : "(none)");
            std::printf("  seed %d: %s\n", seed, *at < out1.size() ? out1[*at].c_str() : "(none)");
        }
        result = EXIT_RACE_FOUND;
        break;
    }
    if (result == 0) std::printf("no race: %d seeds gave seed 0's outcome\n", seeds);
    std::filesystem::remove_all(dir, ec);
    return result;
}

}  // namespace aibo_robot
