// stubgen.cpp: stub.cfg parser and the generator of the four stub files.
//
// The accepted syntax follows Sony's stubgen2 (keys matched at the start of a
// line, anything else ignored), but where Sony silently skipped a malformed
// line or died without saying where, we report file:line and keep going so
// that one run shows every problem.
#include "stubgen.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <sstream>

namespace aperios::stubgen {
namespace {

// Caps NumOf values so a typo cannot make us print a million-entry table.
constexpr long MAX_SERVICES = 1000;

// Hook stub names in selector order (oentryINIT, START, STOP, DESTROY).
const char* const HOOK_NAMES[] = {"Init", "Start", "Stop", "Destroy"};

bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v'; }

std::string_view Trim(std::string_view s) {
    while (!s.empty() && IsBlank(s.front())) s.remove_prefix(1);
    while (!s.empty() && IsBlank(s.back())) s.remove_suffix(1);
    return s;
}

bool IsIdentifierStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool IsIdentifierChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

bool IsIdentifier(std::string_view s) {
    if (s.empty() || !IsIdentifierStart(s.front())) return false;
    return std::all_of(s.begin(), s.end(), IsIdentifierChar);
}

// Sony's parser read lines with Perl's <> and deleted every CR, so CRLF files
// work; we also take a lone CR as a line end (old Mac editors), where Sony
// would have run the whole file together.
std::vector<std::string_view> SplitLines(std::string_view text) {
    std::vector<std::string_view> lines;
    size_t start = 0;
    for (size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '\n' && text[i] != '\r') continue;
        lines.push_back(text.substr(start, i - start));
        if (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
        start = i + 1;
    }
    if (start < text.size()) lines.push_back(text.substr(start));
    return lines;
}

// Trailing "// ..." on a key line: Sony would have folded it into a function
// name and died, but nothing legitimate in stub.cfg contains "//".
std::string_view StripTrailingComment(std::string_view s) {
    const size_t pos = s.find("//");
    return pos == std::string_view::npos ? s : s.substr(0, pos);
}

enum class Key { NONE, OBJECT_NAME, NUM_SUBJECT, NUM_OBSERVER, SERVICE, EXTRA };

// Mirrors Sony's /^\s*Key\s*:/ matching: the key must be a whole word followed
// (after blanks) by a colon; anything else is not a key line.
Key MatchKey(std::string_view line, std::string_view* word_out, std::string_view* rest) {
    size_t i = 0;
    while (i < line.size() && IsBlank(line[i])) ++i;
    const size_t word_start = i;
    while (i < line.size() && IsIdentifierChar(line[i])) ++i;
    const std::string_view word = line.substr(word_start, i - word_start);
    while (i < line.size() && IsBlank(line[i])) ++i;
    if (i >= line.size() || line[i] != ':') return Key::NONE;
    *word_out = word;
    *rest = Trim(StripTrailingComment(line.substr(i + 1)));
    if (word == "ObjectName") return Key::OBJECT_NAME;
    if (word == "NumOfOSubject" || word == "NumOfSubject") return Key::NUM_SUBJECT;
    if (word == "NumOfOObserver" || word == "NumOfObserver") return Key::NUM_OBSERVER;
    if (word == "Service") return Key::SERVICE;
    if (word == "Extra") return Key::EXTRA;
    return Key::NONE;
}

std::vector<std::string_view> SplitFields(std::string_view s) {
    std::vector<std::string_view> fields;
    size_t start = 0;
    for (;;) {
        const size_t comma = s.find(',', start);
        fields.push_back(
            Trim(s.substr(start, comma == std::string_view::npos ? s.npos : comma - start)));
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    return fields;
}

std::string Quote(std::string_view s) { return "'" + std::string(s) + "'"; }

// The value of a NumOf / ObjectName key and whatever followed it on the line.
struct KeyValue {
    std::string_view value;
    std::string_view trailing;
};

KeyValue SplitFirstToken(std::string_view rest) {
    size_t i = 0;
    while (i < rest.size() && !IsBlank(rest[i])) ++i;
    return {rest.substr(0, i), Trim(rest.substr(i))};
}

struct CountKey {
    long value = -1;  // -1: key absent or unparsable
    int line = 0;
    bool present = false;
    std::string spelling;  // as written (NumOfOSubject or NumOfSubject), for messages
};

class Parser {
public:
    explicit Parser(const std::string& file_name) : m_file_name(file_name) {}

    ParseResult Run(std::string_view text) {
        // A UTF-8 BOM would hide the first key from the line matcher.
        if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
        const std::vector<std::string_view> lines = SplitLines(text);
        for (size_t i = 0; i < lines.size(); ++i) ParseLine(lines[i], static_cast<int>(i) + 1);
        CheckWhole();

        std::stable_sort(m_result.diagnostics.begin(), m_result.diagnostics.end(),
                         [](const Diagnostic& a, const Diagnostic& b) { return a.line < b.line; });
        if (!m_has_error) m_result.config = std::move(m_config);
        return std::move(m_result);
    }

private:
    void Error(int line, std::string message) { Report(line, Severity::ERROR, std::move(message)); }
    void Warning(int line, std::string message) {
        Report(line, Severity::WARNING, std::move(message));
    }

    void Report(int line, Severity severity, std::string message) {
        if (severity == Severity::ERROR) m_has_error = true;
        m_result.diagnostics.push_back({m_file_name, line, severity, std::move(message)});
    }

    void WarnTrailing(int line, std::string_view key, std::string_view trailing) {
        if (!trailing.empty())
            Warning(line,
                    "ignoring " + Quote(trailing) + " after the " + std::string(key) + " value");
    }

    void ParseLine(std::string_view line, int line_no) {
        std::string_view word;
        std::string_view rest;
        switch (MatchKey(line, &word, &rest)) {
            case Key::NONE:
                return;  // Sony ignores such lines; teams use them for comments
            case Key::OBJECT_NAME:
                ParseObjectName(rest, line_no);
                return;
            case Key::NUM_SUBJECT:
                ParseCount(rest, line_no, word, &m_num_subject);
                return;
            case Key::NUM_OBSERVER:
                ParseCount(rest, line_no, word, &m_num_observer);
                return;
            case Key::SERVICE:
                ParseService(rest, line_no);
                return;
            case Key::EXTRA:
                ParseExtra(rest, line_no);
                return;
        }
    }

    void ParseObjectName(std::string_view rest, int line_no) {
        m_object_name_key_seen = true;
        const KeyValue kv = SplitFirstToken(rest);
        if (kv.value.empty()) {
            Error(line_no, "ObjectName has no value (expected 'ObjectName : <ClassName>')");
            return;
        }
        // The name becomes a class name (`<Obj> Self;`) and part of file names.
        if (!IsIdentifier(kv.value)) {
            Error(line_no, "ObjectName " + Quote(kv.value) +
                               " is not a C++ identifier (it names the object's class)");
            return;
        }
        if (m_object_name_line != 0 && m_config.object_name != kv.value)
            Warning(line_no, "ObjectName given again; " + Quote(kv.value) + " replaces " +
                                 Quote(m_config.object_name) + " from line " +
                                 std::to_string(m_object_name_line));
        WarnTrailing(line_no, "ObjectName", kv.trailing);
        m_config.object_name = std::string(kv.value);
        m_object_name_line = line_no;
    }

    void ParseCount(std::string_view rest, int line_no, std::string_view key, CountKey* count) {
        const KeyValue kv = SplitFirstToken(rest);
        const std::string key_name(key);
        if (count->present && count->line != 0)
            Warning(line_no, key_name + " given again; this value replaces the one from line " +
                                 std::to_string(count->line));
        count->present = true;
        count->line = line_no;
        count->value = -1;
        count->spelling = key_name;
        if (kv.value.empty() || !std::all_of(kv.value.begin(), kv.value.end(), [](char c) {
                return std::isdigit(static_cast<unsigned char>(c)) != 0;
            })) {
            Error(line_no, key_name + " expects a number, got " + Quote(kv.value));
            return;
        }
        long value = 0;
        for (char c : kv.value) {
            value = value * 10 + (c - '0');
            if (value > MAX_SERVICES) {
                Error(line_no, key_name + " is " + std::string(kv.value) + "; at most " +
                                   std::to_string(MAX_SERVICES) + " services are supported");
                return;
            }
        }
        WarnTrailing(line_no, key_name, kv.trailing);
        count->value = value;
    }

    // Parses one function field of a Service line; nullopt after reporting an error.
    std::optional<std::string> ParseFunction(std::string_view field, int line_no,
                                             std::string_view role) {
        const std::string role_name(role);
        if (field == "null") return std::string();
        if (field.empty()) {
            Error(line_no, "missing the " + role_name + " function (write Name() or null)");
            return std::nullopt;
        }
        if (IsIdentifier(field)) {
            Error(line_no, role_name + " function " + Quote(field) + " is missing () (write " +
                               std::string(field) + "() or null)");
            return std::nullopt;
        }
        const size_t open = field.rfind('(');
        if (open != std::string_view::npos && field.back() == ')') {
            const std::string_view name = Trim(field.substr(0, open));
            const std::string_view args = Trim(field.substr(open + 1, field.size() - open - 2));
            if (IsIdentifier(name) && args.empty()) return std::string(name);
            if (IsIdentifier(name)) {
                Error(line_no, role_name + " function " + Quote(field) +
                                   ": stub.cfg names the function only; write " +
                                   std::string(name) + "()");
                return std::nullopt;
            }
        }
        Error(line_no,
              role_name + " function " + Quote(field) + " is not a function name with () or null");
        return std::nullopt;
    }

    void ParseService(std::string_view rest, int line_no) {
        const std::vector<std::string_view> fields = SplitFields(rest);
        const std::string_view quoted = fields[0];
        const std::string form =
            "expected \"Object.Subname.Data.S\" or \"Object.Subname.Data.O\" in double quotes";
        if (quoted.size() < 2 || quoted.front() != '"' || quoted.back() != '"') {
            Error(line_no, "service name " + Quote(quoted) + " is not quoted; " + form);
            m_service_kind_unknown = true;
            return;
        }
        const std::string_view name = quoted.substr(1, quoted.size() - 2);
        std::vector<std::string_view> parts;
        for (size_t start = 0;;) {
            const size_t dot = name.find('.', start);
            parts.push_back(
                name.substr(start, dot == std::string_view::npos ? name.npos : dot - start));
            if (dot == std::string_view::npos) break;
            start = dot + 1;
        }
        const bool parts_ok =
            parts.size() == 4 && std::all_of(parts.begin(), parts.end(), [](std::string_view part) {
                return !part.empty() && std::none_of(part.begin(), part.end(), [](char c) {
                    return IsBlank(c) || c == '"' || c == '\\' ||
                           !std::isprint(static_cast<unsigned char>(c));
                });
            });
        if (!parts_ok || (parts[3] != "S" && parts[3] != "O")) {
            Error(line_no, "service name " + std::string(quoted) + " is malformed; " + form);
            m_service_kind_unknown = true;
            return;
        }

        ServiceDecl decl;
        decl.kind = parts[3] == "S" ? ServiceKind::SUBJECT : ServiceKind::OBSERVER;
        decl.service_name = std::string(name);
        decl.object_part = std::string(parts[0]);
        decl.subname = std::string(parts[1]);
        decl.data_name = std::string(parts[2]);
        decl.line = line_no;
        const bool is_subject = decl.kind == ServiceKind::SUBJECT;
        // Counted even if the rest of the line is bad, so a typo in a function
        // name does not also produce a misleading count mismatch.
        ++(is_subject ? m_subject_count : m_observer_count);

        bool ok = true;
        const std::string constant = (is_subject ? "sbj" : "obs") + decl.subname;
        if (!IsIdentifier(decl.subname)) {
            Error(line_no, "subname " + Quote(decl.subname) + " of service \"" + decl.service_name +
                               "\" is not a C++ identifier (it becomes the constant " + constant +
                               ")");
            ok = false;
        } else {
            std::map<std::string, int>& seen =
                is_subject ? m_subject_subnames : m_observer_subnames;
            const auto [it, inserted] = seen.emplace(decl.subname, line_no);
            if (!inserted) {
                Error(line_no, std::string(is_subject ? "subject" : "observer") + " subname " +
                                   Quote(decl.subname) + " already used on line " +
                                   std::to_string(it->second) +
                                   " (both would define the constant " + constant + ")");
                ok = false;
            }
        }

        const std::string_view first_role = is_subject ? "Control" : "Connect";
        const std::string_view second_role = is_subject ? "Ready" : "Notify";
        if (fields.size() < 3) {
            Error(line_no, "service \"" + decl.service_name +
                               "\" needs two functions after the name (" + std::string(first_role) +
                               " and " + std::string(second_role) + "), each Name() or null");
            ok = false;
        } else {
            const std::optional<std::string> first = ParseFunction(fields[1], line_no, first_role);
            const std::optional<std::string> second =
                ParseFunction(fields[2], line_no, second_role);
            if (first && second) {
                decl.first_function = *first;
                decl.second_function = *second;
            } else {
                ok = false;
            }
            if (fields.size() > 3)
                Warning(line_no, "ignoring " + std::to_string(fields.size() - 3) +
                                     " field(s) after the two functions of service \"" +
                                     decl.service_name + "\"");
        }
        if (!ok) return;
        (is_subject ? m_config.subjects : m_config.observers).push_back(std::move(decl));
    }

    void ParseExtra(std::string_view rest, int line_no) {
        const size_t close = rest.find(')');
        const std::string_view func =
            close == std::string_view::npos ? rest : Trim(rest.substr(0, close + 1));
        const std::string_view trailing =
            close == std::string_view::npos ? std::string_view() : Trim(rest.substr(close + 1));
        if (func.empty()) {
            Error(line_no, "Extra has no function (expected 'Extra : Name()')");
            return;
        }
        const std::optional<std::string> name = ParseFunction(func, line_no, "Extra");
        if (!name) return;
        if (name->empty()) {
            Error(line_no, "Extra cannot be null; name a member function, e.g. 'Extra : Name()'");
            return;
        }
        if (!trailing.empty())
            Warning(line_no, "one function per Extra line; ignoring " + Quote(trailing) +
                                 " (give it its own Extra line)");
        m_config.extras.push_back({*name, line_no});
    }

    void CheckCount(const CountKey& count, std::string_view key, std::string_view kind_word,
                    const std::vector<ServiceDecl>& decls, int listed, const std::string& dummy) {
        const std::string key_name = count.present ? count.spelling : std::string(key);
        const std::string kind(kind_word);
        const std::string advice =
            "at least one " + kind + " service is required; use a dummy service such as " + dummy;
        if (!count.present) {
            if (listed == 0) {
                Error(1, "missing '" + key_name + " : N'; " + advice);
            } else {
                Error(decls.empty() ? 1 : decls.front().line, "missing '" + key_name + " : N' (" +
                                                                  std::to_string(listed) + " " +
                                                                  kind + " service(s) listed)");
            }
            return;
        }
        if (count.value < 0) return;  // already reported as not a number
        if (count.value == 0) {
            Error(count.line, key_name + " is 0; " + advice);
            return;
        }
        if (m_service_kind_unknown) return;  // a malformed Service line makes the tally unreliable
        if (count.value != listed)
            Error(count.line, key_name + " is " + std::to_string(count.value) + " but " +
                                  std::to_string(listed) + " " + kind + " service(s) (." +
                                  (kind == "subject" ? "S" : "O") + ") are listed");
    }

    // Every extern "C" symbol the stub defines, so an Extra function whose
    // generated names (_F, _Fstub) collide with one is rejected here rather
    // than as a redefinition error from the compiler.
    void CheckExtras() {
        std::map<std::string, std::string> symbols;
        for (const char* hook : HOOK_NAMES) symbols["_" + std::string(hook)] = "a hook stub";
        for (int i = 0; i < NUM_OF_HOOKS; ++i)
            symbols["_hookstub" + std::to_string(i)] = "a hook entry";
        const auto add_indexed = [&symbols](long count,
                                            std::initializer_list<const char*> prefixes) {
            for (long i = 0; i < count; ++i)
                for (const char* prefix : prefixes)
                    symbols[std::string(prefix) + std::to_string(i)] = "a service stub";
        };
        add_indexed(m_subject_count, {"_Control", "_Ready", "_controlstub", "_readystub"});
        add_indexed(m_observer_count, {"_Connect", "_Notify", "_connectstub", "_notifystub"});
        symbols["PrologueEntry"] = "the prologue entry";

        std::map<std::string, int> extra_lines;
        for (const ExtraDecl& extra : m_config.extras) {
            const auto [it, inserted] = extra_lines.emplace(extra.function, extra.line);
            if (!inserted) {
                Error(extra.line, "Extra function " + Quote(extra.function) +
                                      " already listed on line " + std::to_string(it->second));
                continue;
            }
            for (const std::string& symbol :
                 {"_" + extra.function, "_" + extra.function + "stub"}) {
                const auto [sym, fresh] = symbols.emplace(symbol, "Extra " + extra.function + "()");
                if (!fresh) {
                    Error(extra.line, "Extra function " + Quote(extra.function) + " would define " +
                                          symbol + ", which is already " + sym->second);
                    break;
                }
            }
        }
    }

    void CheckWhole() {
        const bool have_name = m_object_name_line != 0;
        if (!m_object_name_key_seen) Error(1, "missing 'ObjectName : <ClassName>'");
        const std::string obj = have_name ? m_config.object_name : std::string("Obj");
        CheckCount(m_num_subject, "NumOfOSubject", "subject", m_config.subjects, m_subject_count,
                   "\"" + obj + ".DummySubject.DoNotConnect.S\", null, null");
        CheckCount(m_num_observer, "NumOfOObserver", "observer", m_config.observers,
                   m_observer_count, "\"" + obj + ".DummyObserver.DoNotConnect.O\", null, null");
        CheckExtras();
        if (!have_name) return;
        // Several Sony samples do this (copied objects), so warn once per name, not per line.
        std::set<std::string> warned;
        for (const auto* decls : {&m_config.subjects, &m_config.observers})
            for (const ServiceDecl& decl : *decls)
                if (decl.object_part != m_config.object_name &&
                    warned.insert(decl.object_part).second)
                    Warning(decl.line, "service \"" + decl.service_name + "\" names object " +
                                           Quote(decl.object_part) + ", not ObjectName " +
                                           Quote(m_config.object_name) +
                                           " (accepted, as by Sony's stubgen2; CONNECT.CFG must "
                                           "use the name as written)");
    }

    std::string m_file_name;
    ParseResult m_result;
    StubConfig m_config;
    bool m_has_error = false;
    int m_object_name_line = 0;
    bool m_object_name_key_seen =
        false;  // even if its value was rejected, which was reported there
    CountKey m_num_subject;
    CountKey m_num_observer;
    long m_subject_count = 0;
    long m_observer_count = 0;
    bool m_service_kind_unknown = false;
    std::map<std::string, int> m_subject_subnames;
    std::map<std::string, int> m_observer_subnames;
};

// ---- generation ----

std::string Header(const std::string& file_name) {
    return "// " + file_name +
           ": generated by stubgen2 (aibo emulator) from stub.cfg. Do not edit.\n";
}

// "{ 4, 5, 6 }" for count selectors starting at first.
std::string SelectorList(int first, int count) {
    std::string out = "{ ";
    for (int i = 0; i < count; ++i) out += (i ? ", " : "") + std::to_string(first + i);
    return out + " }";
}

std::string StringList(const std::vector<ServiceDecl>& decls) {
    std::string out;
    for (size_t i = 0; i < decls.size(); ++i)
        out += "    \"" + decls[i].service_name + "\"" + (i + 1 < decls.size() ? ",\n" : "\n");
    return out;
}

std::string GenerateDefH(const StubConfig& config) {
    std::ostringstream out;
    out << Header("def.h") << "#ifndef _def_h_DEFINED\n#define _def_h_DEFINED\n\n";
    out << "const char* const objectName = \"" << config.object_name << "\";\n\n";
    out << "const int numOfSubject  = " << config.subjects.size() << ";\n";
    out << "const int numOfObserver = " << config.observers.size() << ";\n\n";
    out << "const char* const subjectService[numOfSubject] = {\n"
        << StringList(config.subjects) << "};\n";
    out << "const char* const observerService[numOfObserver] = {\n"
        << StringList(config.observers) << "};\n\n";
    out << "// Indices into subject[] and observer[], in stub.cfg order.\n";
    for (size_t i = 0; i < config.subjects.size(); ++i)
        out << "const int sbj" << config.subjects[i].subname << " = " << i << ";\n";
    for (size_t i = 0; i < config.observers.size(); ++i)
        out << "const int obs" << config.observers[i].subname << " = " << i << ";\n";
    out << "\n#endif // _def_h_DEFINED\n";
    return out.str();
}

std::string GenerateEntryH(const StubConfig& config) {
    const int num_subject = static_cast<int>(config.subjects.size());
    const int num_observer = static_cast<int>(config.observers.size());
    std::ostringstream out;
    out << Header("entry.h") << "#ifndef _entry_h_DEFINED\n#define _entry_h_DEFINED\n\n";
    out << "#include <Types.h>\n#include \"def.h\"\n\n";
    out << "const int numOfHook = " << NUM_OF_HOOKS << ";\n\n";
    out << "// Selectors the kernel calls this object by; hooks are oentryINIT..oentryDESTROY.\n";
    out << "const Selector Entry_Hook   [numOfHook]     = " << SelectorList(0, NUM_OF_HOOKS)
        << ";\n";
    out << "const Selector Entry_Control[numOfSubject]  = "
        << SelectorList(ControlSelector(config, 0), num_subject) << ";\n";
    out << "const Selector Entry_Ready  [numOfSubject]  = "
        << SelectorList(ReadySelector(config, 0), num_subject) << ";\n";
    out << "const Selector Entry_Connect[numOfObserver] = "
        << SelectorList(ConnectSelector(config, 0), num_observer) << ";\n";
    out << "const Selector Entry_Notify [numOfObserver] = "
        << SelectorList(NotifySelector(config, 0), num_observer) << ";\n\n";
    out << "const longword numOfBasicEntries = " << NumOfBasicEntries(config) << ";\n";
    if (!config.extras.empty()) {
        out << "\n// Extra entries, indexed by the entry<Func> constants: "
               "Extra_Entry[entry<Func>].\n";
        out << "const Selector Extra_Entry[] = "
            << SelectorList(ExtraSelector(config, 0), static_cast<int>(config.extras.size()))
            << ";\n";
        for (size_t i = 0; i < config.extras.size(); ++i)
            out << "const int entry" << config.extras[i].function << " = " << i << ";\n";
    }
    out << "\n#endif // _entry_h_DEFINED\n";
    return out.str();
}

std::string GenerateStubH(const StubConfig& config, const std::string& file_name) {
    std::ostringstream out;
    out << Header(file_name);
    // Guard and OPENR_STUBGEN as Sony's, since SDK headers and user code may test them.
    out << "#ifndef _stub_h_DEFINED\n#define _stub_h_DEFINED\n\n";
    out << "#ifndef OPENR_STUBGEN\n#define OPENR_STUBGEN\n#endif\n\n";
    out << "#include <OPENR/OPENR.h>\n#include <OPENR/OPENRMessages.h>\n#include "
           "<OPENR/ObjcommMessages.h>\n"
           "#include <OPENR/stub_macro.h>\n#include \"def.h\"\n\n";
    out << "extern \"C\" {\n";
    for (const char* hook : HOOK_NAMES) out << "    StubFuncDeclare_Basic(" << hook << ")\n";
    for (size_t i = 0; i < config.subjects.size(); ++i)
        out << "    StubFuncDeclare_Subject(" << i << ")\n";
    for (size_t i = 0; i < config.observers.size(); ++i)
        out << "    StubFuncDeclare_Observer(" << i << ")\n";
    for (const ExtraDecl& extra : config.extras)
        out << "    void _" << extra.function << "(void*);\n";
    out << "}\n\n#endif // _stub_h_DEFINED\n";
    return out.str();
}

void DefineStub(std::ostringstream& out, const char* macro, size_t index,
                const std::string& function) {
    if (function.empty())
        out << "StubFuncDefine_" << macro << "_nofunc(" << index << ")\n";
    else
        out << "StubFuncDefine_" << macro << "(" << index << ", " << function << ")\n";
}

std::string GenerateStubCc(const StubConfig& config, const std::string& file_name,
                           const std::string& stub_h_name) {
    const std::string& obj = config.object_name;
    std::ostringstream out;
    out << Header(file_name);
    out << "#ifndef OPENR_STUBGEN\n#define OPENR_STUBGEN\n#endif\n\n";
    out << "#include <apsys.h>\n#include <MCOOP.h>\n#include <ObjectEntryTable.h>\n#include "
           "<OPENR/stub_macro.h>\n"
           "#include \"def.h\"\n#include \"entry.h\"\n#include \""
        << stub_h_name << "\"\n\n";
    out << "// The object itself: the stubs below call its members through Self.\n";
    out << "#include \"" << obj << ".h\"\n" << obj << " Self;\n\n";

    for (const char* hook : HOOK_NAMES) out << "StubFuncDefine_Basic(" << hook << ")\n";
    for (size_t i = 0; i < config.subjects.size(); ++i) {
        DefineStub(out, "Control", i, config.subjects[i].first_function);
        DefineStub(out, "Ready", i, config.subjects[i].second_function);
    }
    for (size_t i = 0; i < config.observers.size(); ++i) {
        DefineStub(out, "Connect", i, config.observers[i].first_function);
        DefineStub(out, "Notify", i, config.observers[i].second_function);
    }
    if (!config.extras.empty()) out << "\n";
    for (const ExtraDecl& extra : config.extras)
        out << "extern \"C\" void _" << extra.function << "(void* msg) {\n    Self."
            << extra.function << "(msg);\n    Return();\n}\n";

    out << "\n// Entry points the kernel jumps to, one per selector.\n";
    for (int i = 0; i < NUM_OF_HOOKS; ++i)
        out << "GEN_ENTRY(_hookstub" << i << ", _" << HOOK_NAMES[i] << ");\n";
    for (size_t i = 0; i < config.subjects.size(); ++i)
        out << "GEN_ENTRY(_controlstub" << i << ", _Control" << i << ");\n"
            << "GEN_ENTRY(_readystub" << i << ", _Ready" << i << ");\n";
    for (size_t i = 0; i < config.observers.size(); ++i)
        out << "GEN_ENTRY(_connectstub" << i << ", _Connect" << i << ");\n"
            << "GEN_ENTRY(_notifystub" << i << ", _Notify" << i << ");\n";
    for (const ExtraDecl& extra : config.extras)
        out << "GEN_ENTRY(_" << extra.function << "stub, _" << extra.function << ");\n";
    out << "GEN_ENTRY(PrologueEntry, Prologue);\n\n";

    out << "ObjectEntry ObjectEntryTable[] = {\n";
    for (int i = 0; i < NUM_OF_HOOKS; ++i)
        out << "    {Entry_Hook[" << i << "], (Entry)_hookstub" << i << "},\n";
    for (size_t i = 0; i < config.subjects.size(); ++i)
        out << "    {Entry_Control[" << i << "], (Entry)_controlstub" << i << "},\n"
            << "    {Entry_Ready[" << i << "], (Entry)_readystub" << i << "},\n";
    for (size_t i = 0; i < config.observers.size(); ++i)
        out << "    {Entry_Connect[" << i << "], (Entry)_connectstub" << i << "},\n"
            << "    {Entry_Notify[" << i << "], (Entry)_notifystub" << i << "},\n";
    for (size_t i = 0; i < config.extras.size(); ++i)
        out << "    {Extra_Entry[" << i << "], (Entry)_" << config.extras[i].function << "stub},\n";
    out << "    {UNDEF, (Entry)ENTRY_UNDEF}\n};\n";
    return out.str();
}

int NumSubjects(const StubConfig& config) { return static_cast<int>(config.subjects.size()); }
int NumObservers(const StubConfig& config) { return static_cast<int>(config.observers.size()); }

}  // namespace

std::string FormatDiagnostic(const Diagnostic& diagnostic) {
    return diagnostic.file + ":" + std::to_string(diagnostic.line) + ": " +
           (diagnostic.severity == Severity::ERROR ? "error: " : "warning: ") + diagnostic.message;
}

ParseResult Parse(std::string_view text, const std::string& file_name) {
    return Parser(file_name).Run(text);
}

int ControlSelector(const StubConfig& config, int subject_index) {
    return NUM_OF_HOOKS + subject_index;
}
int ReadySelector(const StubConfig& config, int subject_index) {
    return NUM_OF_HOOKS + NumSubjects(config) + subject_index;
}
int ConnectSelector(const StubConfig& config, int observer_index) {
    return NUM_OF_HOOKS + 2 * NumSubjects(config) + observer_index;
}
int NotifySelector(const StubConfig& config, int observer_index) {
    return NUM_OF_HOOKS + 2 * NumSubjects(config) + NumObservers(config) + observer_index;
}
int NumOfBasicEntries(const StubConfig& config) {
    return NUM_OF_HOOKS + 2 * (NumSubjects(config) + NumObservers(config));
}
int ExtraSelector(const StubConfig& config, int extra_index) {
    return NumOfBasicEntries(config) + extra_index;
}

GeneratedFiles Generate(const StubConfig& config) {
    GeneratedFiles files;
    files.def_h = {"def.h", GenerateDefH(config)};
    files.entry_h = {"entry.h", GenerateEntryH(config)};
    const std::string stub_h = config.object_name + "Stub.h";
    const std::string stub_cc = config.object_name + "Stub.cc";
    files.stub_h = {stub_h, GenerateStubH(config, stub_h)};
    files.stub_cc = {stub_cc, GenerateStubCc(config, stub_cc, stub_h)};
    return files;
}

std::string Summary(const StubConfig& config) {
    const auto function_or_null = [](const std::string& f) {
        return f.empty() ? std::string("null") : f;
    };
    std::ostringstream out;
    out << "Object = " << config.object_name << "\n";
    out << "numOfSubject  = " << config.subjects.size() << "\n";
    out << "numOfObserver = " << config.observers.size() << "\n";
    for (const ServiceDecl& s : config.subjects)
        out << "Service name = \"" << s.service_name << "\"\n"
            << "\tControl Function = " << function_or_null(s.first_function) << "\n"
            << "\tReady Function   = " << function_or_null(s.second_function) << "\n";
    for (const ServiceDecl& o : config.observers)
        out << "Service name = \"" << o.service_name << "\"\n"
            << "\tConnect Function = " << function_or_null(o.first_function) << "\n"
            << "\tNotify Function  = " << function_or_null(o.second_function) << "\n";
    for (const ExtraDecl& e : config.extras) out << "Extra function = " << e.function << "\n";
    return out.str();
}

}  // namespace aperios::stubgen
