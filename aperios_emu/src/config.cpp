// config.cpp: the OBJECT.CFG, CONNECT.CFG and DESIGNDB.CFG parsers.
#include "aperios/config.h"
#include "aperios/ascii.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

namespace aperios {
namespace {

std::string LowerCopy(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = AsciiLower(c);
    return out;
}

// '\r' counts as white space so that a stray carriage return (CRLF files, or
// one edited on two systems) never ends up inside a token.
bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::string_view Trim(std::string_view s) {
    while (!s.empty() && IsSpace(s.front())) s.remove_prefix(1);
    while (!s.empty() && IsSpace(s.back())) s.remove_suffix(1);
    return s;
}

std::vector<std::string_view> SplitTokens(std::string_view s) {
    std::vector<std::string_view> tokens;
    size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && IsSpace(s[i])) ++i;
        size_t start = i;
        while (i < s.size() && !IsSpace(s[i])) ++i;
        if (i > start) tokens.push_back(s.substr(start, i - start));
    }
    return tokens;
}

// A robot path must be on the memory stick; ERS-210 objects reach nothing else.
bool StartsWithMs(std::string_view path) {
    return path.size() > 4 && EqualsIgnoringCase(path.substr(0, 4), "/MS/");
}

// One content line of a config file, comments and section headers removed.
struct ConfigLine {
    int line = 0;
    std::vector<std::string_view> tokens;
    bool applies = true;  // Outside any section, or in the design's section.
};

// The part every config file shares: lines, comments, sections. Section
// header errors go to errors; the returned tokens point into text.
std::vector<ConfigLine> ScanLines(std::string_view text, const std::string& file,
                                  const std::string& design, std::vector<Diagnostic>& errors) {
    // Files saved by Windows editors may open with a UTF-8 byte order mark.
    constexpr std::string_view BOM = "\xEF\xBB\xBF";
    if (text.substr(0, BOM.size()) == BOM) text.remove_prefix(BOM.size());

    std::vector<ConfigLine> lines;
    bool applies = true;
    int line_number = 0;
    size_t pos = 0;
    while (pos <= text.size()) {
        size_t end = text.find('\n', pos);
        if (end == std::string_view::npos) end = text.size();
        std::string_view raw = text.substr(pos, end - pos);
        pos = end + 1;
        ++line_number;

        std::string_view content = raw.substr(0, raw.find('#'));
        content = Trim(content);
        if (content.empty()) continue;

        if (content.front() == '[' || content.back() == ']') {
            std::string_view name;
            bool well_formed =
                content.size() >= 2 && content.front() == '[' && content.back() == ']';
            if (well_formed) {
                name = Trim(content.substr(1, content.size() - 2));
                well_formed = !name.empty() && SplitTokens(name).size() == 1 &&
                              name.find_first_of("[]") == std::string_view::npos;
            }
            if (!well_formed) {
                errors.push_back({file, line_number,
                                  "malformed section header '" + std::string(content) +
                                      "': expected '[NAME]', e.g. '[ERS-210]'"});
                // Lines after a broken header apply to no robot: guessing which one
                // was meant could load objects that belong to another design.
                applies = false;
                continue;
            }
            applies = EqualsIgnoringCase(name, design);
            continue;
        }

        lines.push_back({line_number, SplitTokens(content), applies});
    }
    return lines;
}

std::string Quote(std::string_view s) { return "'" + std::string(s) + "'"; }

// Section errors are found in a first pass over the file; keep the report in
// line order as a reader goes through it.
template <class T>
Parsed<T> SortedByLine(Parsed<T> result) {
    std::stable_sort(result.errors.begin(), result.errors.end(),
                     [](const Diagnostic& a, const Diagnostic& b) { return a.line < b.line; });
    return result;
}

std::string CountItems(size_t n) { return std::to_string(n) + (n == 1 ? " item" : " items"); }

}  // namespace

std::string Diagnostic::ToString() const {
    return file + ":" + std::to_string(line) + ": error: " + message;
}

std::string ServiceName::ToString() const {
    return object + "." + name + "." + data + "." + std::string(1, kind);
}

std::optional<ServiceName> ParseServiceName(std::string_view text) {
    std::vector<std::string_view> parts;
    size_t start = 0;
    while (true) {
        size_t dot = text.find('.', start);
        if (dot == std::string_view::npos) {
            parts.push_back(text.substr(start));
            break;
        }
        parts.push_back(text.substr(start, dot - start));
        start = dot + 1;
    }
    if (parts.size() != 4) return std::nullopt;
    for (std::string_view part : parts) {
        if (part.empty()) return std::nullopt;
        for (char c : part) {
            if (IsSpace(c) || c == '\n' || static_cast<unsigned char>(c) < 0x20)
                return std::nullopt;
        }
    }
    if (parts[3] != "S" && parts[3] != "O") return std::nullopt;
    ServiceName service;
    service.object = std::string(parts[0]);
    service.name = std::string(parts[1]);
    service.data = std::string(parts[2]);
    service.kind = parts[3][0];
    return service;
}

Parsed<ObjectCfgEntry> ParseObjectCfg(std::string_view text, const std::string& file,
                                      const std::string& design) {
    Parsed<ObjectCfgEntry> result;
    std::map<std::string, int> first_line_of;  // Lower-cased path -> line.
    for (const ConfigLine& line : ScanLines(text, file, design, result.errors)) {
        if (line.tokens.size() != 1) {
            result.errors.push_back(
                {file, line.line,
                 "expected one object path per line, found " + CountItems(line.tokens.size())});
            continue;
        }
        std::string_view path = line.tokens[0];
        if (!StartsWithMs(path)) {
            result.errors.push_back({file, line.line,
                                     "object path " + Quote(path) +
                                         " must start with /MS/ (e.g. /MS/OPEN-R/MW/OBJS/X.BIN)"});
            continue;
        }
        if (!line.applies) continue;
        auto [it, inserted] = first_line_of.emplace(LowerCopy(path), line.line);
        if (!inserted) {
            result.errors.push_back({file, line.line,
                                     "object " + Quote(path) + " is listed twice (lines " +
                                         std::to_string(it->second) + " and " +
                                         std::to_string(line.line) + ")"});
            continue;
        }
        result.entries.push_back({std::string(path), line.line});
    }
    return SortedByLine(std::move(result));
}

Parsed<ConnectEntry> ParseConnectCfg(std::string_view text, const std::string& file,
                                     const std::string& design) {
    Parsed<ConnectEntry> result;
    std::map<std::string, int> first_line_of;  // "SUBJECT OBSERVER" -> line.
    for (const ConfigLine& line : ScanLines(text, file, design, result.errors)) {
        auto error = [&](std::string message) {
            result.errors.push_back({file, line.line, std::move(message)});
        };
        if (line.tokens.size() != 2) {
            error("expected 'Subject.Name.Data.S Observer.Name.Data.O', found " +
                  CountItems(line.tokens.size()));
            continue;
        }
        std::optional<ServiceName> first = ParseServiceName(line.tokens[0]);
        std::optional<ServiceName> second = ParseServiceName(line.tokens[1]);
        bool line_ok = true;
        for (size_t i = 0; i < 2; ++i) {
            if (!(i == 0 ? first : second)) {
                error("malformed service name " + Quote(line.tokens[i]) +
                      ": expected Object.Name.Data.S or Object.Name.Data.O");
                line_ok = false;
            }
        }
        if (!line_ok) continue;

        if (first->IsObserver() && second->IsSubject()) {
            error("the first service must be a subject (.S); " + Quote(line.tokens[0]) + " and " +
                  Quote(line.tokens[1]) + " look swapped");
            line_ok = false;
        } else if (!first->IsSubject()) {
            error("the first service must be a subject (.S), found " + Quote(line.tokens[0]));
            line_ok = false;
        } else if (!second->IsObserver()) {
            error("the second service must be an observer (.O), found " + Quote(line.tokens[1]));
            line_ok = false;
        }
        // Only a well-ordered pair has a sender and a receiver to compare.
        if (line_ok && first->data != second->data) {
            error("data name mismatch: subject sends " + Quote(first->data) +
                  ", observer expects " + Quote(second->data));
            line_ok = false;
        }
        if (!line_ok || !line.applies) continue;

        std::string key = first->ToString() + " " + second->ToString();
        auto [it, inserted] = first_line_of.emplace(key, line.line);
        if (!inserted) {
            error("connection " + Quote(key) + " is listed twice (lines " +
                  std::to_string(it->second) + " and " + std::to_string(line.line) + ")");
            continue;
        }
        result.entries.push_back({std::move(*first), std::move(*second), line.line});
    }
    return SortedByLine(std::move(result));
}

Parsed<DesignEntry> ParseDesignDb(std::string_view text, const std::string& file,
                                  const std::string& design) {
    Parsed<DesignEntry> result;
    std::map<std::string, int> first_line_of;  // Keyword -> line.
    for (const ConfigLine& line : ScanLines(text, file, design, result.errors)) {
        if (line.tokens.size() != 2) {
            result.errors.push_back(
                {file, line.line,
                 "expected 'KEYWORD /MS/PATH', found " + CountItems(line.tokens.size())});
            continue;
        }
        std::string_view keyword = line.tokens[0];
        std::string_view path = line.tokens[1];
        if (!StartsWithMs(path)) {
            result.errors.push_back(
                {file, line.line,
                 "design data path " + Quote(path) + " for " + Quote(keyword) +
                     " must start with /MS/ (e.g. /MS/OPEN-R/MW/DATA/P/X.WAV)"});
            continue;
        }
        if (!line.applies) continue;
        auto [it, inserted] = first_line_of.emplace(std::string(keyword), line.line);
        if (!inserted) {
            result.errors.push_back({file, line.line,
                                     "design keyword " + Quote(keyword) +
                                         " is defined twice (lines " + std::to_string(it->second) +
                                         " and " + std::to_string(line.line) + ")"});
            continue;
        }
        result.entries.push_back({std::string(keyword), std::string(path), line.line});
    }
    return SortedByLine(std::move(result));
}

std::string ClosestName(const std::string& wanted, const std::vector<std::string>& candidates) {
    const std::string lower_wanted = LowerCopy(wanted);
    const size_t limit = std::max<size_t>(3, wanted.size() / 3);
    size_t best_distance = limit + 1;
    const std::string* best = nullptr;
    std::vector<size_t> previous, current;
    for (const std::string& candidate : candidates) {
        const std::string lower = LowerCopy(candidate);
        // Two-row Levenshtein distance.
        previous.resize(lower.size() + 1);
        current.resize(lower.size() + 1);
        for (size_t j = 0; j <= lower.size(); ++j) previous[j] = j;
        for (size_t i = 1; i <= lower_wanted.size(); ++i) {
            current[0] = i;
            for (size_t j = 1; j <= lower.size(); ++j) {
                size_t substitution =
                    previous[j - 1] + (lower_wanted[i - 1] == lower[j - 1] ? 0 : 1);
                current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
            }
            std::swap(previous, current);
        }
        size_t distance = previous[lower.size()];
        if (distance < best_distance) {
            best_distance = distance;
            best = &candidate;
        }
    }
    return best ? *best : std::string();
}

std::optional<std::string> ReadTextFile(const std::filesystem::path& path) {
    // A folder, a FIFO or a device (/dev/zero) is no config file: reading one would throw,
    // block or never end.
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec || size > MAX_TEXT_FILE_BYTES) return std::nullopt;
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream contents;
    contents << in.rdbuf();
    if (in.bad()) return std::nullopt;
    return contents.str();
}

}  // namespace aperios
