// The command line of our executables: one registry of options per program, parsed by
// Boost.Program_options, that also writes the program's --help.
//
// Each option is registered with its name, the word for its value, a line of help and a
// handler. The parser (Boost's) splits argv into options and positional arguments; the
// handlers then run in the order the arguments were given, once per occurrence, so that an
// option given twice is seen twice (repeatable options collect, others keep the last) and a
// bad value is reported in the option's own words. --help and -h are always known.
#pragma once

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace cli {

// What a handler says of a value: "" when it took it, else the error, which the parser prints
// after "PROGRAM: " (so "--duration: not a number ...").
using Handler = std::function<std::string(const std::string& value)>;

class CommandLine {
public:
    // program: the name messages start with; usage: the first lines of --help (the synopsis
    // and what the program does), each ending in '\n'; usage_status: the exit status of a
    // usage error (an unknown option, a missing or bad value).
    CommandLine(std::string program, std::string usage, int usage_status);

    // Options registered after this are listed under the heading ("camera:"); "" ends it.
    void Section(const std::string& heading);
    // An option that takes a value: "--name VALUE", "--name=VALUE" or, for a one-letter name
    // ("-o"), "-o VALUE" and "-oVALUE". The help may hold '\n' for lines of its own.
    void Value(const std::string& name, const std::string& value_name, const std::string& help,
               Handler handler);
    // One kind of an option whose value is KIND=VALUE ("--trace joints=FILE"); each kind is a
    // line of help. Kind "" is the value without a known KIND= in front ("--trace FILE").
    void Kind(const std::string& name, const std::string& kind, const std::string& value_name,
              const std::string& help, Handler handler);
    // An option without a value.
    void Flag(const std::string& name, const std::string& help, std::function<void()> handler);
    // The arguments that are not options, each in turn (the handler refuses extra ones).
    void Positional(Handler handler);
    // Text after the options in --help (exit statuses, notes), ending in '\n'.
    void Epilogue(const std::string& text);
    // What a missing value is called in "PROGRAM: --name needs ..." (default "a value").
    void MissingValue(const std::string& name, const std::string& what);

    // Parses the command line and runs the handlers: nullopt to go on, else the status to
    // exit with: 0 after --help (printed to out), the usage status after an error (printed
    // to err).
    std::optional<int> Parse(int argc, const char* const* argv, std::ostream& out,
                             std::ostream& err) const;
    std::optional<int> Parse(int argc, char** argv) const;

    // The arguments of a command line Parse took, as they were written ("--x V" or "--x=V"
    // alike), without the options drop(name, value) picks (a positional argument is never
    // dropped): to run the program again with some options changed.
    std::vector<std::string> Arguments(
        int argc, const char* const* argv,
        const std::function<bool(const std::string& name, const std::string& value)>& drop) const;

    // The --help text: the usage, then every option (each kind of one on its own line).
    std::string Help() const;
    // Every option's name, "--help" included, in the order of registration.
    std::vector<std::string> Names() const;

private:
    struct Entry {
        std::string name;
        std::string kind;  // for Kind(): the KIND before '='
        std::string value_name;
        std::string help;
        std::string section;
        bool takes_value = true;
        bool is_kind = false;
        Handler handler;
        std::function<void()> flag;
    };
    std::string Run(const std::string& name, const std::string& value) const;
    const Entry* Find(const std::string& name) const;

    std::string m_program;
    std::string m_usage;
    int m_usage_status;
    std::string m_section;
    std::vector<Entry> m_entries;
    Handler m_positional;
    std::string m_epilogue;
    std::vector<std::pair<std::string, std::string>> m_missing_words;
};

// The folder this executable is in (from /proc/self/exe, else argv0 made absolute): where a
// tool finds the other programs of its build.
std::filesystem::path OwnDir(const char* argv0);

}  // namespace cli
