// End-to-end tests of aibo-world with aibo-robot processes joined by --world: two robots
// running the Crawl sample in lock-step both walk forward as their legs carry them, each to
// where the same robot run alone gets; and when one robot process is killed with SIGKILL in
// the middle of a match the world goes on and the other robot keeps ticking to the end; and the
// monitor's GET /camera/<id>.png gets the camera panel a BallTrack robot sends on request; a
// match robot run with cpu=ers210 (SlowEye) reports its objects' CPU to the world, which puts
// it into the recorded snapshots and the summary, and aibo-match prints it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <fstream>
#include <random>
#include <regex>
#include <string>
#include <thread>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include "robot_run.h"
#include "world/client.h"

namespace {

using namespace std::chrono_literals;

const std::string BIN = AIBO_BIN_DIR;

// A process started with /bin/sh -c, its output in files.
class Process {
public:
    Process(const std::string& command, const std::filesystem::path& out,
            const std::filesystem::path& err) {
        m_pid = fork();
        if (m_pid == 0) {
            const std::string line =
                "exec " + command + " >'" + out.string() + "' 2>'" + err.string() + "'";
            execl("/bin/sh", "sh", "-c", line.c_str(), static_cast<char*>(nullptr));
            _exit(127);
        }
    }
    ~Process() {
        if (m_pid > 0 && !m_reaped) {
            kill(m_pid, SIGKILL);
            waitpid(m_pid, nullptr, 0);
        }
    }
    // The exit status, or -1 if it did not end normally within the time.
    int Wait(std::chrono::seconds limit = 120s) {
        const auto deadline = std::chrono::steady_clock::now() + limit;
        while (std::chrono::steady_clock::now() < deadline) {
            int status = 0;
            if (waitpid(m_pid, &status, WNOHANG) == m_pid) {
                m_reaped = true;
                return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
            }
            std::this_thread::sleep_for(10ms);
        }
        return -1;
    }
    void Kill() { kill(m_pid, SIGKILL); }

private:
    pid_t m_pid = -1;
    bool m_reaped = false;
};

// Waits until the file holds the pattern's first match and returns its first group.
std::string WaitFor(const std::filesystem::path& file, const std::regex& pattern,
                    std::chrono::seconds limit = 60s) {
    const auto deadline = std::chrono::steady_clock::now() + limit;
    std::smatch match;
    while (std::chrono::steady_clock::now() < deadline) {
        const std::string text = aibo_test::Slurp(file);
        if (std::regex_search(text, match, pattern)) return match[1];
        std::this_thread::sleep_for(10ms);
    }
    return {};
}

// One robot's entry in the summary JSON: its number field.
double Field(const std::string& json, const std::string& name, const std::string& field) {
    const size_t at = json.find("\"name\": \"" + name + "\"");
    if (at == std::string::npos) return NAN;
    const size_t key = json.find("\"" + field + "\": ", at);
    if (key == std::string::npos) return NAN;
    return std::stod(json.substr(key + field.size() + 4));
}

bool Flag(const std::string& json, const std::string& name, const std::string& field) {
    const size_t at = json.find("\"name\": \"" + name + "\"");
    const size_t key = json.find("\"" + field + "\": ", at);
    return at != std::string::npos && key != std::string::npos &&
           json.compare(key + field.size() + 4, 4, "true") == 0;
}

// GET path from 127.0.0.1:port over HTTP/1.0: the whole answer, head and body; empty if the
// connection fails.
std::string HttpGet(uint16_t port, const std::string& path) {
    int fd = socket(AF_INET, SOCK_STREAM, 0);
    if (fd < 0) return {};
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(port);
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    std::string answer;
    if (connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0) {
        const std::string request = "GET " + path + " HTTP/1.0\r\nHost: 127.0.0.1\r\n\r\n";
        if (send(fd, request.data(), request.size(), 0) == static_cast<ssize_t>(request.size())) {
            char buffer[65536];
            ssize_t n = 0;
            while ((n = recv(fd, buffer, sizeof buffer, 0)) > 0) {
                answer.append(buffer, static_cast<size_t>(n));
            }
        }
    }
    close(fd);
    return answer;
}

class WorldMatch : public ::testing::Test {
protected:
    void SetUp() override { m_dir = aibo_test::ScratchDir("world-match"); }
    void TearDown() override { std::filesystem::remove_all(m_dir); }

    std::unique_ptr<Process> StartWorld(const std::string& args, std::string* port) {
        auto world = std::make_unique<Process>(BIN + "/aibo-world --port 0 " + args,
                                               m_dir / "world.out", m_dir / "world.err");
        *port = WaitFor(m_dir / "world.err", std::regex("listening on 127\\.0\\.0\\.1:(\\d+)"));
        return world;
    }
    std::unique_ptr<Process> StartRobot(const std::string& name, const std::string& port,
                                        const std::string& args,
                                        const std::string& sample = "Crawl") {
        const std::string ms = aibo_test::BuiltTree(sample).string();
        return std::make_unique<Process>(BIN + "/aibo-robot '" + ms + "' --world 127.0.0.1:" +
                                             port + " --name " + name + " " + args,
                                         m_dir / (name + ".out"), m_dir / (name + ".err"));
    }

    std::filesystem::path m_dir;
};

TEST_F(WorldMatch, TwoCrawlRobotsWalkForwardInLockStep) {
    std::string port;
    auto world =
        StartWorld("--ticks 500 --wait-for 2 --summary '" + (m_dir / "summary.json").string() + "'",
                   &port);
    ASSERT_FALSE(port.empty()) << aibo_test::Slurp(m_dir / "world.err");
    auto red = StartRobot("red1", port, "--team red");
    auto blue = StartRobot("blue1", port, "--team blue");
    ASSERT_EQ(world->Wait(), 0) << aibo_test::Slurp(m_dir / "world.err");
    EXPECT_EQ(red->Wait(), 0);
    EXPECT_EQ(blue->Wait(), 0);
    const std::string summary = aibo_test::Slurp(m_dir / "summary.json");
    ASSERT_NE(summary.find("\"ticks\": 500"), std::string::npos) << summary;
    // Kick-off slots: red at -1000 facing +x, blue at +1000 facing -x; Crawl walks forward.
    const double red_x = Field(summary, "red1", "x");
    const double blue_x = Field(summary, "blue1", "x");
    EXPECT_GT(red_x, -1000.0 + 100.0) << summary;
    EXPECT_LT(blue_x, 1000.0 - 100.0) << summary;
    EXPECT_NEAR(red_x + blue_x, 0.0, 1.0) << summary;
    EXPECT_GT(Field(summary, "red1", "distance_mm"), 150.0);
    EXPECT_NE(aibo_test::Slurp(m_dir / "world.out").find(" red1 (red): goals 0"),
              std::string::npos);
    EXPECT_NE(aibo_test::Slurp(m_dir / "red1.err").find("joined the world"), std::string::npos);

    // The same robot alone on the embedded field, from the same start, gets to the same place:
    // the world passed the legs' moves through unchanged where nothing was in the way.
    const auto alone = aibo_test::RunRobot(
        aibo_test::BuiltTree("Crawl"),
        "--start -1000,0,0 --duration 4 --trace body='" + (m_dir / "body.csv").string() + "'",
        m_dir);
    ASSERT_EQ(alone.exit_code, 0) << alone.err;
    std::ifstream body(m_dir / "body.csv");
    std::string line, last;
    while (std::getline(body, line)) last = line;
    const double alone_x = std::stod(last.substr(last.find(',') + 1));
    EXPECT_NEAR(red_x, alone_x, 1.0) << last;
}

// A robot's camera draws the world's field, not the one its own scene file names: in a world
// whose goals are half as wide again the robot's first image (facing the far goal from its kick-off
// place) differs from the one in the default world, and two runs in the default world give
// the same image, byte for byte.
TEST_F(WorldMatch, TheCameraDrawsTheWorldsField) {
    auto first_frame = [&](const std::string& tag, const std::string& field) {
        std::string port;
        std::string args = "--ticks 40 --wait-for 1";
        if (!field.empty()) {
            aibo_test::WriteFile(m_dir / (tag + ".world"), field);
            args += " --field '" + (m_dir / (tag + ".world")).string() + "'";
        }
        std::filesystem::remove(m_dir / "world.err");  // not the last world's port
        auto world = StartWorld(args, &port);
        EXPECT_FALSE(port.empty()) << aibo_test::Slurp(m_dir / "world.err");
        auto robot = StartRobot(tag, port,
                                "--dump-frames '" + (m_dir / tag).string() + "' --dump-every 1",
                                "BallTrack");
        EXPECT_EQ(world->Wait(), 0) << aibo_test::Slurp(m_dir / "world.err");
        EXPECT_EQ(robot->Wait(), 0) << aibo_test::Slurp(m_dir / (tag + ".err"));
        std::vector<std::filesystem::path> frames;
        if (std::filesystem::is_directory(m_dir / tag)) {
            for (const auto& e : std::filesystem::directory_iterator(m_dir / tag)) {
                frames.push_back(e.path());
            }
        }
        std::sort(frames.begin(), frames.end());
        EXPECT_FALSE(frames.empty()) << tag;
        return frames.empty() ? std::string() : aibo_test::Slurp(frames.front());
    };
    const std::string plain = first_frame("plain", "");
    const std::string again = first_frame("again", "");
    const std::string wide = first_frame("wide", "goal_width = 900\n");
    ASSERT_FALSE(plain.empty());
    EXPECT_TRUE(plain == again);
    EXPECT_FALSE(wide.empty());
    EXPECT_FALSE(plain == wide);
}

TEST_F(WorldMatch, AKilledRobotLeavesAndTheOtherKeepsTicking) {
    std::string port;
    auto world =
        StartWorld("--ticks 375 --wait-for 2 --summary '" + (m_dir / "summary.json").string() + "'",
                   &port);
    ASSERT_FALSE(port.empty());
    // Paced to the wall clock, so that the match lasts 3 s and the kill lands inside it.
    auto victim = StartRobot("victim", port, "--realtime");
    auto survivor = StartRobot("survivor", port, "--realtime");
    ASSERT_FALSE(
        WaitFor(m_dir / "world.err", std::regex("(\\(survivor\\) joined as robot)")).empty());
    std::this_thread::sleep_for(1s);
    victim->Kill();
    EXPECT_EQ(victim->Wait(), -1);
    ASSERT_EQ(world->Wait(), 0) << aibo_test::Slurp(m_dir / "world.err");
    EXPECT_EQ(survivor->Wait(), 0);
    const std::string log = aibo_test::Slurp(m_dir / "world.err");
    EXPECT_NE(log.find("victim left"), std::string::npos) << log;
    const std::string summary = aibo_test::Slurp(m_dir / "summary.json");
    ASSERT_NE(summary.find("\"ticks\": 375"), std::string::npos) << summary;
    EXPECT_TRUE(Flag(summary, "victim", "left")) << summary;
    EXPECT_FALSE(Flag(summary, "survivor", "left")) << summary;
    EXPECT_GT(Field(summary, "survivor", "distance_mm"),
              Field(summary, "victim", "distance_mm") + 20.0)
        << summary;
    // In real time a robot that falls behind skips world ticks (the newest answer counts), so
    // under load it may have seen fewer than the world's 375; it still ends on the world's end.
    const std::string survivor_err = aibo_test::Slurp(m_dir / "survivor.err");
    std::smatch gone;
    ASSERT_TRUE(std::regex_search(survivor_err, gone, std::regex("is gone after ([0-9]+) ticks")))
        << survivor_err;
    EXPECT_GT(std::stoi(gone[1]), 0) << survivor_err;
    EXPECT_LE(std::stoi(gone[1]), 375) << survivor_err;
}

TEST_F(WorldMatch, ASilentWorldEndsTheRobotAndAFullOneRefusesIt) {
    std::string port;
    auto world = StartWorld("--late-ms 3600000 --max-robots 2", &port);
    ASSERT_FALSE(port.empty());
    // A robot that joins and never sends: the lock-step world waits for it (for an hour).
    world::Client silent;
    world::Hello hello;
    hello.robot_name = "silent";
    ASSERT_TRUE(silent.Connect("127.0.0.1", static_cast<uint16_t>(std::stoi(port)), hello, 10s))
        << silent.Error();
    auto waiting = StartRobot("waiting", port, "--world-timeout 1");
    EXPECT_EQ(waiting->Wait(), 0);
    const std::string err = aibo_test::Slurp(m_dir / "waiting.err");
    EXPECT_NE(err.find("is gone after 0 ticks (timed out"), std::string::npos) << err;
    // The waiting robot left; one more fills the field, and the next is refused.
    world::Client filler;
    hello.robot_name = "filler";
    ASSERT_TRUE(filler.Connect("127.0.0.1", static_cast<uint16_t>(std::stoi(port)), hello, 10s));
    auto refused = StartRobot("refused", port, "");
    EXPECT_EQ(refused->Wait(), 2);
    EXPECT_NE(aibo_test::Slurp(m_dir / "refused.err").find("refused: the field is full"),
              std::string::npos)
        << aibo_test::Slurp(m_dir / "refused.err");
}

// A robot started before its world (a team's script starts them together) waits for it.
TEST_F(WorldMatch, ARobotStartedBeforeItsWorldWaitsForIt) {
    // A port nobody listens on yet: bound, then let go.
    int fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
    socklen_t length = sizeof address;
    getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
    close(fd);
    const std::string port = std::to_string(ntohs(address.sin_port));
    auto early = StartRobot("early", port, "");
    std::this_thread::sleep_for(1s);
    auto world = std::make_unique<Process>(BIN + "/aibo-world --port " + port + " --ticks 50",
                                           m_dir / "world.out", m_dir / "world.err");
    EXPECT_EQ(world->Wait(), 0) << aibo_test::Slurp(m_dir / "world.err");
    EXPECT_EQ(early->Wait(), 0) << aibo_test::Slurp(m_dir / "early.err");
    const std::string err = aibo_test::Slurp(m_dir / "early.err");
    EXPECT_NE(err.find("does not answer yet"), std::string::npos) << err;
    EXPECT_NE(err.find("joined the world"), std::string::npos) << err;
}

// The same match file twice gives the same match: the summary and the recording byte for
// byte, whichever robot process joins first (the world gives each the id of its line), and
// with a sync quantum as in lock-step (the robots run four ticks between two answers).
class WorldMatchTwice : public WorldMatch, public ::testing::WithParamInterface<int> {};

TEST_P(WorldMatchTwice, OneMatchFilePlayedTwiceIsTheSameMatch) {
    const int quantum = GetParam();
    const std::string ms = std::string(AIBO_BINARY_DIR) + "/sample_robots/";
    // Host ports of this test's own (the sample team opens UDP on the host too).
    std::random_device rd;
    const int base = 1000 + static_cast<int>(rd() % 20000);
    auto offset = [base](int k) { return " net_port_offset=" + std::to_string(base + 100 * k); };
    auto play = [&](const std::string& tag) {
        const std::filesystem::path match = m_dir / (tag + ".match");
        std::ofstream(match) << "world seed=42 realtime=no duration=10 port=0 quantum=" << quantum
                             << " record=" << (m_dir / (tag + ".jsonl")).string() << "\n"
                             << "robot name=red1 team=red ms=" << ms << "Chaser/MS start=-1000,0,0"
                             << offset(0) << "\n"
                             << "robot name=red2 team=red ms=" << ms << "Goalie/MS start=-1900,0,0"
                             << offset(1) << "\n"
                             << "robot name=blue1 team=blue ms=" << ms
                             << "Chaser/MS start=1000,0,180" << offset(2) << "\n"
                             << "robot name=blue2 team=blue ms=" << ms
                             << "Goalie/MS start=1900,0,180" << offset(3) << "\n";
        const aibo_test::RunResult r = aibo_test::RunCommand(
            BIN + "/aibo-match '" + match.string() + "' --out '" + (m_dir / tag).string() + "'",
            m_dir, 300);
        EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
        return std::make_pair(aibo_test::Slurp(m_dir / tag / "summary.txt"),
                              aibo_test::Slurp(m_dir / (tag + ".jsonl")));
    };
    const auto first = play("one");
    const auto second = play("two");
    ASSERT_NE(first.first.find("robot red1 "), std::string::npos) << first.first;
    EXPECT_NE(first.first.find("ticks 1250"), std::string::npos) << first.first;
    EXPECT_EQ(first.first, second.first);
    EXPECT_GT(first.second.size(), 1000u);
    EXPECT_TRUE(first.second == second.second) << "the recordings differ";
    // Robot 1 is the file's first line.
    EXPECT_LT(first.first.find("robot red1 "), first.first.find("robot red2 ")) << first.first;
    EXPECT_LT(first.first.find("robot red2 "), first.first.find("robot blue1 ")) << first.first;
}

INSTANTIATE_TEST_SUITE_P(LockStepAndQuantum, WorldMatchTwice, ::testing::Values(1, 4),
                         [](const ::testing::TestParamInfo<int>& param) {
                             return "Quantum" + std::to_string(param.param);
                         });

TEST_F(WorldMatch, TheCameraDrawsTheWorldsBall) {
    // The world's ball lies on the centre spot, 800 mm ahead of the robot and 300 mm to its
    // left; nothing else tells the robot where it is. BallTrack finds it and turns its head
    // as it does for the same ball on the embedded field (camera_field_test).
    std::string port;
    auto world = StartWorld("--ticks 400 --place tracker=-800,-300,0", &port);
    ASSERT_FALSE(port.empty());
    auto tracker = StartRobot(
        "tracker", port, "--trace joints='" + (m_dir / "joints.csv").string() + "'", "BallTrack");
    ASSERT_EQ(world->Wait(), 0) << aibo_test::Slurp(m_dir / "world.err");
    EXPECT_EQ(tracker->Wait(), 0);
    EXPECT_NE(aibo_test::Slurp(m_dir / "tracker.out").find("BallTrack: ball found"),
              std::string::npos);
    std::ifstream joints(m_dir / "joints.csv");
    std::string line;
    double pan_deg = 0.0;
    while (std::getline(joints, line)) {
        if (line.find("c2-Joint2:j2,") == std::string::npos) continue;
        pan_deg = std::stod(line.substr(line.rfind(',') + 1)) / 1e6 * 180.0 / M_PI;
    }
    EXPECT_GT(pan_deg, 15.0);
    EXPECT_LT(pan_deg, 60.0);
}

TEST_F(WorldMatch, TheMonitorShowsTheCameraARobotSendsOnRequest) {
    std::string port;
    auto world = StartWorld("--monitor 0", &port);
    ASSERT_FALSE(port.empty()) << aibo_test::Slurp(m_dir / "world.err");
    const std::string monitor =
        WaitFor(m_dir / "world.out", std::regex("monitor at http://127\\.0\\.0\\.1:(\\d+)/"));
    ASSERT_FALSE(monitor.empty()) << aibo_test::Slurp(m_dir / "world.out");
    auto tracker = StartRobot("tracker", port, "", "BallTrack");
    ASSERT_FALSE(
        WaitFor(m_dir / "world.err", std::regex("(\\(tracker\\) joined as robot)")).empty());
    // The first GET asks the robot; the image arrives a frame or more later, as the page polls.
    const uint16_t monitor_port = static_cast<uint16_t>(std::stoi(monitor));
    std::string answer;
    const auto deadline = std::chrono::steady_clock::now() + 60s;
    while (std::chrono::steady_clock::now() < deadline) {
        answer = HttpGet(monitor_port, "/camera/1.png?t=1");
        if (answer.find(" 200 ") != std::string::npos) break;
        std::this_thread::sleep_for(50ms);
    }
    ASSERT_NE(answer.find(" 200 "), std::string::npos) << answer.substr(0, 200);
    const size_t body = answer.find("\r\n\r\n");
    ASSERT_NE(body, std::string::npos);
    const std::string png = answer.substr(body + 4);
    ASSERT_GT(png.size(), 24u);
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    // IHDR: the three Fig. 5 images side by side at sensor size, 3 x 352 by 288.
    auto u32 = [&](size_t at) {
        return (uint32_t(uint8_t(png[at])) << 24) | (uint32_t(uint8_t(png[at + 1])) << 16) |
               (uint32_t(uint8_t(png[at + 2])) << 8) | uint32_t(uint8_t(png[at + 3]));
    };
    EXPECT_EQ(u32(16), 3u * 352u);
    EXPECT_EQ(u32(20), 288u);
    // An id with no robot has no image.
    EXPECT_NE(HttpGet(monitor_port, "/camera/9.png").find(" 404 "), std::string::npos);
}

// A robot's ports reach the monitor: NetEcho's TCP and UDP 7007, as the host serves them, and
// the radio's counts, in /state (the page shows the TCP ones as links).
TEST_F(WorldMatch, TheMonitorKnowsEachRobotsPortsAndRadio) {
    std::string port;
    auto world = StartWorld("--monitor 0", &port);
    ASSERT_FALSE(port.empty()) << aibo_test::Slurp(m_dir / "world.err");
    const std::string monitor =
        WaitFor(m_dir / "world.out", std::regex("monitor at http://127\\.0\\.0\\.1:(\\d+)/"));
    ASSERT_FALSE(monitor.empty());
    std::random_device rd;
    const int offset = 1000 + static_cast<int>(rd() % 24000);  // below the ephemeral ports
    auto echo = StartRobot("echo", port, "--net-port-offset " + std::to_string(offset), "NetEcho");
    const uint16_t monitor_port = static_cast<uint16_t>(std::stoi(monitor));
    const std::string tcp = "{\"protocol\":\"tcp\",\"robot\":7007,\"host\":" +
                            std::to_string(7007 + offset) + "}";
    std::string state;
    const auto deadline = std::chrono::steady_clock::now() + 60s;
    while (std::chrono::steady_clock::now() < deadline) {
        state = HttpGet(monitor_port, "/state");
        if (state.find(tcp) != std::string::npos) break;
        std::this_thread::sleep_for(50ms);
    }
    EXPECT_NE(state.find(tcp), std::string::npos) << state;
    EXPECT_NE(state.find("{\"protocol\":\"udp\",\"robot\":7007,\"host\":" +
                         std::to_string(7007 + offset) + "}"),
              std::string::npos)
        << state;
    EXPECT_NE(state.find("\"radio\":{\"sent\":0,"), std::string::npos) << state;
}

// A match robot with cpu=ers210: SlowEye's image handler, too slow for the robot, misses
// images, and the world hears of it once a virtual second: the recorded snapshots carry the
// robot's report, the summary keeps the last, and aibo-match prints it.
TEST_F(WorldMatch, AMatchRobotsCpuReportReachesTheSnapshotsAndTheSummary) {
    const std::filesystem::path match = m_dir / "cpu.match";
    const std::filesystem::path recording = m_dir / "cpu.jsonl";
    std::ofstream(match) << "world seed=1 realtime=no duration=3 port=0 record="
                         << recording.string() << "\n"
                         << "robot name=slow team=red ms="
                         << aibo_test::BuiltTree("SlowEye").string()
                         << " start=-1000,0,0 cpu=ers210\n";
    const aibo_test::RunResult r = aibo_test::RunCommand(
        BIN + "/aibo-match '" + match.string() + "' --out '" + (m_dir / "out").string() + "'",
        m_dir, 300);
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;

    // The summary: the robot's objects, SlowEye's images skipped.
    const std::string summary = aibo_test::Slurp(m_dir / "out" / "summary.txt");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(summary, m,
                                  std::regex("\ncpu slow slowEye handlers ([0-9]+) .* skipped "
                                             "([0-9]+) underruns [0-9]+\n")))
        << summary;
    const int handlers = std::stoi(m[1]);
    const int skipped = std::stoi(m[2]);
    EXPECT_GT(handlers, 10) << summary;
    EXPECT_GT(skipped, 10) << "SlowEye misses images on the ERS-210\n" << summary;
    ASSERT_TRUE(std::regex_search(
        summary, m, std::regex("\ncpu slow slowMove handlers [0-9]+ .* underruns ([0-9]+)\n")))
        << summary;
    EXPECT_GT(std::stoi(m[1]), 50) << "SlowMove's effector runs dry\n" << summary;
    // aibo-match prints it under the robot's line.
    EXPECT_TRUE(std::regex_search(
        r.out, std::regex("\n +slowEye +" + std::to_string(handlers) + " +[0-9.]+% .* " +
                          std::to_string(skipped) + " +[0-9]+\n")))
        << r.out;

    // The recording: snapshots carry the report, and the last one the report of the last
    // virtual second (the same as the summary's).
    std::ifstream lines(recording);
    std::string line, last, first_with_cpu;
    while (std::getline(lines, line)) {
        if (line.find("\"cpu\":") != std::string::npos && first_with_cpu.empty()) {
            first_with_cpu = line;
        }
        last = line;
    }
    ASSERT_FALSE(first_with_cpu.empty()) << "no snapshot carries a CPU report";
    EXPECT_NE(first_with_cpu.find("\"model\":\"ers210\""), std::string::npos) << first_with_cpu;
    ASSERT_TRUE(std::regex_search(
        last, m,
        std::regex(
            "\\{\"object\":\"slowEye\",\"handlers\":([0-9]+),[^}]*\"images_skipped\":([0-9]+)")))
        << last;
    EXPECT_EQ(std::stoi(m[1]), handlers) << last;
    EXPECT_EQ(std::stoi(m[2]), skipped) << last;
    // The first report is a second in: fewer images skipped than at the end.
    std::smatch early;
    ASSERT_TRUE(
        std::regex_search(first_with_cpu, early, std::regex("\"images_skipped\":([0-9]+)")));
    EXPECT_LT(std::stoi(early[1]), skipped);
}

}  // namespace
