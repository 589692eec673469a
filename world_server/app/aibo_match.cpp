// aibo-match: plays a match file (world/match.h): starts aibo-world and one
// aibo-robot per robot line, shows progress and prints the summary.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "world/match.h"

namespace {

void Usage(std::ostream& out) {
    out << "usage: aibo-match MATCH_FILE [options]\n"
           "  --world-bin PATH   the world executable (default: aibo-world next to aibo-match)\n"
           "  --robot-bin PATH   the robot executable (default: aibo-robot next to aibo-match)\n"
           "  --out DIR          summary and logs of every process (default: match-out)\n"
           "  --timeout S        stop the match after S s of wall time (default: 60 + 20 x its\n"
           "                     duration)\n"
           "  --check            only read the match file and check the robots' trees\n"
           "  --help             this text\n";
}

// The directory this executable is in, from /proc/self/exe.
std::filesystem::path OwnDir(const char* argv0) {
    std::error_code ec;
    auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) self = std::filesystem::absolute(argv0, ec);
    return self.parent_path();
}

}  // namespace

int main(int argc, char** argv) {
    std::string file;
    world::LaunchOptions options;
    options.out_dir = "match-out";
    bool check_only = false;
    const std::filesystem::path bin_dir = OwnDir(argv[0]);
    options.world_bin = (bin_dir / "aibo-world").string();
    options.robot_bin = (bin_dir / "aibo-robot").string();
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        auto value = [&](const char* what) -> std::string {
            if (i + 1 >= argc) {
                std::cerr << "aibo-match: " << arg << " needs " << what << "\n";
                std::exit(2);
            }
            return argv[++i];
        };
        if (arg == "--help" || arg == "-h") {
            Usage(std::cout);
            return 0;
        } else if (arg == "--world-bin") {
            options.world_bin = value("a path");
        } else if (arg == "--robot-bin") {
            options.robot_bin = value("a path");
        } else if (arg == "--out") {
            options.out_dir = value("a directory");
        } else if (arg == "--timeout") {
            std::string v = value("seconds");
            char* end = nullptr;
            options.wall_timeout_s = std::strtod(v.c_str(), &end);
            if (*end != '\0' || options.wall_timeout_s <= 0) {
                std::cerr << "aibo-match: --timeout needs seconds above 0, got '" << v << "'\n";
                return 2;
            }
        } else if (arg == "--check") {
            check_only = true;
        } else if (!arg.empty() && arg[0] == '-') {
            std::cerr << "aibo-match: unknown option " << arg << "\n";
            Usage(std::cerr);
            return 2;
        } else if (file.empty()) {
            file = arg;
        } else {
            std::cerr << "aibo-match: one match file only (" << file << ", " << arg << ")\n";
            return 2;
        }
    }
    if (file.empty()) {
        Usage(std::cerr);
        return 2;
    }
    world::MatchParse parsed = world::LoadMatch(file);
    if (!parsed.spec) {
        std::cerr << "aibo-match: " << parsed.error << "\n";
        return 1;
    }
    std::string trees = world::CheckMatchTrees(*parsed.spec);
    if (!trees.empty()) {
        std::cerr << "aibo-match: " << trees << "\n";
        return 1;
    }
    for (const std::string* bin : {&options.world_bin, &options.robot_bin}) {
        if (access(bin->c_str(), X_OK) != 0) {
            std::cerr << "aibo-match: " << *bin << " is not an executable\n";
            return 1;
        }
    }
    if (check_only) {
        std::cout << "aibo-match: " << file << ": " << parsed.spec->robots.size()
                  << " robots, all trees found\n";
        return 0;
    }
    return world::RunMatch(*parsed.spec, options, std::cout, std::cerr);
}
