// config.h: parsers for the memory stick's boot configuration, OBJECT.CFG,
// CONNECT.CFG and DESIGNDB.CFG (ProgrammersGuide 4.2), and the diagnostics
// they report.
//
// The parsers are pure: they take the file's text and the name to report it
// under, and never touch the file system, so tests feed them inline strings.
// Bad input is answered with a Diagnostic naming the file and line; a parser
// never throws on input and keeps going to report every error in one pass.
//
// All three files share one layout. `#` starts a comment (whole line or
// trailing), blank lines are ignored, CRLF line ends are accepted. A line
// `[NAME]` starts a section: lines before the first section apply to every
// robot, lines inside a section only when NAME is the robot's design (e.g.
// "ERS-210", "ERS-220", "ERS-7"; compared ignoring case). A section may be
// opened more than once. A malformed header is an error, and the lines after
// it apply to no robot until the next good header.
//
// Each line is checked for syntax whichever section it is in, so a typo in
// an [ERS-220] section is reported even when booting an ERS-210; checks that
// compare lines with each other (duplicates) look only at the lines that apply
// to the design, since sections exist to give each robot its own value.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace aperios {

// The design the emulator boots unless told otherwise.
inline constexpr const char* DEFAULT_DESIGN = "ERS-210";

// One error in a config file, at a 1-based line.
struct Diagnostic {
    std::string file;
    int line = 0;
    std::string message;

    // "FILE:LINE: error: MESSAGE", the form compilers use, so editors can jump to it.
    std::string ToString() const;
};

// The entries of a config file that apply to the design, in file order, and
// every error found. Lines with an error contribute no entry.
template <class T>
struct Parsed {
    std::vector<T> entries;
    std::vector<Diagnostic> errors;

    bool ok() const { return errors.empty(); }
};

// One object to load, as OBJECT.CFG names it: a robot path such as
// "/MS/OPEN-R/MW/OBJS/BLINKLED.BIN", spelled as in the file.
struct ObjectCfgEntry {
    std::string path;
    int line = 0;
};

// A service name "Object.Name.Data.S" (a subject) or "Object.Name.Data.O" (an
// observer), as in stub.cfg and CONNECT.CFG.
struct ServiceName {
    std::string object;
    std::string name;
    std::string data;
    char kind = 'S';  // 'S' for a subject, 'O' for an observer.

    bool IsSubject() const { return kind == 'S'; }
    bool IsObserver() const { return kind == 'O'; }
    // The name as written: "Object.Name.Data.S".
    std::string ToString() const;

    friend bool operator==(const ServiceName& a, const ServiceName& b) {
        return a.kind == b.kind && a.object == b.object && a.name == b.name && a.data == b.data;
    }
    friend bool operator!=(const ServiceName& a, const ServiceName& b) { return !(a == b); }
};

// One CONNECT.CFG line: the subject's data goes to the observer.
struct ConnectEntry {
    ServiceName subject;
    ServiceName observer;
    int line = 0;
};

// One DESIGNDB.CFG line: FindDesignData(keyword) answers the file at path.
struct DesignEntry {
    std::string keyword;
    std::string path;
    int line = 0;
};

// Parses a service name: exactly four non-empty dot-separated parts without
// white space, the last one "S" or "O". Service names are case-sensitive, as
// they are matched by string compare on the robot.
std::optional<ServiceName> ParseServiceName(std::string_view text);

// OBJECT.CFG: one robot path per line, which must start with /MS/. The same
// path twice (ignoring case, as the stick is FAT) is an error naming both lines.
Parsed<ObjectCfgEntry> ParseObjectCfg(std::string_view text, const std::string& file,
                                      const std::string& design = DEFAULT_DESIGN);

// CONNECT.CFG: "SUBJECT.S OBSERVER.O" per line. The subject comes first, the
// data names of the two must match, and a connection may be listed once.
Parsed<ConnectEntry> ParseConnectCfg(std::string_view text, const std::string& file,
                                     const std::string& design = DEFAULT_DESIGN);

// DESIGNDB.CFG: "KEYWORD /MS/PATH" per line; a keyword may be defined once
// for a design.
Parsed<DesignEntry> ParseDesignDb(std::string_view text, const std::string& file,
                                  const std::string& design = DEFAULT_DESIGN);

// The candidate closest to wanted by edit distance, ignoring case, for "did
// you mean ...?" hints; "" when none is within max(3, wanted.size() / 3)
// edits. Ties go to the earlier candidate.
std::string ClosestName(const std::string& wanted, const std::vector<std::string>& candidates);

// Reads a whole file as bytes; nullopt when it cannot be opened or read, is not a
// regular file or is larger than MAX_TEXT_FILE_BYTES. Kept apart from the parsers so
// they stay free of I/O.
constexpr std::uintmax_t MAX_TEXT_FILE_BYTES = 16 * 1024 * 1024;
std::optional<std::string> ReadTextFile(const std::filesystem::path& path);

}  // namespace aperios
