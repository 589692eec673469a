// Tests for our stubgen2: the stub.cfg parser (accepted syntax, every error with
// its line number), the generated def.h/entry.h/Stub.h/Stub.cc text (selector
// numbering as Sony's tool lays it out), and end to end, that the built
// stubgen2 binary writes files that compile against our OPEN-R headers.
#include "stubgen.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using aperios::stubgen::Diagnostic;
using aperios::stubgen::FormatDiagnostic;
using aperios::stubgen::Generate;
using aperios::stubgen::GeneratedFiles;
using aperios::stubgen::Parse;
using aperios::stubgen::ParseResult;
using aperios::stubgen::Severity;
using aperios::stubgen::StubConfig;

const char* const BLINKING_LED_CFG =
    "ObjectName : BlinkingLED\n"
    "NumOfOSubject   : 1\n"
    "NumOfOObserver  : 1\n"
    "Service : \"BlinkingLED.Blink.OCommandVectorData.S\", null, Ready()\n"
    "Service : \"BlinkingLED.DummyObserver.DoNotConnect.O\", null, null\n"
    "Extra : UpdatePowerStatus()\n";

// Two of each kind, so that Sony's "all Controls, then all Readys" ordering is
// distinguishable from interleaving, plus two Extras.
const char* const MULTI_CFG =
    "ObjectName : Multi\n"
    "NumOfOSubject  : 2\n"
    "NumOfOObserver : 3\n"
    "Service : \"Multi.CmdA.OCommandVectorData.S\", ControlA(), ReadyA()\n"
    "Service : \"Multi.Sensor.OSensorFrameVectorData.O\", ConnectS(), NotifySensor()\n"
    "Service : \"Multi.CmdB.OCommandVectorData.S\", null, ReadyB()\n"
    "Service : \"Multi.Image.OFbkImageVectorData.O\", null, NotifyImage()\n"
    "Service : \"Multi.Dummy.DoNotConnect.O\", null, null\n"
    "Extra : ListenCont()\n"
    "Extra : SendCont()\n";

StubConfig MustParse(const std::string& text) {
    ParseResult result = Parse(text, "stub.cfg");
    std::string diagnostics;
    for (const Diagnostic& d : result.diagnostics) diagnostics += FormatDiagnostic(d) + "\n";
    EXPECT_TRUE(result.Ok()) << diagnostics;
    return result.Ok() ? *result.config : StubConfig();
}

std::vector<Diagnostic> Errors(const ParseResult& result) {
    std::vector<Diagnostic> errors;
    for (const Diagnostic& d : result.diagnostics)
        if (d.severity == Severity::ERROR) errors.push_back(d);
    return errors;
}

std::string AllDiagnostics(const ParseResult& result) {
    std::string out;
    for (const Diagnostic& d : result.diagnostics) out += FormatDiagnostic(d) + "\n";
    return out;
}

// Expects exactly one error, on line, whose text contains fragment.
void ExpectSingleError(const std::string& text, int line, const std::string& fragment) {
    const ParseResult result = Parse(text, "stub.cfg");
    EXPECT_FALSE(result.Ok());
    const std::vector<Diagnostic> errors = Errors(result);
    ASSERT_EQ(errors.size(), 1u) << AllDiagnostics(result);
    EXPECT_EQ(errors[0].line, line) << AllDiagnostics(result);
    EXPECT_EQ(errors[0].file, "stub.cfg");
    EXPECT_NE(errors[0].message.find(fragment), std::string::npos) << AllDiagnostics(result);
    EXPECT_EQ(
        FormatDiagnostic(errors[0]).rfind("stub.cfg:" + std::to_string(line) + ": error: ", 0), 0u);
}

bool Contains(const std::string& haystack, const std::string& needle) {
    return haystack.find(needle) != std::string::npos;
}

// ---- parsing ----

TEST(StubgenParse, BlinkingLedExampleFromSpec) {
    const StubConfig config = MustParse(BLINKING_LED_CFG);
    EXPECT_EQ(config.object_name, "BlinkingLED");
    ASSERT_EQ(config.subjects.size(), 1u);
    ASSERT_EQ(config.observers.size(), 1u);
    EXPECT_EQ(config.subjects[0].service_name, "BlinkingLED.Blink.OCommandVectorData.S");
    EXPECT_EQ(config.subjects[0].object_part, "BlinkingLED");
    EXPECT_EQ(config.subjects[0].subname, "Blink");
    EXPECT_EQ(config.subjects[0].data_name, "OCommandVectorData");
    EXPECT_EQ(config.subjects[0].first_function, "");  // null
    EXPECT_EQ(config.subjects[0].second_function, "Ready");
    EXPECT_EQ(config.subjects[0].line, 4);
    EXPECT_EQ(config.observers[0].subname, "DummyObserver");
    EXPECT_EQ(config.observers[0].first_function, "");
    EXPECT_EQ(config.observers[0].second_function, "");
    ASSERT_EQ(config.extras.size(), 1u);
    EXPECT_EQ(config.extras[0].function, "UpdatePowerStatus");
    EXPECT_EQ(config.extras[0].line, 6);
}

TEST(StubgenParse, KeyVariantsAndSpacing) {
    // Tekkotsu spells the counts NumOfSubject/NumOfObserver; spacing varies.
    const StubConfig config = MustParse(
        "  ObjectName:Tk\n"
        "NumOfSubject\t: 1\n"
        "NumOfObserver :1\n"
        "Service:\"Tk.Out.OCommandVectorData.S\",null,Ready ()\n"
        "\tService :  \"Tk.In.OSensorFrameVectorData.O\" ,  Connect() , Notify( )\n");
    EXPECT_EQ(config.object_name, "Tk");
    ASSERT_EQ(config.subjects.size(), 1u);
    ASSERT_EQ(config.observers.size(), 1u);
    EXPECT_EQ(config.subjects[0].second_function, "Ready");
    EXPECT_EQ(config.observers[0].first_function, "Connect");
    EXPECT_EQ(config.observers[0].second_function, "Notify");
}

TEST(StubgenParse, ServicesMayComeInAnyOrderAndKeepTheirOrderWithinKind) {
    const StubConfig config = MustParse(MULTI_CFG);
    ASSERT_EQ(config.subjects.size(), 2u);
    ASSERT_EQ(config.observers.size(), 3u);
    EXPECT_EQ(config.subjects[0].subname, "CmdA");
    EXPECT_EQ(config.subjects[1].subname, "CmdB");
    EXPECT_EQ(config.observers[0].subname, "Sensor");
    EXPECT_EQ(config.observers[1].subname, "Image");
    EXPECT_EQ(config.observers[2].subname, "Dummy");
    ASSERT_EQ(config.extras.size(), 2u);
    EXPECT_EQ(config.extras[1].function, "SendCont");
}

TEST(StubgenParse, CommentAndUnknownLinesAreIgnored) {
    const StubConfig config = MustParse(
        "//\n// Copyright header as in Sony's samples\n//\n\n"
        "# hash comment\n"
        "// Service : \"X.Commented.Out.S\", null, null\n"
        "ObjectName : BlinkingLED // trailing comment\n"
        "Comment : this key is not known\n"
        "NumOfOSubject : 1\n"
        "NumOfOObserver : 1\n"
        "Service : \"BlinkingLED.Blink.OCommandVectorData.S\", null, Ready() // why\n"
        "Service : \"BlinkingLED.DummyObserver.DoNotConnect.O\", null, null\n");
    EXPECT_EQ(config.object_name, "BlinkingLED");
    EXPECT_EQ(config.subjects.size(), 1u);
    EXPECT_EQ(config.subjects[0].second_function, "Ready");
}

TEST(StubgenParse, CrlfLineEndings) {
    std::string text;
    for (char c : std::string(BLINKING_LED_CFG)) {
        if (c == '\n') text += '\r';
        text += c;
    }
    const StubConfig config = MustParse(text);
    EXPECT_EQ(config.object_name, "BlinkingLED");
    EXPECT_EQ(config.subjects[0].second_function, "Ready");
    EXPECT_EQ(config.extras[0].function, "UpdatePowerStatus");
    EXPECT_EQ(config.extras[0].line, 6);
    // The generated text must not carry the CRs along.
    const GeneratedFiles files = Generate(config);
    for (const auto* file : files.All()) EXPECT_FALSE(Contains(file->contents, "\r")) << file->name;
}

TEST(StubgenParse, ByteOrderMarkAndLoneCrLineEnds) {
    // Sony's tool missed the first key after a BOM and ran CR-only files into one line.
    std::string text = "\xEF\xBB\xBF" + std::string(BLINKING_LED_CFG);
    std::replace(text.begin(), text.end(), '\n', '\r');
    const StubConfig config = MustParse(text);
    EXPECT_EQ(config.object_name, "BlinkingLED");
    EXPECT_EQ(config.extras[0].line, 6);
}

TEST(StubgenParse, CrlfErrorLinesStillCount) {
    ExpectSingleError(
        "ObjectName : A\r\nNumOfOSubject : 1\r\nNumOfOObserver : 1\r\n"
        "Service : \"A.S.D.S\", null, null\r\nService : \"A.O.D.O\", null, Notify\r\n",
        5, "missing ()");
}

TEST(StubgenParse, DummyServices) {
    const StubConfig config = MustParse(
        "ObjectName : HelloWorld\nNumOfOSubject : 1\nNumOfOObserver : 1\n"
        "Service : \"HelloWorld.DummySubject.DoNotConnect.S\", null, null\n"
        "Service : \"HelloWorld.DummyObserver.DontConnect.O\", null, null\n");
    EXPECT_EQ(config.subjects[0].subname, "DummySubject");
    EXPECT_EQ(config.observers[0].data_name, "DontConnect");
    const GeneratedFiles files = Generate(config);
    EXPECT_TRUE(Contains(files.stub_cc.contents, "StubFuncDefine_Control_nofunc(0)"));
    EXPECT_TRUE(Contains(files.stub_cc.contents, "StubFuncDefine_Ready_nofunc(0)"));
    EXPECT_TRUE(Contains(files.stub_cc.contents, "StubFuncDefine_Connect_nofunc(0)"));
    EXPECT_TRUE(Contains(files.stub_cc.contents, "StubFuncDefine_Notify_nofunc(0)"));
    EXPECT_FALSE(Contains(files.entry_h.contents, "Extra_Entry"));
}

TEST(StubgenParse, ServiceObjectDifferentFromObjectNameIsOnlyAWarning) {
    // Sony's own ObjectComm-multi samples do this.
    const ParseResult result = Parse(
        "ObjectName : SampleObserver\nNumOfOSubject : 1\nNumOfOObserver : 1\n"
        "Service : \"SampleObserver1.DummySubject.DoNotConnect.S\", null, null\n"
        "Service : \"SampleObserver1.ReceiveString.char.O\", null, Notify()\n",
        "stub.cfg");
    ASSERT_TRUE(result.Ok()) << AllDiagnostics(result);
    ASSERT_EQ(result.diagnostics.size(), 1u) << AllDiagnostics(result);
    EXPECT_EQ(result.diagnostics[0].severity, Severity::WARNING);
    EXPECT_EQ(result.diagnostics[0].line, 4);
    EXPECT_EQ(FormatDiagnostic(result.diagnostics[0]).rfind("stub.cfg:4: warning: ", 0), 0u);
    EXPECT_EQ(result.config->subjects[0].service_name,
              "SampleObserver1.DummySubject.DoNotConnect.S");
}

// ---- errors ----

TEST(StubgenErrors, MissingParenthesesOnServiceFunction) {
    ExpectSingleError(
        "ObjectName : A\nNumOfOSubject : 1\nNumOfOObserver : 1\n"
        "Service : \"A.Out.D.S\", null, Ready\n"
        "Service : \"A.In.D.O\", null, null\n",
        4, "missing ()");
}

TEST(StubgenErrors, MissingParenthesesOnExtra) {
    ExpectSingleError(
        "ObjectName : A\nNumOfOSubject : 1\nNumOfOObserver : 1\n"
        "Service : \"A.Out.D.S\", null, null\n"
        "Service : \"A.In.D.O\", null, null\n"
        "Extra : SendCont\n",
        6, "missing ()");
}

TEST(StubgenErrors, MissingFunctionFields) {
    ExpectSingleError(
        "ObjectName : A\nNumOfOSubject : 1\nNumOfOObserver : 1\n"
        "Service : \"A.Out.D.S\", null, null\n"
        "Service : \"A.In.D.O\", Notify()\n",
        5, "needs two functions");
}

TEST(StubgenErrors, FunctionWithArguments) {
    ExpectSingleError(
        "ObjectName : A\nNumOfOSubject : 1\nNumOfOObserver : 1\n"
        "Service : \"A.Out.D.S\", null, Ready(const OReadyEvent&)\n"
        "Service : \"A.In.D.O\", null, null\n",
        4, "Ready()");
}

TEST(StubgenErrors, MissingObjectName) {
    ExpectSingleError(
        "NumOfOSubject : 1\nNumOfOObserver : 1\n"
        "Service : \"A.Out.D.S\", null, null\nService : \"A.In.D.O\", null, null\n",
        1, "ObjectName");
}

TEST(StubgenErrors, ObjectNameNotAnIdentifier) {
    ExpectSingleError(
        "ObjectName : 2Fast\nNumOfOSubject : 1\nNumOfOObserver : 1\n"
        "Service : \"2Fast.Out.D.S\", null, null\nService : \"2Fast.In.D.O\", null, null\n",
        1, "not a C++ identifier");
}

TEST(StubgenErrors, ZeroSubjectsSuggestsDummy) {
    ExpectSingleError(
        "ObjectName : A\nNumOfOSubject : 0\nNumOfOObserver : 1\n"
        "Service : \"A.In.D.O\", null, null\n",
        2, "A.DummySubject.DoNotConnect.S");
}

TEST(StubgenErrors, ZeroObserversSuggestsDummy) {
    ExpectSingleError(
        "ObjectName : A\nNumOfOSubject : 1\n"
        "Service : \"A.Out.D.S\", null, null\nNumOfOObserver : 0\n",
        4, "A.DummyObserver.DoNotConnect.O");
}

TEST(StubgenErrors, MissingCountAndNoServicesSuggestsDummy) {
    ExpectSingleError("ObjectName : A\nNumOfOSubject : 1\nService : \"A.Out.D.S\", null, null\n", 1,
                      "at least one observer");
}

TEST(StubgenErrors, SubjectCountMismatchReportsTheNumOfLine) {
    ExpectSingleError(
        "ObjectName : A\n\nNumOfOSubject : 2\nNumOfOObserver : 1\n"
        "Service : \"A.Out.D.S\", null, null\nService : \"A.In.D.O\", null, null\n",
        3, "NumOfOSubject is 2 but 1");
}

TEST(StubgenErrors, ObserverCountMismatchReportsTheNumOfLine) {
    ExpectSingleError(
        "ObjectName : A\nNumOfSubject : 1\nNumOfObserver : 1\n"
        "Service : \"A.Out.D.S\", null, null\nService : \"A.In.D.O\", null, null\n"
        "Service : \"A.In2.D.O\", null, null\n",
        3, "NumOfObserver is 1 but 2");  // in the spelling used
}

TEST(StubgenErrors, CountNotANumber) {
    ExpectSingleError(
        "ObjectName : A\nNumOfOSubject : one\nNumOfOObserver : 1\n"
        "Service : \"A.Out.D.S\", null, null\nService : \"A.In.D.O\", null, null\n",
        2, "expects a number");
}

TEST(StubgenErrors, ServiceNameNotQuoted) {
    // Sony silently skipped such a line and then complained about the count.
    ExpectSingleError(
        "ObjectName : A\nNumOfOSubject : 1\nNumOfOObserver : 1\n"
        "Service : A.Out.D.S, null, null\nService : \"A.In.D.O\", null, null\n",
        4, "not quoted");
}

TEST(StubgenErrors, ServiceNameWrongShape) {
    const char* const bad_names[] = {"\"A.Out.S\"", "\"A.Out.D.E.S\"", "\"A.Out.D.X\"",
                                     "\"A..D.S\"",  "\"A.Out.D.s\"",   "\"A.Out.D.S"};
    for (const char* name : bad_names) {
        SCOPED_TRACE(name);
        ExpectSingleError(std::string("ObjectName : A\nNumOfOSubject : 1\nNumOfOObserver : 1\n"
                                      "Service : \"A.Out.D.S\", null, null\nService : ") +
                              name + ", null, null\nService : \"A.In.D.O\", null, null\n",
                          5, "Object.Subname.Data.S");
    }
}

TEST(StubgenErrors, SubnameNotAnIdentifier) {
    ExpectSingleError(
        "ObjectName : A\nNumOfOSubject : 1\nNumOfOObserver : 1\n"
        "Service : \"A.Out-1.D.S\", null, null\nService : \"A.In.D.O\", null, null\n",
        4, "sbjOut-1");
}

TEST(StubgenErrors, DuplicateSubname) {
    ExpectSingleError(
        "ObjectName : A\nNumOfOSubject : 2\nNumOfOObserver : 1\n"
        "Service : \"A.Out.D.S\", null, null\n"
        "Service : \"A.Out.E.S\", null, null\n"
        "Service : \"A.In.D.O\", null, null\n",
        5, "line 4");
}

TEST(StubgenErrors, SameSubnameForSubjectAndObserverIsFine) {
    // They become sbjCmd and obsCmd, which do not clash.
    const StubConfig config = MustParse(
        "ObjectName : A\nNumOfOSubject : 1\nNumOfOObserver : 1\n"
        "Service : \"A.Cmd.D.S\", null, null\nService : \"A.Cmd.D.O\", null, null\n");
    EXPECT_TRUE(Contains(Generate(config).def_h.contents, "sbjCmd"));
    EXPECT_TRUE(Contains(Generate(config).def_h.contents, "obsCmd"));
}

TEST(StubgenErrors, DuplicateExtra) {
    ExpectSingleError(
        "ObjectName : A\nNumOfOSubject : 1\nNumOfOObserver : 1\n"
        "Service : \"A.Out.D.S\", null, null\nService : \"A.In.D.O\", null, null\n"
        "Extra : SendCont()\nExtra : SendCont()\n",
        7, "already listed on line 6");
}

TEST(StubgenErrors, ExtraClashingWithGeneratedStub) {
    ExpectSingleError(
        "ObjectName : A\nNumOfOSubject : 1\nNumOfOObserver : 1\n"
        "Service : \"A.Out.D.S\", null, null\nService : \"A.In.D.O\", null, null\n"
        "Extra : Init()\n",
        6, "_Init");
}

TEST(StubgenErrors, AllErrorsReportedInLineOrder) {
    const ParseResult result = Parse(
        "NumOfOSubject : 1\nNumOfOObserver : 1\n"
        "Service : \"A.Out.D.S\", null, Ready\n"
        "Service : \"A.In.D.O\", null, null\n"
        "Extra : Foo\n",
        "robot/stub.cfg");
    EXPECT_FALSE(result.Ok());
    const std::vector<Diagnostic> errors = Errors(result);
    ASSERT_EQ(errors.size(), 3u) << AllDiagnostics(result);
    EXPECT_EQ(errors[0].line, 1);  // missing ObjectName
    EXPECT_EQ(errors[1].line, 3);
    EXPECT_EQ(errors[2].line, 5);
    EXPECT_EQ(FormatDiagnostic(errors[1]).rfind("robot/stub.cfg:3: error: ", 0), 0u);
}

// ---- generation ----

TEST(StubgenGenerate, FileNames) {
    const GeneratedFiles files = Generate(MustParse(BLINKING_LED_CFG));
    EXPECT_EQ(files.def_h.name, "def.h");
    EXPECT_EQ(files.entry_h.name, "entry.h");
    EXPECT_EQ(files.stub_h.name, "BlinkingLEDStub.h");
    EXPECT_EQ(files.stub_cc.name, "BlinkingLEDStub.cc");
    for (const auto* file : files.All()) {
        EXPECT_EQ(
            file->contents.rfind("// " + file->name + ": generated by stubgen2 (aibo emulator)", 0),
            0u);
        EXPECT_FALSE(Contains(file->contents, "Sony")) << file->name;
    }
}

TEST(StubgenGenerate, DefH) {
    const std::string def_h = Generate(MustParse(MULTI_CFG)).def_h.contents;
    EXPECT_TRUE(Contains(def_h, "const char* const objectName = \"Multi\";"));
    EXPECT_TRUE(Contains(def_h, "const int numOfSubject  = 2;"));
    EXPECT_TRUE(Contains(def_h, "const int numOfObserver = 3;"));
    EXPECT_TRUE(Contains(def_h,
                         "const char* const subjectService[numOfSubject] = {\n"
                         "    \"Multi.CmdA.OCommandVectorData.S\",\n"
                         "    \"Multi.CmdB.OCommandVectorData.S\"\n};"));
    EXPECT_TRUE(Contains(def_h, "    \"Multi.Dummy.DoNotConnect.O\"\n};"));
    EXPECT_TRUE(Contains(def_h, "const int sbjCmdA = 0;"));
    EXPECT_TRUE(Contains(def_h, "const int sbjCmdB = 1;"));
    EXPECT_TRUE(Contains(def_h, "const int obsSensor = 0;"));
    EXPECT_TRUE(Contains(def_h, "const int obsImage = 1;"));
    EXPECT_TRUE(Contains(def_h, "const int obsDummy = 2;"));
}

TEST(StubgenGenerate, SelectorNumberingAsSony) {
    const StubConfig config = MustParse(MULTI_CFG);
    const std::string entry_h = Generate(config).entry_h.contents;
    // 2 subjects, 3 observers: hooks 0-3, Control 4-5, Ready 6-7, Connect 8-10,
    // Notify 11-13, basic = 14, extras 14-15.
    EXPECT_TRUE(Contains(entry_h, "Entry_Hook   [numOfHook]     = { 0, 1, 2, 3 };"));
    EXPECT_TRUE(Contains(entry_h, "Entry_Control[numOfSubject]  = { 4, 5 };"));
    EXPECT_TRUE(Contains(entry_h, "Entry_Ready  [numOfSubject]  = { 6, 7 };"));
    EXPECT_TRUE(Contains(entry_h, "Entry_Connect[numOfObserver] = { 8, 9, 10 };"));
    EXPECT_TRUE(Contains(entry_h, "Entry_Notify [numOfObserver] = { 11, 12, 13 };"));
    EXPECT_TRUE(Contains(entry_h, "const longword numOfBasicEntries = 14;"));
    EXPECT_TRUE(Contains(entry_h, "const Selector Extra_Entry[] = { 14, 15 };"));
    EXPECT_TRUE(Contains(entry_h, "const int entryListenCont = 0;"));
    EXPECT_TRUE(Contains(entry_h, "const int entrySendCont = 1;"));

    EXPECT_EQ(aperios::stubgen::ControlSelector(config, 1), 5);
    EXPECT_EQ(aperios::stubgen::ReadySelector(config, 0), 6);
    EXPECT_EQ(aperios::stubgen::ConnectSelector(config, 2), 10);
    EXPECT_EQ(aperios::stubgen::NotifySelector(config, 0), 11);
    EXPECT_EQ(aperios::stubgen::NumOfBasicEntries(config), 14);
    EXPECT_EQ(aperios::stubgen::ExtraSelector(config, 1), 15);
}

TEST(StubgenGenerate, BlinkingLedEntryH) {
    const std::string entry_h = Generate(MustParse(BLINKING_LED_CFG)).entry_h.contents;
    EXPECT_TRUE(Contains(entry_h, "#include <Types.h>\n#include \"def.h\"\n"));
    EXPECT_TRUE(Contains(entry_h, "Entry_Control[numOfSubject]  = { 4 };"));
    EXPECT_TRUE(Contains(entry_h, "Entry_Ready  [numOfSubject]  = { 5 };"));
    EXPECT_TRUE(Contains(entry_h, "Entry_Connect[numOfObserver] = { 6 };"));
    EXPECT_TRUE(Contains(entry_h, "Entry_Notify [numOfObserver] = { 7 };"));
    EXPECT_TRUE(Contains(entry_h, "numOfBasicEntries = 8;"));
    EXPECT_TRUE(Contains(entry_h, "Extra_Entry[] = { 8 };"));
    EXPECT_TRUE(Contains(entry_h, "const int entryUpdatePowerStatus = 0;"));
}

TEST(StubgenGenerate, StubH) {
    const std::string stub_h = Generate(MustParse(MULTI_CFG)).stub_h.contents;
    EXPECT_TRUE(Contains(stub_h, "#include <OPENR/stub_macro.h>"));
    EXPECT_TRUE(Contains(stub_h, "StubFuncDeclare_Basic(Init)"));
    EXPECT_TRUE(Contains(stub_h, "StubFuncDeclare_Basic(Destroy)"));
    EXPECT_TRUE(Contains(stub_h, "StubFuncDeclare_Subject(1)"));
    EXPECT_FALSE(Contains(stub_h, "StubFuncDeclare_Subject(2)"));
    EXPECT_TRUE(Contains(stub_h, "StubFuncDeclare_Observer(2)"));
    EXPECT_TRUE(Contains(stub_h, "void _SendCont(void*);"));
}

TEST(StubgenGenerate, StubCcDefinitionsAndTableInSonyOrder) {
    const std::string cc = Generate(MustParse(MULTI_CFG)).stub_cc.contents;
    EXPECT_TRUE(Contains(cc, "#include <apsys.h>"));
    EXPECT_TRUE(Contains(cc, "#include \"MultiStub.h\""));
    EXPECT_TRUE(Contains(cc, "#include \"Multi.h\"\nMulti Self;\n"));
    EXPECT_TRUE(Contains(cc,
                         "StubFuncDefine_Control(0, ControlA)\nStubFuncDefine_Ready(0, ReadyA)\n"
                         "StubFuncDefine_Control_nofunc(1)\nStubFuncDefine_Ready(1, ReadyB)\n"));
    EXPECT_TRUE(
        Contains(cc,
                 "StubFuncDefine_Connect(0, ConnectS)\nStubFuncDefine_Notify(0, NotifySensor)\n"
                 "StubFuncDefine_Connect_nofunc(1)\nStubFuncDefine_Notify(1, NotifyImage)\n"
                 "StubFuncDefine_Connect_nofunc(2)\nStubFuncDefine_Notify_nofunc(2)\n"));
    EXPECT_TRUE(Contains(
        cc, "extern \"C\" void _SendCont(void* msg) {\n    Self.SendCont(msg);\n    Return();\n}"));
    EXPECT_TRUE(Contains(cc,
                         "GEN_ENTRY(_hookstub0, _Init);\nGEN_ENTRY(_hookstub1, _Start);\n"
                         "GEN_ENTRY(_hookstub2, _Stop);\nGEN_ENTRY(_hookstub3, _Destroy);\n"));
    EXPECT_TRUE(
        Contains(cc, "GEN_ENTRY(_controlstub1, _Control1);\nGEN_ENTRY(_readystub1, _Ready1);\n"));
    EXPECT_TRUE(
        Contains(cc, "GEN_ENTRY(_connectstub2, _Connect2);\nGEN_ENTRY(_notifystub2, _Notify2);\n"));
    EXPECT_TRUE(Contains(cc, "GEN_ENTRY(_ListenContstub, _ListenCont);\n"));
    EXPECT_TRUE(Contains(cc, "GEN_ENTRY(PrologueEntry, Prologue);"));
    EXPECT_TRUE(Contains(cc,
                         "ObjectEntry ObjectEntryTable[] = {\n"
                         "    {Entry_Hook[0], (Entry)_hookstub0},\n"));
    EXPECT_TRUE(Contains(cc,
                         "    {Entry_Control[1], (Entry)_controlstub1},\n"
                         "    {Entry_Ready[1], (Entry)_readystub1},\n"
                         "    {Entry_Connect[0], (Entry)_connectstub0},\n"));
    EXPECT_TRUE(Contains(cc,
                         "    {Extra_Entry[1], (Entry)_SendContstub},\n"
                         "    {UNDEF, (Entry)ENTRY_UNDEF}\n};\n"));
}

TEST(StubgenGenerate, SummaryLikeSonys) {
    const std::string summary = aperios::stubgen::Summary(MustParse(BLINKING_LED_CFG));
    EXPECT_EQ(summary,
              "Object = BlinkingLED\n"
              "numOfSubject  = 1\n"
              "numOfObserver = 1\n"
              "Service name = \"BlinkingLED.Blink.OCommandVectorData.S\"\n"
              "\tControl Function = null\n"
              "\tReady Function   = Ready\n"
              "Service name = \"BlinkingLED.DummyObserver.DoNotConnect.O\"\n"
              "\tConnect Function = null\n"
              "\tNotify Function  = null\n"
              "Extra function = UpdatePowerStatus\n");
}

// ---- end to end: the built tool and a compiler ----

class StubgenEndToEnd : public ::testing::Test {
protected:
    void SetUp() override {
        char pattern[] = "/tmp/stubgen_test.XXXXXX";
        ASSERT_NE(mkdtemp(pattern), nullptr);
        m_dir = pattern;
    }
    void TearDown() override {
        std::error_code ignored;
        if (!HasFailure()) fs::remove_all(m_dir, ignored);
    }

    void WriteText(const std::string& name, const std::string& text) {
        std::ofstream out(m_dir / name, std::ios::binary);
        out << text;
    }

    // Runs command through the shell with its output in m_dir/name.log; returns the exit status.
    int Run(const std::string& command, const std::string& log_name) {
        const std::string log = (m_dir / (log_name + ".log")).string();
        const int status = std::system((command + " >'" + log + "' 2>&1").c_str());
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }

    std::string ReadText(const fs::path& path) {
        std::ifstream in(path, std::ios::binary);
        std::stringstream buffer;
        buffer << in.rdbuf();
        return buffer.str();
    }

    std::string Log(const std::string& log_name) { return ReadText(m_dir / (log_name + ".log")); }

    fs::path m_dir;
};

const char* const END_TO_END_CFG =
    "// An object with every kind of stub: functions and null, two services of\n"
    "// each kind, two Extras.\r\n"
    "ObjectName : Blinker\r\n"
    "NumOfOSubject  : 2\r\n"
    "NumOfOObserver : 2\r\n"
    "Service : \"Blinker.Led.OCommandVectorData.S\", Control(), Ready()\r\n"
    "Service : \"Blinker.DummySubject.DoNotConnect.S\", null, null\r\n"
    "Service : \"Blinker.Sensor.OSensorFrameVectorData.O\", Connect(), Notify()\r\n"
    "Service : \"Blinker.DummyObserver.DoNotConnect.O\", null, null\r\n"
    "Extra : UpdatePowerStatus()\r\n"
    "Extra : SendCont()\r\n";

// Written the way Sony's samples write an object header (C++98).
const char* const END_TO_END_HEADER =
    "#ifndef Blinker_h_DEFINED\n"
    "#define Blinker_h_DEFINED\n"
    "#include <OPENR/OObject.h>\n"
    "#include <OPENR/OSubject.h>\n"
    "#include <OPENR/OObserver.h>\n"
    "#include \"def.h\"\n"
    "class Blinker : public OObject {\n"
    "public:\n"
    "    Blinker();\n"
    "    virtual ~Blinker() {}\n"
    "    OSubject*  subject[numOfSubject];\n"
    "    OObserver* observer[numOfObserver];\n"
    "    virtual OStatus DoInit   (const OSystemEvent& event);\n"
    "    virtual OStatus DoStart  (const OSystemEvent& event);\n"
    "    virtual OStatus DoStop   (const OSystemEvent& event);\n"
    "    virtual OStatus DoDestroy(const OSystemEvent& event);\n"
    "    OStatus Control(const OControlEvent& event);\n"
    "    void Ready(const OReadyEvent& event);\n"
    "    OStatus Connect(const OConnectEvent& event);\n"
    "    void Notify(const ONotifyEvent& event);\n"
    "    void UpdatePowerStatus(void* msg);\n"
    "    void SendCont(void* msg);\n"
    "};\n"
    "#endif\n";

// The object's own code, using the generated constants the way samples do, so
// def.h/entry.h are checked against core_macro.h too.
const char* const END_TO_END_SOURCE =
    "#include <OPENR/core_macro.h>\n"
    "#include \"Blinker.h\"\n"
    "Blinker::Blinker() {}\n"
    "OStatus Blinker::DoInit(const OSystemEvent&) {\n"
    "    NEW_ALL_SUBJECT_AND_OBSERVER;\n"
    "    REGISTER_ALL_ENTRY;\n"
    "    SET_ALL_READY_AND_NOTIFY_ENTRY;\n"
    "    Selector s = Extra_Entry[entrySendCont] + Extra_Entry[entryUpdatePowerStatus];\n"
    "    (void)s; (void)subject[sbjLed]; (void)observer[obsSensor];\n"
    "    return oSUCCESS;\n"
    "}\n"
    "OStatus Blinker::DoStart(const OSystemEvent&) { ENABLE_ALL_SUBJECT; "
    "ASSERT_READY_TO_ALL_OBSERVER; return "
    "oSUCCESS; }\n"
    "OStatus Blinker::DoStop(const OSystemEvent&) { DISABLE_ALL_SUBJECT; "
    "DEASSERT_READY_TO_ALL_OBSERVER; return "
    "oSUCCESS; }\n"
    "OStatus Blinker::DoDestroy(const OSystemEvent&) { DELETE_ALL_SUBJECT_AND_OBSERVER; return "
    "oSUCCESS; }\n";

std::string CompileCommand(const fs::path& dir, const std::string& source,
                           const std::string& object) {
    return "cd '" + dir.string() +
           "' && g++ -std=gnu++98 -fpermissive -fPIC -c -I" AIBO_SOURCE_DIR
           "/openr_emu/include -I. " +
           source + " -o " + object;
}

TEST_F(StubgenEndToEnd, GeneratedStubCompilesAndDefinesTheEntries) {
    WriteText("stub.cfg", END_TO_END_CFG);
    WriteText("Blinker.h", END_TO_END_HEADER);
    WriteText("Blinker.cc", END_TO_END_SOURCE);
    const fs::path out_dir = m_dir / "gen";
    ASSERT_EQ(Run(std::string("'") + STUBGEN2_PATH + "' -o '" + out_dir.string() + "' '" +
                      (m_dir / "stub.cfg").string() + "'",
                  "stubgen2"),
              0)
        << Log("stubgen2");
    EXPECT_TRUE(
        Contains(Log("stubgen2"), "Object = Blinker\nnumOfSubject  = 2\nnumOfObserver = 2\n"))
        << Log("stubgen2");
    for (const char* name : {"def.h", "entry.h", "BlinkerStub.h", "BlinkerStub.cc"})
        EXPECT_TRUE(fs::exists(out_dir / name)) << name;
    // Nothing left behind but the four files.
    EXPECT_EQ(std::distance(fs::directory_iterator(out_dir), fs::directory_iterator()), 4);

    for (const char* name : {"Blinker.h", "Blinker.cc"})
        fs::copy_file(m_dir / name, out_dir / name);
    ASSERT_EQ(Run(CompileCommand(out_dir, "BlinkerStub.cc", "BlinkerStub.o"), "compile_stub"), 0)
        << Log("compile_stub");
    ASSERT_EQ(Run(CompileCommand(out_dir, "Blinker.cc", "Blinker.o"), "compile_object"), 0)
        << Log("compile_object");

    ASSERT_EQ(Run("nm --defined-only '" + (out_dir / "BlinkerStub.o").string() + "'", "nm"), 0)
        << Log("nm");
    std::set<std::string> defined;
    std::istringstream nm_lines(Log("nm"));
    for (std::string line; std::getline(nm_lines, line);) {
        std::istringstream fields(line);
        std::string address, type, name;
        if (fields >> address >> type >> name) defined.insert(name);
    }
    for (const char* symbol : {"ObjectEntryTable",
                               "Self",
                               "PrologueEntry",
                               "_Init",
                               "_Start",
                               "_Stop",
                               "_Destroy",
                               "_hookstub0",
                               "_hookstub1",
                               "_hookstub2",
                               "_hookstub3",
                               "_Control0",
                               "_Ready0",
                               "_Control1",
                               "_Ready1",
                               "_Connect0",
                               "_Notify0",
                               "_Connect1",
                               "_Notify1",
                               "_controlstub0",
                               "_readystub0",
                               "_controlstub1",
                               "_readystub1",
                               "_connectstub0",
                               "_notifystub0",
                               "_connectstub1",
                               "_notifystub1",
                               "_UpdatePowerStatus",
                               "_UpdatePowerStatusstub",
                               "_SendCont",
                               "_SendContstub"})
        EXPECT_EQ(defined.count(symbol), 1u) << symbol << " not defined; nm says:\n" << Log("nm");
}

TEST_F(StubgenEndToEnd, WritesIntoTheCurrentDirectoryByDefault) {
    WriteText("stub.cfg", BLINKING_LED_CFG);
    ASSERT_EQ(Run("cd '" + m_dir.string() + "' && '" + STUBGEN2_PATH + "' stub.cfg", "stubgen2"), 0)
        << Log("stubgen2");
    for (const char* name : {"def.h", "entry.h", "BlinkingLEDStub.h", "BlinkingLEDStub.cc"})
        EXPECT_TRUE(fs::exists(m_dir / name)) << name;
    EXPECT_EQ(ReadText(m_dir / "def.h"), Generate(MustParse(BLINKING_LED_CFG)).def_h.contents);
}

TEST_F(StubgenEndToEnd, ErrorExitsNonZeroNamesTheLineAndWritesNothing) {
    WriteText("stub.cfg",
              "ObjectName : A\nNumOfOSubject : 1\nNumOfOObserver : 1\n"
              "Service : \"A.Out.D.S\", null, Ready\nService : \"A.In.D.O\", null, null\n");
    const fs::path out_dir = m_dir / "gen";
    EXPECT_NE(
        Run("cd '" + m_dir.string() + "' && '" + STUBGEN2_PATH + "' -o gen stub.cfg", "stubgen2"),
        0);
    EXPECT_TRUE(Contains(Log("stubgen2"), "stub.cfg:4: error: ")) << Log("stubgen2");
    EXPECT_FALSE(Contains(Log("stubgen2"), "Object = ")) << Log("stubgen2");
    EXPECT_FALSE(fs::exists(out_dir / "def.h"));
    EXPECT_FALSE(fs::exists(m_dir / "def.h"));
}

TEST_F(StubgenEndToEnd, UsageErrors) {
    EXPECT_NE(Run(std::string("'") + STUBGEN2_PATH + "'", "no_args"), 0);
    EXPECT_TRUE(Contains(Log("no_args"), "usage: stubgen2")) << Log("no_args");
    EXPECT_NE(Run(std::string("'") + STUBGEN2_PATH + "' '" + (m_dir / "missing.cfg").string() + "'",
                  "missing"),
              0);
    EXPECT_TRUE(Contains(Log("missing"), "cannot read")) << Log("missing");
}

}  // namespace
