// Bad input and crashing objects: every mistake in a tree is reported with
// its file and line before any object starts (an object file cut short, a
// gzip bomb, a symbolic link loop, design data that is a folder, a FIFO or
// a device, the same object twice), and an object that crashes, calls exit()
// or never returns from an entry (the watchdog; SIGTERM) is named, with the
// entry it was in and a backtrace, under its own exit code. Nothing reaches an
// object after its DoStop.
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

// The object file as the loader sees it: inflated when the tree holds it gzipped.
std::string Inflated(const std::filesystem::path& file, const std::filesystem::path& scratch) {
    RunCommand("sh -c \"gzip -dc '" + file.string() + "' 2>/dev/null || cat '" + file.string() +
                   "'\"",
               scratch);
    return Slurp(scratch / "stdout.txt");
}

TEST_F(FaultsTest, AnUncompressedObjectCutShortIsRefused) {
    const std::filesystem::path bin = ms / "OPEN-R/MW/OBJS/COUNTER.BIN";
    const std::string whole = Inflated(bin, scratch);
    ASSERT_GT(whole.size(), 20000u);
    // Cut inside its segments (a SIGBUS in dlopen once) and past them (it once loaded).
    for (size_t cut : {1000u, 5000u, 16000u, 20000u}) {
        SCOPED_TRACE(cut);
        WriteFile(bin, whole.substr(0, cut));
        RunResult r = Boot();
        EXPECT_EQ(r.exit_code, EXIT_BAD_INPUT) << r.err;
        EXPECT_NE(r.err.find("OBJECT.CFG:2: error: /MS/OPEN-R/MW/OBJS/COUNTER.BIN: "), std::string::npos)
            << r.err;
        EXPECT_NE(r.err.find("truncated: " + std::to_string(cut) + " bytes"), std::string::npos)
            << r.err;
        ExpectNothingStarted(r);
    }
}

TEST_F(FaultsTest, AGzipBombIsRefused) {
    // 80 MiB of zeros in about 80 KiB: past what any object inflates to.
    RunCommand("sh -c \"head -c 83886080 /dev/zero | gzip -1 > '" +
                   (ms / "OPEN-R/MW/OBJS/COUNTER.BIN").string() + "'\"",
               scratch);
    RunResult r = Boot();
    EXPECT_EQ(r.exit_code, EXIT_BAD_INPUT) << r.err;
    EXPECT_NE(r.err.find("COUNTER.BIN: inflates to more than 64 MiB"), std::string::npos) << r.err;
    ExpectNothingStarted(r);
}

TEST_F(FaultsTest, ASymbolicLinkLoopIsNoObjectFile) {
    std::filesystem::create_symlink("LOOP2.BIN", ms / "OPEN-R/MW/OBJS/LOOP1.BIN");
    std::filesystem::create_symlink("LOOP1.BIN", ms / "OPEN-R/MW/OBJS/LOOP2.BIN");
    Conf("OBJECT.CFG", "/MS/OPEN-R/MW/OBJS/PINGER.BIN\n/MS/OPEN-R/MW/OBJS/LOOP1.BIN\n");
    RunResult r = Boot();
    EXPECT_EQ(r.exit_code, EXIT_BAD_INPUT) << r.err;
    EXPECT_NE(r.err.find("OBJECT.CFG:2: error: object file /MS/OPEN-R/MW/OBJS/LOOP1.BIN not found"),
              std::string::npos)
        << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_F(FaultsTest, DesignDataThatIsNoRegularFileIsRefused) {
    std::filesystem::create_directories(ms / "OPEN-R/MW/DATA/P/FOLDER");
    std::filesystem::create_symlink("/dev/zero", ms / "OPEN-R/MW/DATA/P/ZERO");
    RunCommand("mkfifo '" + (ms / "OPEN-R/MW/DATA/P/FIFO").string() + "'", scratch);
    Conf("DESIGNDB.CFG",
         "A /MS/OPEN-R/MW/DATA/P/FOLDER\nB /MS/OPEN-R/MW/DATA/P/ZERO\nC /MS/OPEN-R/MW/DATA/P/FIFO\n");
    RunResult r = Boot();
    EXPECT_EQ(r.exit_code, EXIT_BAD_INPUT) << r.err;
    for (const char* line : {"DESIGNDB.CFG:1: error: /MS/OPEN-R/MW/DATA/P/FOLDER is not a regular file",
                             "DESIGNDB.CFG:2: error: /MS/OPEN-R/MW/DATA/P/ZERO is not a regular file",
                             "DESIGNDB.CFG:3: error: /MS/OPEN-R/MW/DATA/P/FIFO is not a regular file"}) {
        EXPECT_NE(r.err.find(line), std::string::npos) << r.err;
    }
    EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_F(FaultsTest, TheSameObjectUnderASecondFileNameIsRefused) {
    std::filesystem::copy_file(ms / "OPEN-R/MW/OBJS/PINGER.BIN", ms / "OPEN-R/MW/OBJS/AGAIN.BIN");
    Conf("OBJECT.CFG", "/MS/OPEN-R/MW/OBJS/PINGER.BIN\n/MS/OPEN-R/MW/OBJS/AGAIN.BIN\n");
    RunResult r = Boot();
    EXPECT_EQ(r.exit_code, EXIT_BAD_INPUT) << r.err;
    EXPECT_NE(r.err.find("OBJECT.CFG:2: error: /MS/OPEN-R/MW/OBJS/AGAIN.BIN: is object "),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("again, already loaded from /MS/OPEN-R/MW/OBJS/PINGER.BIN"),
              std::string::npos)
        << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_F(FaultsTest, NothingReachesAnObjectAfterItsDoStop) {
    // Stopped before the first round is over: the pings already sent are not delivered.
    RunResult r = RunRobot(ms, "--duration 0.0001", scratch);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    // Counter's DoStop says "Counter: N pings"; its Notify "Counter: ... (N data) at T s".
    size_t stop = std::string::npos;
    for (size_t at = r.out.find("Counter: "); at != std::string::npos;
         at = r.out.find("Counter: ", at + 1)) {
        const std::string line = r.out.substr(at, r.out.find('\n', at) - at);
        if (line.size() > 6 && line.compare(line.size() - 6, 6, " pings") == 0) {
            stop = at;
            break;
        }
    }
    ASSERT_NE(stop, std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("data) at", stop), std::string::npos) << r.out;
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

TEST_F(FaultsTest, OptionValuesOutsideTheirRangeAreUsageErrors) {
    struct Case {
        const char* args;
        const char* said;
    };
    const Case CASES[] = {
        {"--duration 1e13", "--duration: not a number of seconds from 0 to 1e9: 1e13"},
        {"--ball-at 0,nan,0", "--ball-at: not T,X,Y (s from 0 to 86400, mm within 100000 of the "
                              "centre): 0,nan,0"},
        {"--watchdog -1", "--watchdog: not a number of seconds from 0 (off) to 1e6: -1"},
    };
    for (const Case& c : CASES) {
        SCOPED_TRACE(c.args);
        RunResult r = RunRobot(ms, c.args, scratch);
        EXPECT_EQ(r.exit_code, 1) << r.err;
        EXPECT_NE(r.err.find(c.said), std::string::npos) << r.err;
        EXPECT_TRUE(r.out.empty()) << r.out;
    }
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
                       std::string("uncaught exception std::runtime_error: thrown on purpose")),
        // exit(2) in an object would read as the runner's "bad input".
        std::make_pair(std::string("exit2"), std::string("the object called exit(2)")),
        // The robot's FPU takes this as a CPU exception (aperios/fpu.h).
        std::make_pair(std::string("fpu-denormal"),
                       std::string("Floating point exception (denormalized operand)")),
        std::make_pair(std::string("fpu-nan-use"),
                       std::string("Floating point exception (not-a-number operand)")),
        std::make_pair(std::string("fpu-convert"),
                       std::string("Floating point exception (conversion out of range): 1e+10 "
                                   "to 'int' at "))));

// Overflow and division by zero give infinity on the robot too: no trap.
TEST(FpuTraps, OverflowAndDivisionByZeroDoNotTrap) {
    auto scratch = ScratchDir("fpu-inf");
    auto ms =
        CopyTree(std::filesystem::path(AIBO_BINARY_DIR) / "tests/integration/Crasher/MS", scratch);
    WriteFile(ms / "OPEN-R/MW/DATA/P/MODE.TXT", "fpu-inf\n");
    RunResult r = RunRobot(ms, "--duration 0.5", scratch);
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("Crasher: overflow gives inf"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("Crasher: 1/0 gives inf"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("Crasher: survived"), std::string::npos) << r.out;
    EXPECT_FALSE(std::filesystem::exists(ms / "OPEN-R/EMON.LOG"));
    std::filesystem::remove_all(scratch);
}

// Making a NaN and comparing it, and conversions that C leaves undefined but the robot's FPU
// converts, go on as on the robot (aperios/fpu.h), with the robot's results.
TEST(FpuTraps, MakingANanAndConvertingWithinTheRobotsRangeGoOn) {
    const std::pair<const char*, const char*> cases[] = {
        {"fpu-nan", "Crasher: 0/0 is not a number"},
        {"fpu-convert-ok", "Crasher: converted 4294967291 -25536 10000000000"}};
    for (const auto& [mode, said] : cases) {
        auto scratch = ScratchDir(mode);
        auto ms = CopyTree(std::filesystem::path(AIBO_BINARY_DIR) / "tests/integration/Crasher/MS",
                           scratch);
        WriteFile(ms / "OPEN-R/MW/DATA/P/MODE.TXT", std::string(mode) + "\n");
        RunResult r = RunRobot(ms, "--duration 0.5", scratch);
        EXPECT_EQ(r.exit_code, 0) << mode << r.out << r.err;
        EXPECT_NE(r.out.find(said), std::string::npos) << mode << r.out;
        EXPECT_NE(r.out.find("Crasher: survived"), std::string::npos) << mode << r.out;
        std::filesystem::remove_all(scratch);
    }
}

// The hex number after key in text, empty when there is none.
std::string HexAfter(const std::string& text, const std::string& key) {
    size_t at = text.find(key);
    if (at == std::string::npos) return "";
    at += key.size();
    if (text.compare(at, 2, "0x") != 0) return "";
    size_t end = text.find_first_not_of("0123456789abcdefABCDEF", at + 2);
    return text.substr(at + 2, end - at - 2);
}

class EmonLogTest : public ::testing::Test {
protected:
    void SetUp() override { scratch = ScratchDir("emon"); }
    void TearDown() override { std::filesystem::remove_all(scratch); }

    // Runs the Crasher in mode; returns EMON.LOG's text ("" when there is none).
    std::string Crash(const std::string& mode) {
        ms = CopyTree(std::filesystem::path(AIBO_BINARY_DIR) / "tests/integration/Crasher/MS",
                      scratch);
        WriteFile(ms / "OPEN-R/MW/DATA/P/MODE.TXT", mode + "\n");
        run = RunRobot(ms, "--duration 1", scratch);
        EXPECT_EQ(run.exit_code, EXIT_OBJECT_CRASHED) << run.out << run.err;
        if (!std::filesystem::exists(ms / "OPEN-R/EMON.LOG")) return "";
        return Slurp(ms / "OPEN-R/EMON.LOG");
    }

    // As Sony's emonLogParser finds the object: the "[object info] context" and the line of
    // "[object list]" that starts with a name and that context ID.
    void ExpectObject(const std::string& log, const std::string& name) {
        const std::string context = HexAfter(log, "\n context: ");
        ASSERT_FALSE(context.empty()) << log;
        const size_t list = log.find("[object list]");
        ASSERT_NE(list, std::string::npos) << log;
        size_t line = log.find("\n" + name + " ", list);
        ASSERT_NE(line, std::string::npos) << log;
        size_t end = log.find('\n', line + 1);
        std::string row = log.substr(line + 1, end - line - 1);
        EXPECT_NE(row.find(" 0x" + context + " 0x"), std::string::npos) << row;
        EXPECT_NE(row.find("mCOOP"), std::string::npos) << row;
    }

    std::filesystem::path scratch, ms;
    RunResult run;
};

TEST_F(EmonLogTest, ASegfaultLeavesTheExceptionMonitorsLog) {
    const std::string log = Crash("segv");
    ASSERT_FALSE(log.empty()) << run.err;
    EXPECT_NE(run.err.find("exception monitor log written to /MS/OPEN-R/EMON.LOG"),
              std::string::npos)
        << run.err;
    EXPECT_EQ(log.rfind("mCOOP exception\n[exception info]\n", 0), 0u) << log;
    // The object wrote through a null pointer: a TLB store miss at 0, Cause = 3 << 2.
    EXPECT_NE(log.find("exception code:   3 TLB exception (store)"), std::string::npos) << log;
    EXPECT_NE(log.find("cause:$13: 0x0000000c"), std::string::npos) << log;
    EXPECT_EQ(HexAfter(log, "badvaddr: $8: "), "00000000") << log;
    EXPECT_FALSE(HexAfter(log, "epc:$14: ").empty()) << log;
    for (const char* section : {"[system control co-processor registers]",
                                "[floating-point control registers]", "[object list]",
                                "[stack info]", "[stack dump]"}) {
        EXPECT_NE(log.find(section), std::string::npos) << section << "\n" << log;
    }
    ExpectObject(log, "crasher");
    // The context is the object's OID, as the report on stderr gives it.
    EXPECT_EQ(HexAfter(log, "\n context: "), "80000040") << log;
    EXPECT_NE(log.find(" $31:fp_csr: 0x01000000 (bit[17-0]: ----------------RN)"),
              std::string::npos)
        << log;
}

// Each of the robot's three floating-point traps (Sony's Crash provokes the same three).
TEST_F(EmonLogTest, AFloatingPointTrapNamesItsKind) {
    const std::pair<const char*, const char*> cases[] = {
        {"fpu-denormal", "denormalized operand"},
        {"fpu-nan-use", "not-a-number operand"},
        {"fpu-convert", "conversion out of range"}};
    for (const auto& [mode, kind] : cases) {
        const std::string log = Crash(mode);
        ASSERT_FALSE(log.empty()) << mode << run.err;
        EXPECT_NE(log.find(std::string("exception code:  15 Floating-point exception (") + kind +
                           ")"),
                  std::string::npos)
            << log;
        EXPECT_NE(log.find("cause:$13: 0x0000003c"), std::string::npos) << log;
        // The robot's FPU reports the unimplemented operation (cause E) with FS set.
        EXPECT_NE(log.find(" $31:fp_csr: 0x01020000 (bit[17-0]: E---------------RN)"),
                  std::string::npos)
            << log;
        ExpectObject(log, "crasher");
        std::filesystem::remove_all(ms);
    }
}

// abort() is no CPU exception: the report on stderr, and no EMON.LOG.
TEST_F(EmonLogTest, AnAbortWritesNone) {
    EXPECT_EQ(Crash("abort"), "");
    EXPECT_NE(run.err.find("crashed in entry Boom: Aborted"), std::string::npos) << run.err;
}

TEST(Watchdog, AnEntryThatNeverReturnsIsReportedAsTheObjectsCrash) {
    auto scratch = ScratchDir("watchdog");
    auto ms =
        CopyTree(std::filesystem::path(AIBO_BINARY_DIR) / "tests/integration/Crasher/MS", scratch);
    WriteFile(ms / "OPEN-R/MW/DATA/P/MODE.TXT", "spin\n");
    RunResult r = RunRobot(ms, "--duration 1 --watchdog 1", scratch);
    EXPECT_EQ(r.exit_code, EXIT_OBJECT_CRASHED) << r.out << r.err;
    EXPECT_NE(r.err.find("object crasher (/MS/OPEN-R/MW/OBJS/CRASHER.BIN, oid 80000040) crashed in "
                         "entry Boom: no return within 1 s of wall time (the watchdog"),
              std::string::npos)
        << r.err;
    const size_t backtrace = r.err.find("backtrace:");
    ASSERT_NE(backtrace, std::string::npos) << r.err;
    EXPECT_NE(r.err.find("Boom", backtrace), std::string::npos) << r.err;
    std::filesystem::remove_all(scratch);
}

TEST(Watchdog, SigtermEndsARunWhateverAHandlerDoes) {
    auto scratch = ScratchDir("sigterm");
    auto ms =
        CopyTree(std::filesystem::path(AIBO_BINARY_DIR) / "tests/integration/Crasher/MS", scratch);
    WriteFile(ms / "OPEN-R/MW/DATA/P/MODE.TXT", "spin\n");
    // The watchdog's own limit off: only the signal can end the spinning handler. Without the
    // grace period the run would go on until RunCommand's timeout (exit 124).
    const std::string out = (scratch / "robot.out").string();
    RunResult r = RunCommand(
        "sh -c \"'" + std::string(AIBO_BIN_DIR) + "/aibo-robot' '" + ms.string() +
            "' --watchdog 0 > '" + out + "' & pid=\\$!; until grep -q 'will spin' '" + out +
            "'; do sleep 0.05; done; kill -TERM \\$pid; wait \\$pid\"",
        scratch, 60);
    EXPECT_EQ(r.exit_code, EXIT_OBJECT_CRASHED) << r.err;
    EXPECT_NE(r.err.find("crashed in entry Boom: interrupted (SIGINT or SIGTERM), and no return "
                         "within 1 s of it"),
              std::string::npos)
        << r.err;
    std::filesystem::remove_all(scratch);
}

TEST(HandWrittenStub, AnEntryOutsideTheObjectIsRefused) {
    auto scratch = ScratchDir("badentry");
    RunResult r = RunRobot(std::filesystem::path(AIBO_BINARY_DIR) / "tests/integration/BadEntry/MS",
                           "--duration 0.2", scratch);
    EXPECT_EQ(r.exit_code, EXIT_BAD_INPUT) << r.err;
    EXPECT_NE(r.err.find("OBJECT.CFG:1: error: /MS/OPEN-R/MW/OBJS/BADENTRY.BIN: ObjectEntryTable "
                         "entry 4 (selector 4) points at 0x1234, outside the object"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(r.out.find("HandStub: started"), std::string::npos) << r.out;
    std::filesystem::remove_all(scratch);
}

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
