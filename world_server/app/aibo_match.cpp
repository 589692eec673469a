// aibo-match: plays a match file (world/match.h): starts aibo-world and one
// aibo-robot per robot line, shows progress and prints the summary.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "cli/command_line.h"
#include "world/match.h"

int main(int argc, char** argv) {
    std::string file;
    world::LaunchOptions options;
    options.out_dir = "match-out";
    bool check_only = false;
    const std::filesystem::path bin_dir = cli::OwnDir(argv[0]);
    options.world_bin = (bin_dir / "aibo-world").string();
    options.robot_bin = (bin_dir / "aibo-robot").string();
    cli::CommandLine command_line("aibo-match", "usage: aibo-match MATCH_FILE [options]\n", 2);
    auto into = [](std::string& out) {
        return [&out](const std::string& text) -> std::string {
            out = text;
            return "";
        };
    };
    command_line.Value("--world-bin", "PATH",
                       "the world executable (default: aibo-world next to aibo-match)",
                       into(options.world_bin));
    command_line.MissingValue("--world-bin", "a path");
    command_line.Value("--robot-bin", "PATH",
                       "the robot executable (default: aibo-robot next to aibo-match)",
                       into(options.robot_bin));
    command_line.MissingValue("--robot-bin", "a path");
    command_line.Value("--out", "DIR",
                       "summary and logs of every process (default: match-out)",
                       [&](const std::string& text) -> std::string {
                           options.out_dir = text;
                           return "";
                       });
    command_line.MissingValue("--out", "a directory");
    command_line.Value("--timeout", "S",
                       "stop the match after S s of wall time (default: 60 + 20 x its\n"
                       "duration)",
                       [&](const std::string& text) -> std::string {
                           char* end = nullptr;
                           options.wall_timeout_s = std::strtod(text.c_str(), &end);
                           if (*end != '\0' || options.wall_timeout_s <= 0) {
                               return "--timeout needs seconds above 0, got '" + text + "'";
                           }
                           return "";
                       });
    command_line.MissingValue("--timeout", "seconds");
    command_line.Flag("--check", "only read the match file and check the robots' trees",
                      [&] { check_only = true; });
    command_line.Positional([&](const std::string& arg) -> std::string {
        if (!file.empty()) return "one match file only (" + file + ", " + arg + ")";
        file = arg;
        return "";
    });
    if (std::optional<int> status = command_line.Parse(argc, argv)) return *status;
    if (file.empty()) {
        std::cerr << command_line.Help();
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
