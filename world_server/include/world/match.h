// The match launcher's library (aibo-match): the match file, the world's
// summary file, the command lines of the world and of each robot, and the
// launcher that runs them as child processes.
//
// A match file has one record per line; '#' starts a comment, blank lines
// are skipped, and every value is key=value with no spaces:
//
//   world seed=42 realtime=no duration=20 port=0 [record=PATH] [quantum=TICKS]
//   robot name=red1 team=red ms=build/sample_robots/Chaser/MS start=-1000,0,0 [cpu=ers210]
//
// The world line may be left out (seed 0, lock-step, 20 s, port 0, no
// recording, quantum 1) and may appear once. quantum is the sync quantum of
// the lock-step (aibo-world --quantum), 1 to 125 ticks; real time has none.
// Every robot needs a name (letters, digits,
// '-' and '_', unique), a team (red or blue), a memory-stick tree (ms) and a
// start (X,Y,DEG: mm, mm, degrees counter-clockwise from +x). Relative
// paths are taken from the directory aibo-match runs in. Any mistake is an
// error naming the file and line.
//
// The processes, as the launcher starts them (the contract with aibo-world
// and aibo-robot):
//
//   aibo-world --port P --seed N [--realtime] [--quantum Q] --duration S
//              --summary FILE [--record FILE]
//   aibo-robot MS --world 127.0.0.1:PORT --name NAME --team red|blue
//              --start X,Y,DEG --duration S [--net-ip A.B.C.D] [--net-port-offset N]
//              [--cpu MODEL]
//
// aibo-world prints "listening on HOST:PORT" on stdout once it accepts
// robots (with port 0, the port it picked); the robots start after that.
// While the match runs it may print progress lines
//
//   tick N score red A blue B
//
// on stdout; the launcher shows the latest once a second. When the match is
// over it writes the summary FILE and exits 0.
//
// The summary file: one record per line, "key value ...", '#' comments;
// records the launcher does not know are skipped, so the world may add some:
//
//   ticks N                                   ticks stepped (8 ms each)
//   virtual_s S                               virtual seconds played (optional:
//                                             ticks x 0.008 when left out)
//   score red A blue B                        goals of each team
//   goal T_S TEAM                             one per goal: virtual time, the
//                                             team that scored (optional)
//   robot NAME touches N distance_mm D        per robot: ball touches, distance
//                                             its body walked
//   cpu NAME OBJECT handlers H cpu_percent P p50_us A p90_us B p99_us C max_us D
//       skipped K underruns U                 per object of a robot run with cpu=
//                                             (one line): its latest CPU report
//
// WriteSummaryText writes exactly this format.
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace world {

struct MatchWorld {
    std::uint64_t seed = 0;
    bool realtime = false;
    double duration_s = 20.0;
    int port = 0;
    std::string record;  // empty: no recording
    std::string field;   // a .world file (field, physics, radio); empty: the built-in one
    std::uint32_t quantum = 1;  // lock-step: ticks between exchanges
    int line = 0;        // 0 when the file has no world line
};

struct MatchRobot {
    std::string name;
    std::string team;  // "red" or "blue"
    std::string ms;    // the memory-stick tree
    double x_mm = 0.0;
    double y_mm = 0.0;
    double heading_deg = 0.0;
    // The robot's network: its address on the robots' wireless LAN (ip=, default
    // 10.0.1.N for red and 10.0.2.N for blue, N = 101 for the first robot line, 102 for the
    // second, ...: each team a subnet of its own) and the offset of its
    // ports on the host (net_port_offset=, default 1000 + 100 per line before it), so two
    // robots that listen on one port never meet on the host.
    std::string ip;
    int net_port_offset = 0;
    // The robot's CPU model (cpu=, aibo-robot --cpu: ers210, ers210a or host); empty: the
    // fixed cost of each message. The robot then reports its objects' CPU to the world, which
    // shows it in the monitor and writes it into the summary.
    std::string cpu;
    int line = 0;
};

struct MatchSpec {
    std::string file;
    MatchWorld world;
    std::vector<MatchRobot> robots;
};

// A parse's outcome: the spec, or an error "FILE:LINE: what is wrong".
struct MatchParse {
    std::optional<MatchSpec> spec;
    std::string error;
};

MatchParse ParseMatch(const std::string& text, const std::string& file);
MatchParse LoadMatch(const std::filesystem::path& path);

// Checks what the parser cannot: that each robot's tree holds
// OPEN-R/MW/CONF/OBJECT.CFG. "" when all do, else "FILE:LINE: ...".
std::string CheckMatchTrees(const MatchSpec& spec);

// One object's line of a robot's CPU report (docs/cpu.md), as the summary keeps it.
struct CpuSummaryLine {
    std::string object;
    long long handlers = 0;
    double cpu_percent = 0.0;
    long long p50_us = 0, p90_us = 0, p99_us = 0, max_us = 0;
    long long skipped = 0, underruns = 0;
};

struct RobotSummary {
    std::string name;
    int touches = 0;
    double distance_mm = 0.0;
    // Its datagrams on the radio ("radio NAME sent N received M lost K"; absent: none).
    long long radio_sent = 0, radio_received = 0, radio_lost = 0;
    // Its objects' CPU report ("cpu NAME OBJECT ..."; empty: it ran without cpu=).
    std::vector<CpuSummaryLine> cpu;
};

struct GoalRecord {
    double time_s = 0.0;
    std::string team;
};

struct MatchSummary {
    long long ticks = 0;
    double virtual_s = 0.0;
    int red = 0;
    int blue = 0;
    std::vector<GoalRecord> goals;
    std::vector<RobotSummary> robots;
};

struct SummaryParse {
    std::optional<MatchSummary> summary;
    std::string error;  // "FILE:LINE: ..."
};

SummaryParse ParseSummary(const std::string& text, const std::string& file);
std::string WriteSummaryText(const MatchSummary& summary);

// The argument vectors (without the executable) the launcher passes.
// The world places the robots (--place NAME=X,Y,DEG, from each robot's start)
// and steps only when all of them have joined (--wait-for N).
std::vector<std::string> WorldArguments(const MatchSpec& spec, const std::string& summary_file);
std::vector<std::string> RobotArguments(const MatchRobot& robot, const std::string& world_address,
                                        double duration_s);

// The address in a "listening on HOST:PORT" line, or "" when it is not one.
std::string ListeningAddress(const std::string& line);

struct LaunchOptions {
    std::string world_bin;
    std::string robot_bin;
    std::filesystem::path out_dir;  // summary.txt and each process's log
    double ready_timeout_s = 20.0;  // for the world's "listening on" line
    double wall_timeout_s = 0.0;    // 0: 60 s plus 20 times the duration
};

// Runs the match: starts the world, then the robots, in a process group of
// their own; shows a progress line a second on out; when the world exits
// reads its summary and prints it. A robot that dies is reported and the
// match goes on. Returns 0 when the world ended well and its summary was
// read, else 1 (the reason on err).
int RunMatch(const MatchSpec& spec, const LaunchOptions& options, std::ostream& out,
             std::ostream& err);

}  // namespace world
