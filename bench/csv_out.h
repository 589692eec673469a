// csv_out.h: the command line the speed-against-accuracy programs share (cmos_tradeoff,
// camera_tradeoff): one optional OUT.csv, stdout without it, and --help.
#pragma once

#include <cstdio>
#include <optional>
#include <string>

#include "cli/command_line.h"

// The stream to write the CSV to; nullopt when the program must end with *status (help
// given, a bad command line, or a file it cannot write, each said on stderr).
inline std::optional<FILE*> CsvOut(const char* program, const std::string& what, int argc,
                                   char** argv, int* status) {
    std::string csv_path;
    cli::CommandLine command_line(program,
                                  std::string("usage: ") + program + " [OUT.csv]\n" + what +
                                      "; writes CSV\nto OUT.csv (default: stdout).\n",
                                  2);
    command_line.Positional([&](const std::string& arg) -> std::string {
        if (!csv_path.empty()) return "one CSV file only (" + csv_path + ", " + arg + ")";
        csv_path = arg;
        return "";
    });
    if (std::optional<int> end = command_line.Parse(argc, argv)) {
        *status = *end;
        return std::nullopt;
    }
    if (csv_path.empty()) return stdout;
    FILE* csv = std::fopen(csv_path.c_str(), "w");
    if (csv == nullptr) {
        std::fprintf(stderr, "%s: cannot write %s\n", program, csv_path.c_str());
        *status = 1;
        return std::nullopt;
    }
    return csv;
}
