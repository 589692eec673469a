// Colour table files (cdt_file.h).
#include "camera/cdt_file.h"

#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace camera {

namespace {

[[noreturn]] void Fail(const std::string& file, int line, const std::string& what) {
    throw ParseError(file + ":" + std::to_string(line) + ": " + what);
}

// Reads `count` integers in [lo, hi] from the rest of a record.
std::vector<int> Integers(std::istringstream& in, int count, int lo, int hi,
                          const std::string& file, int line, const char* what, bool last = true) {
    std::vector<int> v;
    for (int i = 0; i < count; ++i) {
        std::string word;
        if (!(in >> word)) Fail(file, line, std::string(what) + ": too few values");
        std::size_t used = 0;
        int value = 0;
        try {
            value = std::stoi(word, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != word.size()) Fail(file, line, "'" + word + "' is not an integer");
        if (value < lo || value > hi) {
            Fail(file, line,
                 "'" + word + "' out of range " + std::to_string(lo) + ".." + std::to_string(hi));
        }
        v.push_back(value);
    }
    std::string extra;
    if (last && in >> extra) Fail(file, line, std::string(what) + ": unexpected '" + extra + "'");
    return v;
}

}  // namespace

int CdtColours::Find(const std::string& channel_name) const {
    for (int i = 0; i < CDT_CHANNELS; ++i) {
        if (name[i] == channel_name) return i;
    }
    return -1;
}

CdtColours ParseCdtTable(const std::string& text, const std::string& file) {
    CdtColours out;
    std::map<int, int> channel_lines;  // channel index to the line that named it
    std::istringstream lines(text);
    std::string raw;
    int line = 0;
    while (std::getline(lines, raw)) {
        ++line;
        const std::size_t hash = raw.find('#');
        if (hash != std::string::npos) raw.resize(hash);
        std::istringstream in(raw);
        std::string record;
        if (!(in >> record)) continue;
        if (record == "channel") {
            const int index = Integers(in, 1, 0, CDT_CHANNELS - 1, file, line, "channel", false)[0];
            std::string channel_name;
            if (!(in >> channel_name)) Fail(file, line, "channel: no name");
            if (const auto at = channel_lines.find(index); at != channel_lines.end()) {
                Fail(file, line,
                     "channel " + std::to_string(index) + " is already named on line " +
                         std::to_string(at->second));
            }
            channel_lines[index] = line;
            const std::vector<int> rgb = Integers(in, 3, 0, 255, file, line, "channel");
            out.name[index] = channel_name;
            out.display[index] = {static_cast<std::uint8_t>(rgb[0]),
                                  static_cast<std::uint8_t>(rgb[1]),
                                  static_cast<std::uint8_t>(rgb[2])};
        } else if (record == "box") {
            const int index = Integers(in, 1, 0, CDT_CHANNELS - 1, file, line, "box", false)[0];
            const std::vector<int> b = Integers(in, 6, 0, 255, file, line, "box");
            if (b[0] > b[1] || b[2] > b[3] || b[4] > b[5]) {
                Fail(file, line, "box: a minimum above its maximum");
            }
            const std::uint32_t entry =
                CdtEntry(static_cast<std::uint8_t>(b[3]), static_cast<std::uint8_t>(b[2]),
                         static_cast<std::uint8_t>(b[5]), static_cast<std::uint8_t>(b[4]));
            for (int segment = b[0] / 8; segment <= b[1] / 8; ++segment) {
                out.table.entry[index][segment] = entry;
            }
        } else {
            Fail(file, line, "unknown record '" + record + "' (channel or box)");
        }
    }
    return out;
}

CdtColours LoadCdtTable(const std::string& path) { return ParseCdtTable(ReadTextFile(path), path); }

}  // namespace camera
