// Tests the memory-stick config parsers (aperios/config.h): OBJECT.CFG,
// CONNECT.CFG and DESIGNDB.CFG, their shared layout (comments, CRLF, [design]
// sections), every error each reports with its line, service names and the
// "did you mean" helper ClosestName.
#include "aperios/config.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace aperios {
namespace {

// Errors as "LINE: MESSAGE" strings, so one EXPECT shows them all on failure.
template <class T>
std::vector<std::string> ErrorLines(const Parsed<T>& parsed) {
    std::vector<std::string> out;
    for (const Diagnostic& d : parsed.errors)
        out.push_back(std::to_string(d.line) + ": " + d.message);
    return out;
}

template <class T>
void ExpectOneError(const Parsed<T>& parsed, int line, const std::string& fragment) {
    ASSERT_EQ(parsed.errors.size(), 1u) << ::testing::PrintToString(ErrorLines(parsed));
    EXPECT_FALSE(parsed.ok());
    EXPECT_EQ(parsed.errors[0].line, line);
    EXPECT_NE(parsed.errors[0].message.find(fragment), std::string::npos)
        << "message: " << parsed.errors[0].message << "\nwanted: " << fragment;
}

std::vector<std::string> Paths(const Parsed<ObjectCfgEntry>& parsed) {
    std::vector<std::string> out;
    for (const ObjectCfgEntry& e : parsed.entries) out.push_back(e.path);
    return out;
}

// ---- Diagnostic ----

TEST(DiagnosticTest, FormatsLikeACompiler) {
    Diagnostic d{"MS/OPEN-R/MW/CONF/OBJECT.CFG", 7, "something is wrong"};
    EXPECT_EQ(d.ToString(), "MS/OPEN-R/MW/CONF/OBJECT.CFG:7: error: something is wrong");
}

TEST(DiagnosticTest, CarriesTheFileName) {
    auto parsed = ParseObjectCfg("a b\n", "CONF/OBJECT.CFG");
    ASSERT_EQ(parsed.errors.size(), 1u);
    EXPECT_EQ(parsed.errors[0].file, "CONF/OBJECT.CFG");
    EXPECT_EQ(parsed.errors[0].ToString().rfind("CONF/OBJECT.CFG:1: error: ", 0), 0u);
}

// ---- OBJECT.CFG ----

TEST(ObjectCfgTest, ReadsOnePathPerLineInOrder) {
    auto parsed = ParseObjectCfg(
        "/MS/OPEN-R/MW/OBJS/POWERMON.BIN\n"
        "/MS/OPEN-R/MW/OBJS/BLINKLED.BIN\n",
        "OBJECT.CFG");
    EXPECT_TRUE(parsed.ok()) << ::testing::PrintToString(ErrorLines(parsed));
    ASSERT_EQ(parsed.entries.size(), 2u);
    EXPECT_EQ(parsed.entries[0].path, "/MS/OPEN-R/MW/OBJS/POWERMON.BIN");
    EXPECT_EQ(parsed.entries[0].line, 1);
    EXPECT_EQ(parsed.entries[1].path, "/MS/OPEN-R/MW/OBJS/BLINKLED.BIN");
    EXPECT_EQ(parsed.entries[1].line, 2);
}

TEST(ObjectCfgTest, EmptyTextIsAnEmptyList) {
    auto parsed = ParseObjectCfg("", "OBJECT.CFG");
    EXPECT_TRUE(parsed.ok());
    EXPECT_TRUE(parsed.entries.empty());
}

TEST(ObjectCfgTest, IgnoresCommentsAndBlankLines) {
    auto parsed = ParseObjectCfg(
        "#\n"
        "# objects to load\n"
        "\n"
        "   \t\n"
        "/MS/OPEN-R/MW/OBJS/A.BIN   # trailing comment\n"
        "#/MS/OPEN-R/MW/OBJS/DISABLED.BIN\n"
        "  /MS/OPEN-R/MW/OBJS/B.BIN  \n",
        "OBJECT.CFG");
    EXPECT_TRUE(parsed.ok()) << ::testing::PrintToString(ErrorLines(parsed));
    EXPECT_EQ(Paths(parsed),
              (std::vector<std::string>{"/MS/OPEN-R/MW/OBJS/A.BIN", "/MS/OPEN-R/MW/OBJS/B.BIN"}));
    EXPECT_EQ(parsed.entries[0].line, 5);
    EXPECT_EQ(parsed.entries[1].line, 7);
}

TEST(ObjectCfgTest, AcceptsCrlfAndAMissingFinalNewline) {
    auto parsed =
        ParseObjectCfg("/MS/OPEN-R/MW/OBJS/A.BIN\r\n\r\n/MS/OPEN-R/MW/OBJS/B.BIN", "OBJECT.CFG");
    EXPECT_TRUE(parsed.ok()) << ::testing::PrintToString(ErrorLines(parsed));
    EXPECT_EQ(Paths(parsed),
              (std::vector<std::string>{"/MS/OPEN-R/MW/OBJS/A.BIN", "/MS/OPEN-R/MW/OBJS/B.BIN"}));
    EXPECT_EQ(parsed.entries[1].line, 3);
}

TEST(ObjectCfgTest, SkipsAByteOrderMark) {
    auto parsed = ParseObjectCfg("\xEF\xBB\xBF/MS/OPEN-R/MW/OBJS/A.BIN\n", "OBJECT.CFG");
    EXPECT_TRUE(parsed.ok()) << ::testing::PrintToString(ErrorLines(parsed));
    EXPECT_EQ(Paths(parsed), (std::vector<std::string>{"/MS/OPEN-R/MW/OBJS/A.BIN"}));
}

TEST(ObjectCfgTest, KeepsThePathsSpelling) {
    auto parsed = ParseObjectCfg("/ms/open-r/mw/objs/BlinkLed.bin\n", "OBJECT.CFG");
    EXPECT_TRUE(parsed.ok()) << ::testing::PrintToString(ErrorLines(parsed));
    EXPECT_EQ(Paths(parsed), (std::vector<std::string>{"/ms/open-r/mw/objs/BlinkLed.bin"}));
}

TEST(ObjectCfgTest, MoreThanOneTokenIsAnError) {
    auto parsed = ParseObjectCfg(
        "/MS/OPEN-R/MW/OBJS/A.BIN\n"
        "/MS/OPEN-R/MW/OBJS/B.BIN /MS/OPEN-R/MW/OBJS/C.BIN\n",
        "OBJECT.CFG");
    ExpectOneError(parsed, 2, "expected one object path per line, found 2 items");
    EXPECT_EQ(Paths(parsed), (std::vector<std::string>{"/MS/OPEN-R/MW/OBJS/A.BIN"}));
}

TEST(ObjectCfgTest, PathOutsideMsIsAnError) {
    ExpectOneError(ParseObjectCfg("\nOPEN-R/MW/OBJS/A.BIN\n", "OBJECT.CFG"), 2,
                   "object path 'OPEN-R/MW/OBJS/A.BIN' must start with /MS/");
    ExpectOneError(ParseObjectCfg("/MSX/A.BIN\n", "OBJECT.CFG"), 1, "must start with /MS/");
    ExpectOneError(ParseObjectCfg("/MS/\n", "OBJECT.CFG"), 1, "must start with /MS/");
    ExpectOneError(ParseObjectCfg("/home/user/A.BIN\n", "OBJECT.CFG"), 1, "must start with /MS/");
}

TEST(ObjectCfgTest, MsPrefixIgnoresCase) {
    auto parsed = ParseObjectCfg("/Ms/OPEN-R/MW/OBJS/A.BIN\n", "OBJECT.CFG");
    EXPECT_TRUE(parsed.ok()) << ::testing::PrintToString(ErrorLines(parsed));
}

TEST(ObjectCfgTest, DuplicatePathIgnoringCaseNamesBothLines) {
    auto parsed = ParseObjectCfg(
        "/MS/OPEN-R/MW/OBJS/A.BIN\n"
        "/MS/OPEN-R/MW/OBJS/B.BIN\n"
        "\n"
        "/ms/open-r/mw/objs/a.bin\n",
        "OBJECT.CFG");
    ExpectOneError(parsed, 4, "is listed twice (lines 1 and 4)");
    EXPECT_NE(parsed.errors[0].message.find("/ms/open-r/mw/objs/a.bin"), std::string::npos);
    EXPECT_EQ(Paths(parsed),
              (std::vector<std::string>{"/MS/OPEN-R/MW/OBJS/A.BIN", "/MS/OPEN-R/MW/OBJS/B.BIN"}));
}

TEST(ObjectCfgTest, ReportsEveryErrorInOnePass) {
    auto parsed = ParseObjectCfg(
        "A.BIN\n"
        "/MS/X.BIN /MS/Y.BIN\n"
        "/MS/OPEN-R/MW/OBJS/OK.BIN\n"
        "[ERS-210\n",
        "OBJECT.CFG");
    ASSERT_EQ(parsed.errors.size(), 3u) << ::testing::PrintToString(ErrorLines(parsed));
    EXPECT_EQ(parsed.errors[0].line, 1);
    EXPECT_EQ(parsed.errors[1].line, 2);
    EXPECT_EQ(parsed.errors[2].line, 4);
    EXPECT_EQ(Paths(parsed), (std::vector<std::string>{"/MS/OPEN-R/MW/OBJS/OK.BIN"}));
}

// ---- Sections (shared by all three files; exercised through OBJECT.CFG) ----

constexpr const char* SECTIONED_OBJECT_CFG =
    "/MS/OPEN-R/MW/OBJS/POWERMON.BIN\n"  // 1: every robot
    "/MS/OPEN-R/MW/OBJS/BLINKLED.BIN\n"  // 2: every robot
    "\n"
    "[ERS-210]\n"
    "/MS/OPEN-R/MW/OBJS/MOVEEAR.BIN\n"  // 5
    "\n"
    "[ERS-220]\n"
    "/MS/OPEN-R/MW/OBJS/TAILLED.BIN\n"  // 8
    "[ERS-7]  # the newer dog\n"
    "/MS/OPEN-R/MW/OBJS/ERS7.BIN\n";  // 10

TEST(SectionTest, LinesBeforeAnySectionApplyToEveryRobot) {
    auto ers210 = ParseObjectCfg(SECTIONED_OBJECT_CFG, "OBJECT.CFG");  // Default design.
    EXPECT_TRUE(ers210.ok()) << ::testing::PrintToString(ErrorLines(ers210));
    EXPECT_EQ(Paths(ers210), (std::vector<std::string>{"/MS/OPEN-R/MW/OBJS/POWERMON.BIN",
                                                       "/MS/OPEN-R/MW/OBJS/BLINKLED.BIN",
                                                       "/MS/OPEN-R/MW/OBJS/MOVEEAR.BIN"}));
    EXPECT_EQ(ers210.entries[2].line, 5);

    auto ers220 = ParseObjectCfg(SECTIONED_OBJECT_CFG, "OBJECT.CFG", "ERS-220");
    EXPECT_TRUE(ers220.ok());
    EXPECT_EQ(Paths(ers220), (std::vector<std::string>{"/MS/OPEN-R/MW/OBJS/POWERMON.BIN",
                                                       "/MS/OPEN-R/MW/OBJS/BLINKLED.BIN",
                                                       "/MS/OPEN-R/MW/OBJS/TAILLED.BIN"}));

    auto ers7 = ParseObjectCfg(SECTIONED_OBJECT_CFG, "OBJECT.CFG", "ERS-7");
    EXPECT_TRUE(ers7.ok());
    EXPECT_EQ(Paths(ers7), (std::vector<std::string>{"/MS/OPEN-R/MW/OBJS/POWERMON.BIN",
                                                     "/MS/OPEN-R/MW/OBJS/BLINKLED.BIN",
                                                     "/MS/OPEN-R/MW/OBJS/ERS7.BIN"}));
}

TEST(SectionTest, AnUnknownDesignGetsOnlyTheCommonLines) {
    auto parsed = ParseObjectCfg(SECTIONED_OBJECT_CFG, "OBJECT.CFG", "ERS-110");
    EXPECT_TRUE(parsed.ok());
    EXPECT_EQ(Paths(parsed), (std::vector<std::string>{"/MS/OPEN-R/MW/OBJS/POWERMON.BIN",
                                                       "/MS/OPEN-R/MW/OBJS/BLINKLED.BIN"}));
}

TEST(SectionTest, AFileMayHoldOnlySections) {
    auto parsed = ParseObjectCfg("[ERS-220]\n/MS/A.BIN\n[ERS-210]\n/MS/B.BIN\n", "OBJECT.CFG");
    EXPECT_TRUE(parsed.ok());
    EXPECT_EQ(Paths(parsed), (std::vector<std::string>{"/MS/B.BIN"}));
}

TEST(SectionTest, ASectionMayBeReopened) {
    auto parsed = ParseObjectCfg(
        "[ERS-210]\n/MS/A.BIN\n[ERS-220]\n/MS/B.BIN\n[ERS-210]\n/MS/C.BIN\n", "OBJECT.CFG");
    EXPECT_TRUE(parsed.ok());
    EXPECT_EQ(Paths(parsed), (std::vector<std::string>{"/MS/A.BIN", "/MS/C.BIN"}));
}

TEST(SectionTest, HeaderToleratesSpaceCrlfAndCase) {
    auto parsed = ParseObjectCfg("  [ ers-210 ]  \r\n/MS/A.BIN\r\n", "OBJECT.CFG");
    EXPECT_TRUE(parsed.ok()) << ::testing::PrintToString(ErrorLines(parsed));
    EXPECT_EQ(Paths(parsed), (std::vector<std::string>{"/MS/A.BIN"}));
}

TEST(SectionTest, MalformedHeadersAreErrors) {
    for (const char* header :
         {"[ERS-210", "ERS-210]", "[]", "[ ]", "[ERS 210]", "[ERS-210] x", "[[ERS-210]]"}) {
        SCOPED_TRACE(header);
        auto parsed =
            ParseObjectCfg(std::string("/MS/A.BIN\n") + header + "\n/MS/B.BIN\n", "OBJECT.CFG");
        ExpectOneError(parsed, 2, "malformed section header");
        // The lines under a broken header belong to no robot.
        EXPECT_EQ(Paths(parsed), (std::vector<std::string>{"/MS/A.BIN"}));
    }
}

TEST(SectionTest, AGoodHeaderAfterABrokenOneRestoresFiltering) {
    auto parsed = ParseObjectCfg("[ERS-210\n/MS/A.BIN\n[ERS-210]\n/MS/B.BIN\n", "OBJECT.CFG");
    ExpectOneError(parsed, 1, "malformed section header '[ERS-210'");
    EXPECT_EQ(Paths(parsed), (std::vector<std::string>{"/MS/B.BIN"}));
}

TEST(SectionTest, SyntaxIsCheckedInEverySection) {
    // A typo in another robot's section still makes the file wrong.
    auto parsed = ParseObjectCfg("/MS/A.BIN\n[ERS-220]\nB.BIN\n", "OBJECT.CFG", "ERS-210");
    ExpectOneError(parsed, 3, "must start with /MS/");
    EXPECT_EQ(Paths(parsed), (std::vector<std::string>{"/MS/A.BIN"}));
}

TEST(SectionTest, DuplicatesCountOnlyLinesThatApply) {
    const char* text =
        "[ERS-210]\n/MS/OPEN-R/MW/OBJS/X.BIN\n"
        "[ERS-220]\n/MS/OPEN-R/MW/OBJS/X.BIN\n";
    EXPECT_TRUE(ParseObjectCfg(text, "OBJECT.CFG", "ERS-210").ok());
    EXPECT_TRUE(ParseObjectCfg(text, "OBJECT.CFG", "ERS-220").ok());

    // A common line and a section line both apply to the ERS-210.
    auto parsed = ParseObjectCfg("/MS/OPEN-R/MW/OBJS/X.BIN\n[ERS-210]\n/MS/OPEN-R/MW/OBJS/X.BIN\n",
                                 "OBJECT.CFG");
    ExpectOneError(parsed, 3, "(lines 1 and 3)");
}

// ---- Service names ----

TEST(ServiceNameTest, ParsesSubjectsAndObservers) {
    auto subject = ParseServiceName("BlinkingLED.Blink.OCommandVectorData.S");
    ASSERT_TRUE(subject.has_value());
    EXPECT_EQ(subject->object, "BlinkingLED");
    EXPECT_EQ(subject->name, "Blink");
    EXPECT_EQ(subject->data, "OCommandVectorData");
    EXPECT_EQ(subject->kind, 'S');
    EXPECT_TRUE(subject->IsSubject());
    EXPECT_FALSE(subject->IsObserver());
    EXPECT_EQ(subject->ToString(), "BlinkingLED.Blink.OCommandVectorData.S");

    auto observer = ParseServiceName("OVirtualRobotComm.Effector.OCommandVectorData.O");
    ASSERT_TRUE(observer.has_value());
    EXPECT_EQ(observer->kind, 'O');
    EXPECT_TRUE(observer->IsObserver());
    EXPECT_EQ(observer->ToString(), "OVirtualRobotComm.Effector.OCommandVectorData.O");
}

TEST(ServiceNameTest, RejectsMalformedNames) {
    for (const char* bad :
         {"", "A.B.C", "A.B.C.D.S", "A.B.C.X", "A.B.C.s", "A.B.C.SO", "A..C.S", ".B.C.S", "A.B..S",
          "A.B.C.", "A B.C.D.S", "A.B.C.S ", "A.B\t.C.S", "...."}) {
        EXPECT_FALSE(ParseServiceName(bad).has_value()) << "'" << bad << "'";
    }
}

TEST(ServiceNameTest, ComparesAllParts) {
    auto a = *ParseServiceName("A.B.C.S");
    EXPECT_EQ(a, *ParseServiceName("A.B.C.S"));
    EXPECT_NE(a, *ParseServiceName("A.B.C.O"));
    EXPECT_NE(a, *ParseServiceName("A.B.D.S"));
    EXPECT_NE(a, *ParseServiceName("a.B.C.S"));  // Case-sensitive, as on the robot.
}

// ---- CONNECT.CFG ----

TEST(ConnectCfgTest, ReadsConnections) {
    auto parsed = ParseConnectCfg(
        "# blinking\n"
        "BlinkingLED.Blink.OCommandVectorData.S OVirtualRobotComm.Effector.OCommandVectorData.O\n"
        "\n"
        "OVirtualRobotComm.Sensor.OSensorFrameVectorData.S\t\tSensorObserver.Sensor."
        "OSensorFrameVectorData.O  # tabs\n",
        "CONNECT.CFG");
    EXPECT_TRUE(parsed.ok()) << ::testing::PrintToString(ErrorLines(parsed));
    ASSERT_EQ(parsed.entries.size(), 2u);
    EXPECT_EQ(parsed.entries[0].subject.ToString(), "BlinkingLED.Blink.OCommandVectorData.S");
    EXPECT_EQ(parsed.entries[0].observer.ToString(),
              "OVirtualRobotComm.Effector.OCommandVectorData.O");
    EXPECT_EQ(parsed.entries[0].line, 2);
    EXPECT_EQ(parsed.entries[1].subject.object, "OVirtualRobotComm");
    EXPECT_EQ(parsed.entries[1].observer.name, "Sensor");
    EXPECT_EQ(parsed.entries[1].line, 4);
}

TEST(ConnectCfgTest, SeveralSubjectsMayShareAnObserver) {
    auto parsed = ParseConnectCfg(
        "MovingHead.Move.OCommandVectorData.S OVirtualRobotComm.Effector.OCommandVectorData.O\n"
        "MovingLegs.Move.OCommandVectorData.S OVirtualRobotComm.Effector.OCommandVectorData.O\n",
        "CONNECT.CFG");
    EXPECT_TRUE(parsed.ok()) << ::testing::PrintToString(ErrorLines(parsed));
    EXPECT_EQ(parsed.entries.size(), 2u);
}

TEST(ConnectCfgTest, FiltersBySection) {
    const char* text =
        "[ERS-210]\r\n"
        "OVirtualRobotComm.Sensor.OSensorFrameVectorData.S "
        "SensorObserver.SensorERS210.OSensorFrameVectorData.O\r\n"
        "\r\n"
        "[ERS-220]\r\n"
        "OVirtualRobotComm.Sensor.OSensorFrameVectorData.S "
        "SensorObserver.SensorERS220.OSensorFrameVectorData.O\r\n";
    auto ers210 = ParseConnectCfg(text, "CONNECT.CFG");
    EXPECT_TRUE(ers210.ok()) << ::testing::PrintToString(ErrorLines(ers210));
    ASSERT_EQ(ers210.entries.size(), 1u);
    EXPECT_EQ(ers210.entries[0].observer.name, "SensorERS210");
    EXPECT_EQ(ers210.entries[0].line, 2);

    auto ers220 = ParseConnectCfg(text, "CONNECT.CFG", "ERS-220");
    ASSERT_EQ(ers220.entries.size(), 1u);
    EXPECT_EQ(ers220.entries[0].observer.name, "SensorERS220");
    EXPECT_EQ(ers220.entries[0].line, 5);
}

TEST(ConnectCfgTest, WrongTokenCountIsAnError) {
    ExpectOneError(ParseConnectCfg("\nA.B.C.S\n", "CONNECT.CFG"), 2, "found 1 item");
    ExpectOneError(ParseConnectCfg("A.B.C.S D.E.C.O F.G.C.O\n", "CONNECT.CFG"), 1, "found 3 items");
    ExpectOneError(ParseConnectCfg("A.B.C.S D.E.C.O\nx\n", "CONNECT.CFG"), 2,
                   "expected 'Subject.Name.Data.S Observer.Name.Data.O'");
}

TEST(ConnectCfgTest, MalformedServiceNameIsAnError) {
    auto parsed = ParseConnectCfg("A.B.C.S D.E.C.O\nA.B.C.S D.E.O\n", "CONNECT.CFG");
    ExpectOneError(parsed, 2, "malformed service name 'D.E.O'");
    EXPECT_EQ(parsed.entries.size(), 1u);

    // Both names broken: one error for each.
    auto both = ParseConnectCfg("A.B.S D.E.O\n", "CONNECT.CFG");
    ASSERT_EQ(both.errors.size(), 2u);
    EXPECT_NE(both.errors[0].message.find("'A.B.S'"), std::string::npos);
    EXPECT_NE(both.errors[1].message.find("'D.E.O'"), std::string::npos);
    EXPECT_EQ(both.errors[1].line, 1);
}

TEST(ConnectCfgTest, ObserverFirstIsAnError) {
    auto parsed = ParseConnectCfg("A.B.C.O D.E.C.O\n", "CONNECT.CFG");
    ExpectOneError(parsed, 1, "the first service must be a subject (.S)");
    EXPECT_TRUE(parsed.entries.empty());
}

TEST(ConnectCfgTest, SwappedServicesAreOneError) {
    auto parsed = ParseConnectCfg("#\nD.E.C.O A.B.C.S\n", "CONNECT.CFG");
    ExpectOneError(parsed, 2, "the first service must be a subject (.S)");
    EXPECT_NE(parsed.errors[0].message.find("swapped"), std::string::npos);
}

TEST(ConnectCfgTest, SubjectSecondIsAnError) {
    ExpectOneError(ParseConnectCfg("A.B.C.S D.E.C.S\n", "CONNECT.CFG"), 1,
                   "the second service must be an observer (.O)");
}

TEST(ConnectCfgTest, DataNameMismatchIsAnError) {
    auto parsed = ParseConnectCfg(
        "\n\nBlinkingLED.Blink.OCommandVectorData.S "
        "OVirtualRobotComm.Effector.OSoundVectorData.O\n",
        "CONNECT.CFG");
    ExpectOneError(parsed, 3,
                   "data name mismatch: subject sends 'OCommandVectorData', observer expects "
                   "'OSoundVectorData'");
    EXPECT_TRUE(parsed.entries.empty());
}

TEST(ConnectCfgTest, SameConnectionTwiceIsAnError) {
    auto parsed = ParseConnectCfg(
        "A.B.C.S D.E.C.O\n"
        "A.B.C.S F.G.C.O\n"
        "A.B.C.S   D.E.C.O   # again\n",
        "CONNECT.CFG");
    ExpectOneError(parsed, 3, "connection 'A.B.C.S D.E.C.O' is listed twice (lines 1 and 3)");
    EXPECT_EQ(parsed.entries.size(), 2u);
}

TEST(ConnectCfgTest, SameConnectionInTwoSectionsIsFine) {
    const char* text = "[ERS-210]\nA.B.C.S D.E.C.O\n[ERS-220]\nA.B.C.S D.E.C.O\n";
    EXPECT_TRUE(ParseConnectCfg(text, "CONNECT.CFG").ok());
    EXPECT_TRUE(ParseConnectCfg(text, "CONNECT.CFG", "ERS-220").ok());
}

TEST(ConnectCfgTest, ErrorsInOtherSectionsAreStillReported) {
    auto parsed = ParseConnectCfg("[ERS-7]\nA.B.C.S D.E.X.O\n", "CONNECT.CFG");
    ExpectOneError(parsed, 2, "data name mismatch");
}

// ---- DESIGNDB.CFG ----

TEST(DesignDbTest, ReadsKeywordsAndPaths) {
    auto parsed = ParseDesignDb(
        "FOUND_SOUND     /MS/OPEN-R/MW/DATA/P/FOUND.WAV\r\n"
        "LOST_SOUND\t/MS/OPEN-R/MW/DATA/P/LOST.WAV\r\n",
        "DESIGNDB.CFG");
    EXPECT_TRUE(parsed.ok()) << ::testing::PrintToString(ErrorLines(parsed));
    ASSERT_EQ(parsed.entries.size(), 2u);
    EXPECT_EQ(parsed.entries[0].keyword, "FOUND_SOUND");
    EXPECT_EQ(parsed.entries[0].path, "/MS/OPEN-R/MW/DATA/P/FOUND.WAV");
    EXPECT_EQ(parsed.entries[0].line, 1);
    EXPECT_EQ(parsed.entries[1].keyword, "LOST_SOUND");
    EXPECT_EQ(parsed.entries[1].path, "/MS/OPEN-R/MW/DATA/P/LOST.WAV");
    EXPECT_EQ(parsed.entries[1].line, 2);
}

TEST(DesignDbTest, FiltersBySection) {
    const char* text =
        "#\n# DESIGNDB.CFG\n#\n\n"
        "[ERS-210]\n"
        "SAMPLE_DATA     /MS/OPEN-R/MW/DATA/P/ERS-210.TXT\n"  // 6
        "\n"
        "[ERS-220]\n"
        "SAMPLE_DATA     /MS/OPEN-R/MW/DATA/P/ERS-220.TXT\n"  // 9
        "\n"
        "[ERS-7]\n"
        "SAMPLE_DATA     /MS/OPEN-R/MW/DATA/P/ERS-7.TXT\n";  // 12
    auto ers210 = ParseDesignDb(text, "DESIGNDB.CFG");
    EXPECT_TRUE(ers210.ok()) << ::testing::PrintToString(ErrorLines(ers210));
    ASSERT_EQ(ers210.entries.size(), 1u);
    EXPECT_EQ(ers210.entries[0].path, "/MS/OPEN-R/MW/DATA/P/ERS-210.TXT");
    EXPECT_EQ(ers210.entries[0].line, 6);

    auto ers7 = ParseDesignDb(text, "DESIGNDB.CFG", "ERS-7");
    ASSERT_EQ(ers7.entries.size(), 1u);
    EXPECT_EQ(ers7.entries[0].path, "/MS/OPEN-R/MW/DATA/P/ERS-7.TXT");
    EXPECT_EQ(ers7.entries[0].line, 12);
}

TEST(DesignDbTest, WrongTokenCountIsAnError) {
    ExpectOneError(ParseDesignDb("FOUND_SOUND\n", "DESIGNDB.CFG"), 1,
                   "expected 'KEYWORD /MS/PATH', found 1 item");
    ExpectOneError(ParseDesignDb("\nK /MS/A.WAV /MS/B.WAV\n", "DESIGNDB.CFG"), 2, "found 3 items");
}

TEST(DesignDbTest, PathOutsideMsIsAnError) {
    ExpectOneError(ParseDesignDb("FOUND_SOUND OPEN-R/MW/DATA/P/FOUND.WAV\n", "DESIGNDB.CFG"), 1,
                   "design data path 'OPEN-R/MW/DATA/P/FOUND.WAV' for 'FOUND_SOUND' must start "
                   "with /MS/");
}

TEST(DesignDbTest, DuplicateKeywordIsAnError) {
    auto parsed = ParseDesignDb(
        "FOUND_SOUND /MS/OPEN-R/MW/DATA/P/FOUND.WAV\n"
        "LOST_SOUND /MS/OPEN-R/MW/DATA/P/LOST.WAV\n"
        "FOUND_SOUND /MS/OPEN-R/MW/DATA/P/OTHER.WAV\n",
        "DESIGNDB.CFG");
    ExpectOneError(parsed, 3, "design keyword 'FOUND_SOUND' is defined twice (lines 1 and 3)");
    ASSERT_EQ(parsed.entries.size(), 2u);
    EXPECT_EQ(parsed.entries[0].path, "/MS/OPEN-R/MW/DATA/P/FOUND.WAV");  // The first one wins.
}

TEST(DesignDbTest, SameKeywordInTwoSectionsIsFine) {
    const char* text =
        "[ERS-210]\nMONET_MOTION /MS/OPEN-R/MW/DATA/P/ERS-200/MOTION.ODA\n"
        "[ERS-220]\nMONET_MOTION /MS/OPEN-R/MW/DATA/P/ERS-200/MOTION.ODA\n";
    EXPECT_TRUE(ParseDesignDb(text, "DESIGNDB.CFG").ok());
    EXPECT_TRUE(ParseDesignDb(text, "DESIGNDB.CFG", "ERS-220").ok());
}

// ---- ClosestName ----

TEST(ClosestNameTest, FindsAMistypedName) {
    std::vector<std::string> services = {"OVirtualRobotComm.Effector.OCommandVectorData.O",
                                         "OVirtualRobotComm.Sensor.OSensorFrameVectorData.S",
                                         "OVirtualRobotAudioComm.Speaker.OSoundVectorData.O"};
    EXPECT_EQ(ClosestName("OVirtualRobotComm.Efector.OCommandVectorData.O", services), services[0]);
    EXPECT_EQ(ClosestName("OVirtualRobotAudioComm.Speeker.OSoundVectorData.O", services),
              services[2]);
}

TEST(ClosestNameTest, IgnoresCase) {
    EXPECT_EQ(ClosestName("blinkingled", {"MovingEar", "BlinkingLED"}), "BlinkingLED");
    EXPECT_EQ(ClosestName("FOUND_SOUND", {"found_sound"}), "found_sound");
}

TEST(ClosestNameTest, PicksTheNearestAndTheFirstOnATie) {
    EXPECT_EQ(ClosestName("MoveHead", {"MovingLegs", "MovingHead", "MoveHeat"}), "MoveHeat");
    EXPECT_EQ(ClosestName("abcd", {"abcx", "abcy"}), "abcx");
}

TEST(ClosestNameTest, ReturnsEmptyWhenNothingIsClose) {
    EXPECT_EQ(ClosestName("BlinkingLED", {}), "");
    EXPECT_EQ(ClosestName("BlinkingLED", {"OVirtualRobotComm", "PowerMonitor"}), "");
    // Short names allow 3 edits, but not 4.
    EXPECT_EQ(ClosestName("abcd", {"wxyz"}), "");
    EXPECT_EQ(ClosestName("abcd", {"axyz"}), "axyz");
}

TEST(ClosestNameTest, AllowsAThirdOfALongName) {
    const std::string wanted(30, 'a');  // Limit: max(3, 30 / 3) = 10 edits.
    EXPECT_EQ(ClosestName(wanted, {std::string(20, 'a')}), std::string(20, 'a'));
    EXPECT_EQ(ClosestName(wanted, {std::string(19, 'a')}), "");
}

// ---- ReadTextFile ----

TEST(ReadTextFileTest, ReadsBytesAndReportsAMissingFile) {
    namespace fs = std::filesystem;
    fs::path file = fs::path(::testing::TempDir()) /
                    ("aperios_config_test_" + std::to_string(::getpid()) + ".CFG");
    {
        std::ofstream out(file, std::ios::binary);
        out << "/MS/A.BIN\r\n";
    }
    auto text = ReadTextFile(file);
    ASSERT_TRUE(text.has_value());
    EXPECT_EQ(*text, "/MS/A.BIN\r\n");
    fs::remove(file);
    EXPECT_FALSE(ReadTextFile(file).has_value());
}

}  // namespace
}  // namespace aperios
