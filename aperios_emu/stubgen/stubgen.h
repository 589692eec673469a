// stubgen.h: our stubgen2, which turns an object's stub.cfg into def.h,
// entry.h, <Obj>Stub.h and <Obj>Stub.cc, the glue between an OPEN-R object's
// member functions and the entry selectors the kernel calls.
//
// Parse and Generate are pure (text in, text out) so the tests can check every
// rule without touching the disk; main.cpp does the I/O.
#ifndef AIBO_STUBGEN_STUBGEN_H
#define AIBO_STUBGEN_STUBGEN_H

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace aperios::stubgen {

enum class Severity { WARNING, ERROR };

struct Diagnostic {
    std::string file;
    int line = 0;  // 1-based; problems with no line of their own (a missing key) use line 1
    Severity severity = Severity::ERROR;
    std::string message;
};

// "stub.cfg:12: error: ...", the form compilers use, so editors and CI can jump to it.
std::string FormatDiagnostic(const Diagnostic& diagnostic);

enum class ServiceKind { SUBJECT, OBSERVER };

// One `Service : "Obj.Sub.Data.S|O", f1(), f2()` line.
struct ServiceDecl {
    ServiceKind kind = ServiceKind::SUBJECT;
    std::string service_name;  // "Obj.Sub.Data.S", without the quotes
    std::string object_part;
    std::string subname;
    std::string data_name;
    // Control and Ready for a subject, Connect and Notify for an observer; an
    // empty string stands for `null`.
    std::string first_function;
    std::string second_function;
    int line = 0;
};

struct ExtraDecl {
    std::string function;
    int line = 0;
};

// The parsed model. Subjects, observers and extras keep stub.cfg order, which
// fixes the sbj/obs/entry indices and the selectors.
struct StubConfig {
    std::string object_name;
    std::vector<ServiceDecl> subjects;
    std::vector<ServiceDecl> observers;
    std::vector<ExtraDecl> extras;
};

struct ParseResult {
    std::optional<StubConfig> config;     // set only when there were no errors
    std::vector<Diagnostic> diagnostics;  // errors and warnings, in line order

    bool Ok() const { return config.has_value(); }
};

// file_name is only used in diagnostics.
ParseResult Parse(std::string_view text, const std::string& file_name);

struct GeneratedFile {
    std::string name;  // a bare file name, e.g. "BlinkingLEDStub.cc"
    std::string contents;
};

struct GeneratedFiles {
    GeneratedFile def_h;
    GeneratedFile entry_h;
    GeneratedFile stub_h;
    GeneratedFile stub_cc;

    std::array<const GeneratedFile*, 4> All() const {
        return {&def_h, &entry_h, &stub_h, &stub_cc};
    }
};

// Expects a config that Parse accepted.
GeneratedFiles Generate(const StubConfig& config);

// Selector numbering, shared by Generate and the tests so both agree with Sony's
// layout: hooks 0-3, then every Control, every Ready, every Connect, every
// Notify, then the Extra entries.
constexpr int NUM_OF_HOOKS = 4;
int ControlSelector(const StubConfig& config, int subject_index);
int ReadySelector(const StubConfig& config, int subject_index);
int ConnectSelector(const StubConfig& config, int observer_index);
int NotifySelector(const StubConfig& config, int observer_index);
int NumOfBasicEntries(const StubConfig& config);
int ExtraSelector(const StubConfig& config, int extra_index);

// The report Sony's stubgen2 prints on stdout ("Object = ...", "numOfSubject  = ...").
std::string Summary(const StubConfig& config);

}  // namespace aperios::stubgen

#endif  // AIBO_STUBGEN_STUBGEN_H
