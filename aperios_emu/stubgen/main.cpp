// main.cpp: the stubgen2 command line: read stub.cfg, report, write the files.
//
//   stubgen2 [-o OUTDIR] stub.cfg
//
// Like Sony's, it writes into the current directory unless -o says otherwise.
// Either all four files are written or none: a robot build that half-updated
// its stubs would fail later with errors far from the cause.
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "cli/command_line.h"
#include "stubgen.h"

namespace {

namespace fs = std::filesystem;
namespace sg = aperios::stubgen;

constexpr int EXIT_CONFIG_ERROR = 1;
constexpr int EXIT_USAGE = 2;

bool ReadFile(const std::string& path, std::string* text) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::ostringstream buffer;
    buffer << in.rdbuf();
    *text = buffer.str();
    return !in.bad();
}

bool WriteFile(const fs::path& path, const std::string& contents) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) return false;
    out << contents;
    out.close();
    return static_cast<bool>(out);
}

// Writes every file to a temporary name first and renames them only once all
// were written, removing whatever it created when something fails.
bool WriteAll(const fs::path& out_dir, const sg::GeneratedFiles& files) {
    std::vector<fs::path> temps;
    const auto cleanup = [&temps] {
        std::error_code ignored;
        for (const fs::path& temp : temps) fs::remove(temp, ignored);
    };
    for (const sg::GeneratedFile* file : files.All()) {
        const fs::path temp = out_dir / (file->name + ".stubgen2-tmp");
        temps.push_back(temp);
        if (!WriteFile(temp, file->contents)) {
            std::cerr << "stubgen2: cannot write " << temp.string() << ": " << std::strerror(errno)
                      << "\n";
            cleanup();
            return false;
        }
    }
    for (size_t i = 0; i < temps.size(); ++i) {
        std::error_code error;
        const fs::path target = out_dir / files.All()[i]->name;
        fs::rename(temps[i], target, error);
        if (error) {
            std::cerr << "stubgen2: cannot create " << target.string() << ": " << error.message()
                      << "\n";
            cleanup();
            return false;
        }
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    std::string out_dir = ".";
    std::string input;
    cli::CommandLine command_line(
        "stubgen2",
        "usage: stubgen2 [-o OUTDIR] stub.cfg\n"
        "  Writes def.h, entry.h, <Object>Stub.h and <Object>Stub.cc into OUTDIR\n"
        "  (default: the current directory).\n",
        EXIT_USAGE);
    command_line.Value("-o", "OUTDIR", "where the files go (also -oOUTDIR)",
                       [&](const std::string& text) -> std::string {
                           out_dir = text;
                           return "";
                       });
    command_line.MissingValue("-o", "a directory");
    command_line.Positional([&](const std::string& arg) -> std::string {
        if (!input.empty()) return "only one stub.cfg may be given";
        input = arg;
        return "";
    });
    if (std::optional<int> status = command_line.Parse(argc, argv)) return *status;
    if (input.empty()) {
        std::cerr << command_line.Help();
        return EXIT_USAGE;
    }

    std::string text;
    if (!ReadFile(input, &text)) {
        std::cerr << "stubgen2: cannot read " << input << ": " << std::strerror(errno) << "\n";
        return EXIT_CONFIG_ERROR;
    }
    const sg::ParseResult result = sg::Parse(text, input);
    for (const sg::Diagnostic& diagnostic : result.diagnostics)
        std::cerr << sg::FormatDiagnostic(diagnostic) << "\n";
    if (!result.Ok()) {
        std::cerr << "stubgen2: no files written\n";
        return EXIT_CONFIG_ERROR;
    }

    std::error_code error;
    fs::create_directories(out_dir, error);
    if (error) {
        std::cerr << "stubgen2: cannot create directory " << out_dir << ": " << error.message()
                  << "\n";
        return EXIT_CONFIG_ERROR;
    }
    std::cout << sg::Summary(*result.config) << std::flush;
    return WriteAll(out_dir, sg::Generate(*result.config)) ? 0 : EXIT_CONFIG_ERROR;
}
