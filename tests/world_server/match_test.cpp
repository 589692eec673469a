// Tests the match launcher (world/match.h, aibo-match): match files parse
// into worlds and robots, and each mistake is an error naming file:line; the
// world's summary file parses and round-trips; and aibo-match, run with fake
// world and robot scripts, starts every process with the contract's
// arguments, goes on when a robot crashes, shows progress and prints the
// summary, and says so when the world never listens. A start inside a wall or off the
// field is refused on its line; progress lines reach a pipe while the match runs; a world
// that ignores SIGTERM is killed after the grace period, and the launcher says so.
#include <gtest/gtest.h>

#include <algorithm>

#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>

#include "integration/robot_run.h"
#include "world/match.h"

namespace {

namespace fs = std::filesystem;
using aibo_test::RunCommand;
using aibo_test::ScratchDir;
using aibo_test::Slurp;
using aibo_test::WriteFile;

const char* const GOOD =
    "# 2 v 2 of the sample team\n"
    "world seed=42 realtime=no duration=20 port=0\n"
    "robot name=red1 team=red ms=build/sample_robots/Chaser/MS start=-1000,0,0\n"
    "\n"
    "robot name=blue2 team=blue ms=ms/Goalie start=1900,-5.5,180  # the keeper\n";

TEST(MatchFileTest, AGoodFileGivesTheWorldAndEveryRobot) {
    world::MatchParse p = world::ParseMatch(GOOD, "two.match");
    ASSERT_TRUE(p.spec) << p.error;
    EXPECT_EQ(p.spec->world.seed, 42u);
    EXPECT_FALSE(p.spec->world.realtime);
    EXPECT_EQ(p.spec->world.duration_s, 20.0);
    EXPECT_EQ(p.spec->world.port, 0);
    EXPECT_EQ(p.spec->world.line, 2);
    ASSERT_EQ(p.spec->robots.size(), 2u);
    const world::MatchRobot& b = p.spec->robots[1];
    EXPECT_EQ(b.name, "blue2");
    EXPECT_EQ(b.team, "blue");
    EXPECT_EQ(b.ms, "ms/Goalie");
    EXPECT_EQ(b.x_mm, 1900.0);
    EXPECT_EQ(b.y_mm, -5.5);
    EXPECT_EQ(b.heading_deg, 180.0);
    EXPECT_EQ(b.line, 5);
}

TEST(MatchFileTest, EveryRobotHasItsOwnAddressAndPortsUnlessTheFileSays) {
    world::MatchParse p = world::ParseMatch(
        "robot name=a team=red ms=MS start=-1000,0,0\n"
        "robot name=b team=red ms=MS start=-1500,0,0\n"
        "robot name=c team=blue ms=MS start=1000,0,180 ip=10.0.1.50 net_port_offset=5000\n",
        "m.match");
    ASSERT_TRUE(p.spec) << p.error;
    EXPECT_EQ(p.spec->robots[0].ip, "10.0.1.101");
    EXPECT_EQ(p.spec->robots[0].net_port_offset, 1000);
    EXPECT_EQ(p.spec->robots[1].ip, "10.0.1.102");
    EXPECT_EQ(p.spec->robots[1].net_port_offset, 1100);
    EXPECT_EQ(p.spec->robots[2].ip, "10.0.1.50");
    EXPECT_EQ(p.spec->robots[2].net_port_offset, 5000);
    world::MatchParse bad =
        world::ParseMatch("robot name=a team=red ms=MS start=0,0,0 ip=10.0.1.300\n", "m.match");
    EXPECT_EQ(bad.error.rfind("m.match:1:", 0), 0u) << bad.error;
    EXPECT_NE(bad.error.find("ip must be an IPv4 address"), std::string::npos) << bad.error;
}

TEST(MatchFileTest, WithoutAWorldLineTheDefaultsHold) {
    world::MatchParse p =
        world::ParseMatch("robot name=a team=red ms=x start=0,0,0\n", "one.match");
    ASSERT_TRUE(p.spec) << p.error;
    EXPECT_EQ(p.spec->world.duration_s, 20.0);
    EXPECT_EQ(p.spec->world.seed, 0u);
    EXPECT_TRUE(p.spec->world.record.empty());
    EXPECT_EQ(p.spec->world.quantum, 1u);
}

// quantum= on the world line goes to the world as --quantum; 1, the exact lock-step, is
// left out of the world's command line.
TEST(MatchFileTest, TheQuantumGoesToTheWorld) {
    world::MatchParse p =
        world::ParseMatch("world quantum=8\nrobot name=a team=red ms=x start=0,0,0\n", "q.match");
    ASSERT_TRUE(p.spec) << p.error;
    EXPECT_EQ(p.spec->world.quantum, 8u);
    std::vector<std::string> args = world::WorldArguments(*p.spec, "s.txt");
    const auto at = std::find(args.begin(), args.end(), "--quantum");
    ASSERT_NE(at, args.end());
    EXPECT_EQ(*(at + 1), "8");
    p.spec->world.quantum = 1;
    args = world::WorldArguments(*p.spec, "s.txt");
    EXPECT_EQ(std::find(args.begin(), args.end(), "--quantum"), args.end());
}

TEST(MatchFileTest, EachMistakeNamesFileAndLine) {
    const std::string ROBOT = "robot name=a team=red ms=x start=0,0,0\n";
    struct Case {
        std::string text;
        std::string error;
    };
    const Case CASES[] = {
        {"world seed=1 durtion=5\n" + ROBOT,
         "bad.match:1: world: unknown key 'durtion' (did you mean 'duration'?)"},
        {"world realtime=maybe\n" + ROBOT, "bad.match:1: world: realtime must be yes or no"},
        {"world port=70000\n" + ROBOT, "bad.match:1: world: port must be a number from 0 to"},
        {"world duration=-3\n" + ROBOT, "bad.match:1: world: duration must be seconds above 0"},
        {"world seed=-1\n" + ROBOT, "bad.match:1: world: seed must be a whole number"},
        {"world quantum=0\n" + ROBOT,
         "bad.match:1: world: quantum must be a number of ticks from 1 to 125, got '0'"},
        {"world quantum=126\n" + ROBOT, "bad.match:1: world: quantum must be a number"},
        {"world realtime=yes quantum=4\n" + ROBOT,
         "bad.match:1: world: quantum is for lock-step (realtime=no)"},
        {"world\nworld\n" + ROBOT, "bad.match:2: a second world line (the first is line 1)"},
        {"# c\nrobot name=a team=green ms=x start=0,0,0\n",
         "bad.match:2: robot: team must be red or blue, got 'green'"},
        {"robot name=a team=red ms=x\n", "bad.match:1: robot a needs start="},
        {"robot name=a team=red ms=x start=1,2\n", "bad.match:1: robot: start must be X,Y,DEG"},
        {"robot name=a team=red ms=x start=99999,0,180\n",
         "bad.match:1: robot: start 99999,0,180 is refused: off the field"},
        {"robot name=a team=red ms=x start=0,1500,0\n",
         "bad.match:1: robot: start 0,1500,0 is refused: at 0, 1500 mm the body overlaps a wall"},
        {"robot name=a team=red ms=x start=0,nan,0\n", "bad.match:1: robot: start must be X,Y,DEG"},
        {ROBOT + ROBOT, "bad.match:2: robot name a is taken (line 1)"},
        {"robot name=a/b team=red ms=x start=0,0,0\n", "bad.match:1: robot: name must be"},
        {"robot name=a team=red ms=x start=0,0,0 colour=red\n",
         "bad.match:1: robot: unknown key 'colour'"},
        {"robot name=a team=red ms=x start=0,0,0 cpu=ers220\n",
         "bad.match:1: robot: cpu must be ers210, ers210a, host or fixed, got 'ers220'"},
        {"robto name=a\n", "bad.match:1: unknown record 'robto' (did you mean 'robot'?)"},
        {"world seed 4\n" + ROBOT, "bad.match:1: expected key=value, got 'seed'"},
        {"world seed=1\n", "bad.match:1: no robot lines"},
    };
    for (const Case& c : CASES) {
        world::MatchParse p = world::ParseMatch(c.text, "bad.match");
        EXPECT_FALSE(p.spec) << c.text;
        EXPECT_EQ(p.error.rfind(c.error, 0), 0u) << "got: " << p.error << "\nwanted: " << c.error;
    }
}

TEST(MatchFileTest, AMissingFileOrTreeIsNamed) {
    world::MatchParse p = world::LoadMatch("/nonexistent/x.match");
    EXPECT_EQ(p.error, "/nonexistent/x.match: cannot read the match file");
    p = world::ParseMatch(GOOD, "two.match");
    ASSERT_TRUE(p.spec);
    EXPECT_EQ(world::CheckMatchTrees(*p.spec).rfind("two.match:3: robot red1: no memory-stick tree"
                                                    " at build/sample_robots/Chaser/MS",
                                                    0),
              0u);
}

TEST(MatchSummaryTest, ParsesAndRoundTrips) {
    const std::string text =
        "# from the world\n"
        "ticks 2500\n"
        "score red 2 blue 1\n"
        "goal 4.5 red\n"
        "robot red1 touches 7 distance_mm 812.5\n"
        "robot blue2 touches 0 distance_mm 0\n"
        "weather sunny\n";
    world::SummaryParse p = world::ParseSummary(text, "summary.txt");
    ASSERT_TRUE(p.summary) << p.error;
    EXPECT_EQ(p.summary->ticks, 2500);
    EXPECT_DOUBLE_EQ(p.summary->virtual_s, 20.0);  // 2500 ticks of 8 ms
    EXPECT_EQ(p.summary->red, 2);
    EXPECT_EQ(p.summary->blue, 1);
    ASSERT_EQ(p.summary->goals.size(), 1u);
    EXPECT_EQ(p.summary->goals[0].team, "red");
    ASSERT_EQ(p.summary->robots.size(), 2u);
    EXPECT_EQ(p.summary->robots[0].touches, 7);
    EXPECT_EQ(p.summary->robots[0].distance_mm, 812.5);

    world::SummaryParse again =
        world::ParseSummary(world::WriteSummaryText(*p.summary), "again.txt");
    ASSERT_TRUE(again.summary) << again.error;
    EXPECT_EQ(again.summary->ticks, 2500);
    EXPECT_EQ(again.summary->red, 2);
    EXPECT_EQ(again.summary->robots[1].name, "blue2");
    EXPECT_EQ(again.summary->goals[0].time_s, 4.5);

    // A robot's CPU report, object by object, after its robot line.
    const std::string cpu_line =
        "cpu red1 slowEye handlers 37 cpu_percent 77.1 p50_us 60901 p90_us 64271 p99_us 73611 "
        "max_us 73611 skipped 37 underruns 0\n";
    p = world::ParseSummary(text + cpu_line, "summary.txt");
    ASSERT_TRUE(p.summary) << p.error;
    ASSERT_EQ(p.summary->robots[0].cpu.size(), 1u);
    EXPECT_EQ(p.summary->robots[0].cpu[0].object, "slowEye");
    EXPECT_EQ(p.summary->robots[0].cpu[0].p90_us, 64271);
    EXPECT_EQ(p.summary->robots[0].cpu[0].skipped, 37);
    EXPECT_DOUBLE_EQ(p.summary->robots[0].cpu[0].cpu_percent, 77.1);
    EXPECT_TRUE(p.summary->robots[1].cpu.empty());
    const std::string written = world::WriteSummaryText(*p.summary);
    EXPECT_NE(written.find(cpu_line), std::string::npos) << written;
    p = world::ParseSummary("cpu red1 slowEye handlers 37\n", "summary.txt");
    EXPECT_EQ(p.error.rfind("summary.txt:1: expected 'cpu NAME OBJECT handlers H", 0), 0u)
        << p.error;

    p = world::ParseSummary("ticks 3\nscore red two blue 1\n", "summary.txt");
    EXPECT_EQ(p.error, "summary.txt:2: expected 'score red A blue B'");
    p = world::ParseSummary("robot a touches 1\n", "summary.txt");
    EXPECT_EQ(p.error, "summary.txt:1: expected 'robot NAME touches N distance_mm D'");
}

TEST(MatchArgumentsTest, TheContractsCommandLines) {
    world::MatchWorld w;
    w.seed = 7;
    w.realtime = true;
    w.duration_s = 12.5;
    w.port = 0;
    w.record = "out/match.jsonl";
    world::MatchRobot r;
    r.name = "red1";
    r.team = "red";
    r.ms = "MS";
    r.x_mm = -1000;
    r.heading_deg = 180;
    world::MatchSpec spec;
    spec.world = w;
    spec.robots = {r};
    EXPECT_EQ(world::WorldArguments(spec, "s.txt"),
              (std::vector<std::string>{"--port", "0", "--seed", "7", "--realtime", "--duration",
                                        "12.5", "--summary", "s.txt", "--record", "out/match.jsonl",
                                        "--wait-for", "1", "--slots", "red1", "--place",
                                        "red1=-1000,0,180"}));
    EXPECT_EQ(world::RobotArguments(r, "127.0.0.1:4000", 20),
              (std::vector<std::string>{"MS", "--world", "127.0.0.1:4000", "--name", "red1",
                                        "--team", "red", "--duration", "20"}));
    r.ip = "10.0.1.101";
    r.net_port_offset = 1000;
    EXPECT_EQ(world::RobotArguments(r, "127.0.0.1:4000", 20),
              (std::vector<std::string>{"MS", "--world", "127.0.0.1:4000", "--name", "red1",
                                        "--team", "red", "--duration", "20", "--net-ip",
                                        "10.0.1.101", "--net-port-offset", "1000"}));
    // cpu= (docs/cpu.md) becomes the robot's --cpu; fixed, the default, passes nothing.
    world::MatchParse cpu = world::ParseMatch(
        "robot name=a team=red ms=x start=0,0,0 cpu=ers210\n"
        "robot name=b team=blue ms=x start=500,0,180 cpu=fixed\n",
        "cpu.match");
    ASSERT_TRUE(cpu.spec) << cpu.error;
    const std::vector<std::string> a = world::RobotArguments(cpu.spec->robots[0], "h:1", 5);
    ASSERT_GE(a.size(), 2u);
    EXPECT_EQ(std::vector<std::string>(a.end() - 2, a.end()),
              (std::vector<std::string>{"--cpu", "ers210"}));
    const std::vector<std::string> b = world::RobotArguments(cpu.spec->robots[1], "h:1", 5);
    EXPECT_EQ(std::find(b.begin(), b.end(), "--cpu"), b.end());
    EXPECT_EQ(world::ListeningAddress("aibo-world: listening on 127.0.0.1:40123"),
              "127.0.0.1:40123");
    EXPECT_EQ(world::ListeningAddress("listening on 127.0.0.1:"), "");
    EXPECT_EQ(world::ListeningAddress("ready"), "");
}

class LauncherTest : public ::testing::Test {
protected:
    void SetUp() override {
        scratch = ScratchDir("match");
        for (const char* name : {"red1", "crash", "blue1"})
            WriteFile(scratch / "ms" / name / "OPEN-R/MW/CONF/OBJECT.CFG", "/MS/X.BIN\n");
        // The fake robot notes its arguments; the one named crash dies of SIGSEGV.
        WriteFile(scratch / "robot.sh",
                  "#!/bin/sh\n"
                  "name=$5\n"
                  "echo \"$@\" > '" +
                      (scratch / "args-").string() +
                      "'$name\n"
                      "[ \"$name\" = crash ] && kill -SEGV $$\n"
                      "sleep 1\n");
        fs::permissions(scratch / "robot.sh", fs::perms::owner_all);
    }
    void TearDown() override { fs::remove_all(scratch); }

    void WriteWorld(const std::string& body) {
        WriteFile(scratch / "world.sh",
                  "#!/bin/sh\n"
                  "echo \"$@\" > '" +
                      (scratch / "args-world").string() +
                      "'\n"
                      "summary=\n"
                      "while [ $# -gt 0 ]; do [ \"$1\" = --summary ] && summary=$2; shift; done\n" +
                      body);
        fs::permissions(scratch / "world.sh", fs::perms::owner_all);
    }

    aibo_test::RunResult Launch(const std::string& match, int timeout_s = 30) {
        WriteFile(scratch / "test.match", match);
        return RunCommand("sh -c \"cd '" + scratch.string() + "' && " + Command(timeout_s) + "\"",
                          scratch, 60);
    }
    std::string Command(int timeout_s) const {
        return "'" AIBO_BIN_DIR "/aibo-match' test.match --world-bin ./world.sh --robot-bin "
               "./robot.sh --out out --timeout " +
               std::to_string(timeout_s);
    }

    fs::path scratch;
};

// The summary says where the cores went: each process's user + system time, their sum and
// the cores it kept busy over the wall time. A robot that computes shows more than one that
// sleeps; the figures add up.
TEST_F(LauncherTest, TheSummaryGivesEveryProcesssCpuTime) {
    WriteFile(scratch / "robot.sh",
              "#!/bin/sh\n"
              "name=$5\n"
              "if [ \"$name\" = blue1 ]; then i=0; while [ $i -lt 300000 ]; do i=$((i+1)); done;"
              " else sleep 1; fi\n");
    fs::permissions(scratch / "robot.sh", fs::perms::owner_all);
    WriteWorld(
        "echo 'listening on 127.0.0.1:45678'\n"
        "echo 'tick 1 score red 0 blue 0'\n"
        "sleep 1.5\n"
        "printf 'ticks 250\\nscore red 0 blue 0\\n"
        "robot red1 touches 0 distance_mm 0\\nrobot blue1 touches 0 distance_mm 0\\n'"
        " > \"$summary\"\n");
    auto r = Launch(
        "world seed=1 duration=2 port=0\n"
        "robot name=red1 team=red ms=ms/red1 start=-1000,0,0\n"
        "robot name=blue1 team=blue ms=ms/blue1 start=1000,0,180\n");
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(
        r.out, m,
        std::regex("cpu: ([0-9.]+) s user \\+ system \\(world ([0-9.]+) s, robots ([0-9.]+) s\\) "
                   "over ([0-9.]+) s of wall time: ([0-9.]+) cores busy")))
        << r.out;
    const double total = std::stod(m[1]), world = std::stod(m[2]), robots = std::stod(m[3]);
    const double wall = std::stod(m[4]), cores = std::stod(m[5]);
    EXPECT_NEAR(total, world + robots, 0.011) << r.out;
    EXPECT_NEAR(cores, total / wall, 0.011) << r.out;
    std::smatch red, blue;
    ASSERT_TRUE(std::regex_search(r.out, red, std::regex("red1 .*process: exit 0, cpu ([0-9.]+) s")))
        << r.out;
    ASSERT_TRUE(std::regex_search(r.out, blue, std::regex("blue1 .*process: exit 0, cpu ([0-9.]+) s")))
        << r.out;
    EXPECT_NEAR(std::stod(red[1]) + std::stod(blue[1]), robots, 0.011) << r.out;
    EXPECT_GT(std::stod(blue[1]), std::stod(red[1]) + 0.05) << r.out;
}

TEST_F(LauncherTest, StartsEveryoneGoesOnPastACrashAndPrintsTheSummary) {
    WriteWorld(
        "echo 'listening on 127.0.0.1:45678'\n"
        "echo 'tick 125 score red 0 blue 0'\n"
        "sleep 2.5\n"
        "echo 'tick 250 score red 1 blue 0'\n"
        "sleep 0.5\n"
        "printf 'ticks 2500\\nscore red 1 blue 0\\ngoal 1.5 red\\n"
        "robot red1 touches 3 distance_mm 640\\nrobot blue1 touches 0 distance_mm 12.5\\n'"
        " > \"$summary\"\n");
    auto r = Launch(
        "world seed=42 duration=20 port=0 record=rec/match.jsonl\n"
        "robot name=red1 team=red ms=ms/red1 start=-1000,0,0\n"
        "robot name=crash team=red ms=ms/crash start=-1900,0,0\n"
        "robot name=blue1 team=blue ms=ms/blue1 start=1000,0,180\n");
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_EQ(Slurp(scratch / "args-world"),
              "--port 0 --seed 42 --duration 20 --summary out/summary.txt --record "
              "rec/match.jsonl --wait-for 3 --slots red1,crash,blue1 --place red1=-1000,0,0 "
              "--place crash=-1900,0,0 "
              "--place blue1=1000,0,180\n");
    EXPECT_EQ(Slurp(scratch / "args-red1"),
              "ms/red1 --world 127.0.0.1:45678 --name red1 --team red --duration 22 --net-ip "
              "10.0.1.101 --net-port-offset 1000\n");
    EXPECT_EQ(Slurp(scratch / "args-blue1"),
              "ms/blue1 --world 127.0.0.1:45678 --name blue1 --team blue --duration 22 --net-ip "
              "10.0.2.103 --net-port-offset 1200\n");
    EXPECT_TRUE(fs::exists(scratch / "args-crash"));
    EXPECT_NE(r.out.find("robot crash stopped: killed by signal 11"), std::string::npos) << r.out;
    // Progress after the crash: the world's latest tick, two robots left.
    EXPECT_NE(r.out.find("tick 125 score red 0 blue 0, robots alive"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("score: red 1, blue 0"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("goal for red at 1.5 s"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("2500 ticks, 20.0 s of virtual time"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("real-time factor"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("red1      red  touches 3, walked 640.0 mm; process: exit 0"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("crash     red  (not in the summary); process: killed by signal 11"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("recording: rec/match.jsonl (watch it: aibo-world --replay"),
              std::string::npos)
        << r.out;
    EXPECT_TRUE(fs::is_directory(scratch / "rec"));
}

TEST_F(LauncherTest, AWorldThatNeverListensIsReported) {
    WriteWorld("echo 'no host here' >&2\nexit 3\n");
    auto r = Launch("robot name=red1 team=red ms=ms/red1 start=0,0,0\n");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("the world did not say \"listening on HOST:PORT\" before it ended "
                         "(exit 3)"),
              std::string::npos)
        << r.err;
    EXPECT_NE(Slurp(scratch / "out/world.log").find("no host here"), std::string::npos);
    EXPECT_FALSE(fs::exists(scratch / "args-red1"));
}

// A world waiting for robots that have all ended (a bad tree, say) would wait for ever.
TEST_F(LauncherTest, AWorldWaitingForRobotsThatAllEndedIsStopped) {
    WriteWorld("echo 'listening on 127.0.0.1:45678'\n"
               "trap 'exit 0' TERM\nwhile :; do sleep 0.1; done\n");
    auto r = Launch("robot name=crash team=red ms=ms/crash start=0,0,0\n", 40);
    EXPECT_NE(r.err.find("every robot ended before the match began"), std::string::npos)
        << r.out << r.err;
    EXPECT_EQ(r.err.find("ran past"), std::string::npos) << r.err;
}

TEST_F(LauncherTest, AWorldWithoutASummaryFailsTheMatch) {
    WriteWorld("echo 'listening on 127.0.0.1:45678'\nsleep 0.3\n");
    auto r = Launch("robot name=red1 team=red ms=ms/red1 start=0,0,0\n");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("the world wrote no summary"), std::string::npos) << r.err;
}

TEST_F(LauncherTest, AMissingTreeStopsItBeforeAnythingStarts) {
    WriteWorld("echo 'listening on 127.0.0.1:45678'\n");
    auto r = Launch("robot name=red1 team=red ms=ms/nothere start=0,0,0\n");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("test.match:1: robot red1: no memory-stick tree at ms/nothere"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(scratch / "args-world"));
}

TEST_F(LauncherTest, ProgressLinesGoThroughAPipeWhileTheMatchRuns) {
    // The world holds the match open until the test has seen a progress line; a launcher
    // that buffered its stdout would show none before the end, and the world would give up.
    const fs::path seen = scratch / "progress-seen";
    const fs::path gave_up = scratch / "world-gave-up";
    WriteWorld("echo 'listening on 127.0.0.1:45678'\n"
               "echo 'tick 125 score red 0 blue 0'\n"
               "i=0\n"
               "while [ ! -e '" + seen.string() + "' ]; do\n"
               "  i=$((i+1)); [ $i -gt 300 ] && { touch '" + gave_up.string() + "'; break; }\n"
               "  sleep 0.1\n"
               "done\n"
               "printf 'ticks 125\\nscore red 0 blue 0\\n' > \"$summary\"\n");
    WriteFile(scratch / "test.match", "robot name=red1 team=red ms=ms/red1 start=0,0,0\n");
    FILE* pipe = popen(("cd '" + scratch.string() + "' && " + Command(60) + " 2>/dev/null").c_str(),
                       "r");
    ASSERT_NE(pipe, nullptr);
    std::string out;
    char line[512];
    bool progress = false;
    while (std::fgets(line, sizeof(line), pipe)) {
        out += line;
        if (!progress && std::string(line).find("robots alive") != std::string::npos) {
            progress = true;
            WriteFile(seen, "");
        }
    }
    EXPECT_EQ(pclose(pipe), 0) << out;
    EXPECT_TRUE(progress) << out;
    EXPECT_FALSE(fs::exists(gave_up)) << "the progress line came only at the end:\n" << out;
}

TEST_F(LauncherTest, AWorldThatIgnoresSigtermIsKilledAndThatIsReported) {
    // A world stuck in a handler that never returns: SIGTERM does nothing.
    WriteWorld("trap '' TERM\n"
               "echo 'listening on 127.0.0.1:45678'\n"
               "while :; do sleep 0.1; done\n");
    auto r = Launch("robot name=red1 team=red ms=ms/red1 start=0,0,0\n", 1);
    EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
    EXPECT_NE(r.err.find("the match ran past 1 s of wall time"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("the world (pid "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("did not stop within 5 s of SIGTERM; killing it (SIGKILL)"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.out.find("world ended: killed by signal 9"), std::string::npos) << r.out;
}

}  // namespace
