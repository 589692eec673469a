// Bad input and crashing objects: every mistake in a tree is reported with
// its file and line before any object starts, and an object that crashes is
// named, with the entry it was in and a backtrace, under its own exit code.
#include <gtest/gtest.h>

#include "robot_run.h"

namespace aibo_test {
namespace {

const int EXIT_BAD_INPUT = 2;
const int EXIT_OBJECT_CRASHED = 3;

class FaultsTest : public ::testing::Test {
protected:
    void SetUp() override {
        scratch = ScratchDir("faults");
        ms = CopyTree(BuiltTree("PingPong"), scratch);
    }
    void TearDown() override { std::filesystem::remove_all(scratch); }

    void Conf(const std::string& name, const std::string& text) {
        WriteFile(ms / "OPEN-R/MW/CONF" / name, text);
    }
    RunResult Boot() { return RunRobot(ms, "--duration 0.5", scratch); }

    // Nothing an object prints in DoStart or later may appear.
    void ExpectNothingStarted(const RunResult& r) {
        EXPECT_EQ(r.out.find("Pinger: round"), std::string::npos) << r.out;
        EXPECT_NE(r.err.find("no object was started"), std::string::npos) << r.err;
    }

    std::filesystem::path scratch, ms;
};

TEST_F(FaultsTest, MissingObjectFile) {
    Conf("OBJECT.CFG", "/MS/OPEN-R/MW/OBJS/PINGER.BIN\n/MS/OPEN-R/MW/OBJS/NOSUCH.BIN\n");
    RunResult r = Boot();
    EXPECT_EQ(r.exit_code, EXIT_BAD_INPUT);
    EXPECT_NE(
        r.err.find("OBJECT.CFG:2: error: object file /MS/OPEN-R/MW/OBJS/NOSUCH.BIN not found"),
        std::string::npos)
        << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_F(FaultsTest, DuplicateObject) {
    Conf("OBJECT.CFG",
         "/MS/OPEN-R/MW/OBJS/PINGER.BIN\n/MS/OPEN-R/MW/OBJS/COUNTER.BIN\n/ms/open-r/mw/objs/"
         "pinger.bin\n");
    RunResult r = Boot();
    EXPECT_EQ(r.exit_code, EXIT_BAD_INPUT);
    EXPECT_NE(r.err.find("OBJECT.CFG:3: error:"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
}

TEST_F(FaultsTest, MalformedObjectLine) {
    Conf("OBJECT.CFG", "/MS/OPEN-R/MW/OBJS/PINGER.BIN extra\n");
    RunResult r = Boot();
    EXPECT_EQ(r.exit_code, EXIT_BAD_INPUT);
    EXPECT_NE(r.err.find("OBJECT.CFG:1: error:"), std::string::npos) << r.err;
}

TEST_F(FaultsTest, CorruptObjectFile) {
    WriteFile(ms / "OPEN-R/MW/OBJS/COUNTER.BIN", std::string("\x1f\x8b\x08\x00garbage", 11));
    RunResult r = Boot();
    EXPECT_EQ(r.exit_code, EXIT_BAD_INPUT);
    EXPECT_NE(r.err.find(
                  "OBJECT.CFG:2: error: /MS/OPEN-R/MW/OBJS/COUNTER.BIN: corrupt or truncated gzip"),
              std::string::npos)
        << r.err;
}

TEST_F(FaultsTest, MistypedServiceGetsASuggestion) {
    Conf("CONNECT.CFG",
         "Pinger.Ball.PingData.S Counter.Ball.PingData.O\n"
         "Pinger.Ball.PingData.S Chekcer.Ball.PingData.O\n");
    RunResult r = Boot();
    EXPECT_EQ(r.exit_code, EXIT_BAD_INPUT);
    EXPECT_NE(
        r.err.find("CONNECT.CFG:2: error: no object registers service Chekcer.Ball.PingData.O "
                   "(did you mean Checker.Ball.PingData.O?)"),
        std::string::npos)
        << r.err;
    ExpectNothingStarted(r);
}

TEST_F(FaultsTest, UnknownService) {
    Conf("CONNECT.CFG", "Pinger.Ball.PingData.S Nobody.Listens.PingData.O\n");
    RunResult r = Boot();
    EXPECT_EQ(r.exit_code, EXIT_BAD_INPUT);
    EXPECT_NE(
        r.err.find("CONNECT.CFG:1: error: no object registers service Nobody.Listens.PingData.O"),
        std::string::npos)
        << r.err;
    ExpectNothingStarted(r);
}

TEST_F(FaultsTest, ATcpGatewayServiceNotInTheGatewayFilesSaysWhereTheyAre) {
    Conf("CONNECT.CFG", "Pinger.Ball.PingData.S TCPGateway.Ball.PingData.O\n");
    RunResult r = Boot();
    EXPECT_EQ(r.exit_code, EXIT_BAD_INPUT);
    EXPECT_NE(r.err.find("(TCPGateway's services are the lines of MS/OPEN-R/MW/CONF/ROBOTGW.CFG "
                         "or HOSTGW.CFG)"),
              std::string::npos)
        << r.err;
}

TEST_F(FaultsTest, SystemObjectsNotYetEmulatedAreNamedAsSuch) {
    Conf("CONNECT.CFG", "Pinger.Ball.PingData.S OVirtualRobotComm.Nothing.PingData.O\n");
    RunResult r = Boot();
    EXPECT_EQ(r.exit_code, EXIT_BAD_INPUT);
    EXPECT_NE(
        r.err.find("(a service of Sony's system object OVirtualRobotComm, not emulated yet)"),
        std::string::npos)
        << r.err;
}

TEST_F(FaultsTest, DataNameMismatch) {
    Conf("CONNECT.CFG", "Pinger.Ball.PingData.S Counter.Ball.PongData.O\n");
    RunResult r = Boot();
    EXPECT_EQ(r.exit_code, EXIT_BAD_INPUT);
    EXPECT_NE(r.err.find("CONNECT.CFG:1: error:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("mismatch"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
}

TEST_F(FaultsTest, MalformedConnectLine) {
    Conf("CONNECT.CFG", "# comment\nPinger.Ball.PingData.S\n");
    RunResult r = Boot();
    EXPECT_EQ(r.exit_code, EXIT_BAD_INPUT);
    EXPECT_NE(r.err.find("CONNECT.CFG:2: error:"), std::string::npos) << r.err;
}

TEST_F(FaultsTest, NotATree) {
    RunResult r = RunRobot(scratch / "nothing", "--duration 0.1", scratch);
    EXPECT_EQ(r.exit_code, EXIT_BAD_INPUT);
    EXPECT_NE(r.err.find("OBJECT.CFG: error: not found"), std::string::npos) << r.err;
}

class CrashTest : public ::testing::TestWithParam<std::pair<std::string, std::string>> {
protected:
    void SetUp() override { scratch = ScratchDir("crash"); }
    void TearDown() override { std::filesystem::remove_all(scratch); }
    std::filesystem::path scratch;
};

TEST_P(CrashTest, TheRunnerNamesTheObjectAndTheEntry) {
    auto ms =
        CopyTree(std::filesystem::path(AIBO_BINARY_DIR) / "tests/integration/Crasher/MS", scratch);
    WriteFile(ms / "OPEN-R/MW/DATA/P/MODE.TXT", GetParam().first + "\n");
    RunResult r = RunRobot(ms, "--duration 1", scratch);
    EXPECT_EQ(r.exit_code, EXIT_OBJECT_CRASHED) << r.out << r.err;
    EXPECT_NE(r.out.find("Crasher: will " + GetParam().first), std::string::npos) << r.out;
    EXPECT_NE(r.err.find("object crasher (/MS/OPEN-R/MW/OBJS/CRASHER.BIN, oid 80000040) crashed in "
                         "entry Boom: " +
                         GetParam().second),
              std::string::npos)
        << r.err;
    size_t backtrace = r.err.find("backtrace:");
    ASSERT_NE(backtrace, std::string::npos) << r.err;
    // The object's own entry is in the backtrace, named by its file on the stick.
    EXPECT_NE(r.err.find("Boom", backtrace), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("(/MS/OPEN-R/MW/OBJS/CRASHER.BIN)", backtrace), std::string::npos)
        << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Modes, CrashTest,
    ::testing::Values(
        std::make_pair(std::string("segv"), std::string("Segmentation fault at address")),
        std::make_pair(std::string("abort"), std::string("Aborted")),
        std::make_pair(std::string("throw"),
                       std::string("uncaught exception std::runtime_error: thrown on purpose"))));

TEST(HandWrittenStub, BootsThroughItsOwnEntryTable) {
    auto scratch = ScratchDir("handstub");
    RunResult r = RunRobot(std::filesystem::path(AIBO_BINARY_DIR) / "tests/integration/HandStub/MS",
                           "--duration 0.2", scratch);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("HandStub: started through a hand-written entry table"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("[oid:80000040,prio:1] HandStub: stopped"), std::string::npos) << r.out;
    std::filesystem::remove_all(scratch);
}

}  // namespace
}  // namespace aibo_test
