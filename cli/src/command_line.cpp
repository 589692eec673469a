// The command-line registry (command_line.h) over Boost.Program_options: Boost splits argv
// and finds each option and its value; the registry's handlers then judge the values.
#include "cli/command_line.h"

#include <algorithm>
#include <iostream>
#include <sstream>
#include <utility>

#include <boost/program_options/errors.hpp>
#include <boost/program_options/options_description.hpp>
#include <boost/program_options/parsers.hpp>
#include <boost/program_options/positional_options.hpp>

#include "aperios/config.h"

namespace cli {

namespace po = boost::program_options;

namespace {

// Boost's key for the positional arguments: a name no one can type as an option.
const char* const POSITIONAL_KEY = " positional";
// Forms longer than this get their help after two spaces instead of in the column.
constexpr size_t MAX_COLUMN_FORM = 22;

// "--duration" as Boost names it ("duration"), and "-o" (",o": a short name only).
std::string BoostName(const std::string& name) {
    if (name.rfind("--", 0) == 0) return name.substr(2);
    return "," + name.substr(1);
}

// Back from Boost's key of a parsed option: "duration" or "-o".
std::string OurName(const std::string& key) { return key.rfind("-", 0) == 0 ? key : "--" + key; }

// An option's name as Boost reports it in an error: a one-letter one can come as "--o".
std::string Reported(const std::string& name) {
    return name.size() == 3 && name.rfind("--", 0) == 0 ? name.substr(1) : name;
}

std::string WithoutDashes(const std::string& name) {
    size_t start = name.find_first_not_of('-');
    return start == std::string::npos ? std::string() : name.substr(start);
}

}  // namespace

CommandLine::CommandLine(std::string program, std::string usage, int usage_status)
    : m_program(std::move(program)), m_usage(std::move(usage)), m_usage_status(usage_status) {}

void CommandLine::Section(const std::string& heading) { m_section = heading; }

void CommandLine::Value(const std::string& name, const std::string& value_name,
                        const std::string& help, Handler handler) {
    m_entries.push_back(Entry{name, "", value_name, help, m_section, true, false,
                              std::move(handler), nullptr});
}

void CommandLine::Kind(const std::string& name, const std::string& kind,
                       const std::string& value_name, const std::string& help, Handler handler) {
    m_entries.push_back(Entry{name, kind, value_name, help, m_section, true, true,
                              std::move(handler), nullptr});
}

void CommandLine::Flag(const std::string& name, const std::string& help,
                       std::function<void()> handler) {
    m_entries.push_back(
        Entry{name, "", "", help, m_section, false, false, nullptr, std::move(handler)});
}

void CommandLine::Positional(Handler handler) { m_positional = std::move(handler); }

void CommandLine::Epilogue(const std::string& text) { m_epilogue = text; }

void CommandLine::MissingValue(const std::string& name, const std::string& what) {
    m_missing_words.emplace_back(name, what);
}

const CommandLine::Entry* CommandLine::Find(const std::string& name) const {
    for (const Entry& entry : m_entries) {
        if (entry.name == name) return &entry;
    }
    return nullptr;
}

std::vector<std::string> CommandLine::Names() const {
    std::vector<std::string> names;
    for (const Entry& entry : m_entries) {
        if (std::find(names.begin(), names.end(), entry.name) == names.end()) {
            names.push_back(entry.name);
        }
    }
    names.push_back("--help");
    return names;
}

std::string CommandLine::Help() const {
    struct Line {
        std::string section;
        std::string form;
        std::string help;
    };
    std::vector<Line> lines;
    for (const Entry& entry : m_entries) {
        std::string form = entry.name;
        if (entry.takes_value) {
            form += " " + (entry.kind.empty() ? "" : entry.kind + "=") + entry.value_name;
        }
        lines.push_back({entry.section, form, entry.help});
    }
    lines.push_back({m_section, "--help, -h", "this text"});
    size_t width = 0;
    for (const Line& line : lines) {
        if (line.form.size() <= MAX_COLUMN_FORM) width = std::max(width, line.form.size());
    }
    const std::string indent(2 + width + 2, ' ');

    std::ostringstream out;
    out << m_usage;
    std::optional<std::string> section;
    for (const Line& line : lines) {
        if (!section || *section != line.section) {
            section = line.section;
            out << (line.section.empty() ? std::string("options:") : line.section) << "\n";
        }
        out << "  " << line.form;
        out << (line.form.size() <= width ? std::string(width - line.form.size() + 2, ' ') : "  ");
        std::istringstream help(line.help);
        std::string text;
        bool first = true;
        while (std::getline(help, text)) {
            if (!first) out << indent;
            out << text << "\n";
            first = false;
        }
        if (first) out << "\n";
    }
    out << m_epilogue;
    return out.str();
}

std::string CommandLine::Run(const std::string& name, const std::string& value) const {
    const Entry* entry = Find(name);
    if (!entry) return "unknown option " + name;
    if (!entry->takes_value) {
        entry->flag();
        return "";
    }
    if (!entry->is_kind) return entry->handler(value);
    // KIND=VALUE: a kind that matches, else the plain kind, else the list of kinds.
    const Entry* plain = nullptr;
    std::string kinds;
    for (const Entry& kind : m_entries) {
        if (kind.name != name) continue;
        if (kind.kind.empty()) {
            plain = &kind;
            continue;
        }
        if (value.rfind(kind.kind + "=", 0) == 0) {
            return kind.handler(value.substr(kind.kind.size() + 1));
        }
        kinds += (kinds.empty() ? "" : ", ") + kind.kind;
    }
    if (plain) return plain->handler(value);
    return name + ": expected KIND=" + entry->value_name + " (KIND: " + kinds + "): " + value;
}

std::optional<int> CommandLine::Parse(int argc, char** argv) const {
    return Parse(argc, argv, std::cout, std::cerr);
}

namespace {

// The options of a command line as Boost reads them: every registered name once, with a value
// or without, the positional arguments under POSITIONAL_KEY.
template <class Entries>
void Describe(const Entries& entries, po::options_description& description) {
    description.add_options()("help,h", "");
    std::vector<std::string> declared;
    for (const auto& entry : entries) {
        if (std::find(declared.begin(), declared.end(), entry.name) != declared.end()) continue;
        declared.push_back(entry.name);
        const std::string boost_name = BoostName(entry.name);
        if (entry.takes_value) {
            description.add_options()(boost_name.c_str(), po::value<std::string>(), "");
        } else {
            description.add_options()(boost_name.c_str(), "");
        }
    }
    description.add_options()(POSITIONAL_KEY, po::value<std::vector<std::string>>(), "");
}

// Whole names only (no guessing from a prefix), "--name VALUE" or "--name=VALUE"; a value may
// start with '-' ("--watchdog -1") unless it is one of the options. Throws po::error.
po::parsed_options Split(int argc, const char* const* argv,
                         const po::options_description& description) {
    po::positional_options_description positional;
    positional.add(POSITIONAL_KEY, -1);
    namespace style = po::command_line_style;
    const int parse_style = style::allow_long | style::long_allow_adjacent |
                            style::long_allow_next | style::allow_short |
                            style::allow_dash_for_short | style::short_allow_adjacent |
                            style::short_allow_next;
    return po::command_line_parser(argc, argv)
        .options(description)
        .positional(positional)
        .style(parse_style)
        .run();
}

}  // namespace

std::vector<std::string> CommandLine::Arguments(
    int argc, const char* const* argv,
    const std::function<bool(const std::string& name, const std::string& value)>& drop) const {
    po::options_description description;
    Describe(m_entries, description);
    std::vector<std::string> kept;
    try {
        for (const po::option& option : Split(argc, argv, description).options) {
            const bool positional = option.string_key == POSITIONAL_KEY;
            const std::string name = positional ? std::string() : OurName(option.string_key);
            const std::string value = option.value.empty() ? std::string() : option.value.front();
            if (!positional && drop(name, value)) continue;
            kept.insert(kept.end(), option.original_tokens.begin(), option.original_tokens.end());
        }
    } catch (const po::error&) {
        // A command line Parse refused: every argument as given.
        kept.assign(argv + 1, argv + argc);
    }
    return kept;
}

std::optional<int> CommandLine::Parse(int argc, const char* const* argv, std::ostream& out,
                                      std::ostream& err) const {
    po::options_description description;
    Describe(m_entries, description);

    auto usage_error = [&](const std::string& message) {
        err << m_program << ": " << message << "\n";
        return std::optional<int>(m_usage_status);
    };
    po::parsed_options parsed(&description);
    try {
        parsed = Split(argc, argv, description);
    } catch (const po::unknown_option& e) {
        const std::string wanted = Reported(e.get_option_name());
        // Only names of a few letters are worth a guess: any letter is one edit from "-o".
        std::vector<std::string> candidates;
        for (const std::string& name : Names()) {
            if (WithoutDashes(name).size() > 1) candidates.push_back(WithoutDashes(name));
        }
        const std::string closest = WithoutDashes(wanted).size() < 3
                                        ? std::string()
                                        : aperios::ClosestName(WithoutDashes(wanted), candidates);
        std::string message = "unknown option " + wanted;
        if (!closest.empty()) message += " (did you mean --" + closest + "?)";
        err << m_program << ": " << message << "\n"
            << m_program << ": see " << m_program << " --help for the options\n";
        return m_usage_status;
    } catch (const po::invalid_command_line_syntax& e) {
        const std::string name = Reported(e.get_option_name());
        if (e.kind() == po::invalid_command_line_syntax::missing_parameter) {
            std::string what = "a value";
            for (const auto& [option, words] : m_missing_words) {
                if (option == name) what = words;
            }
            return usage_error(name + " needs " + what);
        }
        if (e.kind() == po::invalid_command_line_syntax::extra_parameter) {
            return usage_error(name + " takes no value");
        }
        return usage_error(e.what());
    } catch (const po::error& e) {
        return usage_error(e.what());
    }

    for (const po::option& option : parsed.options) {
        if (option.string_key == "help") {
            out << Help();
            return 0;
        }
    }
    for (const po::option& option : parsed.options) {
        std::string error;
        if (option.string_key == POSITIONAL_KEY) {
            const std::string& value = option.value.at(0);
            error = m_positional ? m_positional(value) : "unexpected argument " + value;
        } else {
            error = Run(OurName(option.string_key),
                        option.value.empty() ? std::string() : option.value.front());
        }
        if (!error.empty()) return usage_error(error);
    }
    return std::nullopt;
}

std::filesystem::path OwnDir(const char* argv0) {
    std::error_code ec;
    auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) self = std::filesystem::absolute(argv0, ec);
    return self.parent_path();
}

}  // namespace cli
