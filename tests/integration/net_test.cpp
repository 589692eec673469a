// Tests the robot's network end to end: aibo-robot boots the NetEcho sample
// (an OPEN-R program talking to the IPStack), prints the port map line on
// stderr, and host clients on loopback get their bytes back over TCP and UDP;
// two robots listening on one robot port are each reached on their own host
// port; clients that misbehave (flood, half-close, reset, never read) end
// their own connection and the robot runs on.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <random>
#include <algorithm>
#include <regex>
#include <sstream>
#include <string>
#include <thread>

#include "robot_run.h"

namespace {

using aibo_test::BuiltTree;
using aibo_test::ScratchDir;
using aibo_test::Slurp;

// aibo-robot in the background, its stderr and stdout in files.
class RobotProcess {
public:
    RobotProcess(const std::filesystem::path& ms, const std::string& args,
                 const std::filesystem::path& scratch, const std::string& tag)
        : RobotProcess(std::string(AIBO_BIN_DIR) + "/aibo-robot '" + ms.string() + "' " + args,
                       scratch, tag) {}
    // Any command line, its stdout and stderr in scratch/TAG.out and .err.
    RobotProcess(const std::string& command_line, const std::filesystem::path& scratch,
                 const std::string& tag)
        : m_err(scratch / (tag + ".err")), m_out(scratch / (tag + ".out")) {
        std::string command = "exec " + command_line + " >'" + m_out.string() + "' 2>'" +
                              m_err.string() + "'";
        m_pid = fork();
        if (m_pid == 0) {
            execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
            _exit(127);
        }
    }
    ~RobotProcess() { Stop(); }

    // The host port a robot port is served on, from the runner's line
    // "aibo-robot: net: tcp 7007 -> 127.0.0.1:27007" in its stderr (or in `log`, for a
    // robot of a match); -1 if it never came.
    int HostPort(const std::string& protocol, int robot_port,
                 const std::filesystem::path& log = {}) {
        std::regex line("aibo-robot: net: " + protocol + " " + std::to_string(robot_port) +
                        " -> 127\\.0\\.0\\.1:([0-9]+)\n");
        auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
        while (std::chrono::steady_clock::now() < until) {
            std::smatch m;
            std::string err = Slurp(log.empty() ? m_err : log);
            if (std::regex_search(err, m, line)) return std::stoi(m[1]);
            if (waitpid(m_pid, nullptr, WNOHANG) == m_pid) {
                m_pid = -1;
                ADD_FAILURE() << "aibo-robot ended early:\n" << err;
                return -1;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
        ADD_FAILURE() << "no port line in:\n" << Slurp(m_err);
        return -1;
    }

    bool Running() { return m_pid > 0 && waitpid(m_pid, nullptr, WNOHANG) == 0; }

    // SIGINT, as a user ends a run; the exit status.
    int Stop() {
        if (m_pid <= 0) return m_status;
        kill(m_pid, SIGINT);
        int status = 0;
        for (int i = 0; i < 100 && waitpid(m_pid, &status, WNOHANG) == 0; ++i) {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
        if (waitpid(m_pid, &status, WNOHANG) == 0) {
            kill(m_pid, SIGKILL);
            waitpid(m_pid, &status, 0);
        }
        m_pid = -1;
        m_status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        return m_status;
    }

    std::string Err() const { return Slurp(m_err); }
    std::string Out() const { return Slurp(m_out); }

private:
    std::filesystem::path m_err, m_out;
    pid_t m_pid = -1;
    int m_status = -1;
};

int Connect(int port) {
    int fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)) != 0) {
        close(fd);
        return -1;
    }
    timeval tv{10, 0};
    setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
    return fd;
}

std::string ReadExactly(int fd, size_t n) {
    std::string out(n, '\0');
    size_t got = 0;
    while (got < n) {
        ssize_t r = recv(fd, &out[got], n - got, 0);
        if (r <= 0) break;
        got += static_cast<size_t>(r);
    }
    out.resize(got);
    return out;
}

std::string Echo(int port, const std::string& text) {
    int fd = Connect(port);
    if (fd < 0) return "<refused>";
    send(fd, text.data(), text.size(), 0);
    std::string back = ReadExactly(fd, text.size());
    close(fd);
    return back;
}

// An offset of this run's own in [low, low + span), so parallel runs do not meet; by default
// the robot's ports land below the host's ephemeral ports (32768 up), which other
// connections take at random.
int RandomOffset(int low = 1000, int span = 24000) {
    std::random_device rd;
    return low + static_cast<int>(rd() % static_cast<unsigned>(span));
}

class NetTest : public ::testing::Test {
protected:
    void SetUp() override { scratch = ScratchDir("net"); }
    void TearDown() override { std::filesystem::remove_all(scratch); }
    std::filesystem::path scratch;
};

TEST_F(NetTest, NetEchoEchoesTcpAndUdpOnTheMappedPort) {
    int offset = RandomOffset();
    RobotProcess robot(BuiltTree("NetEcho"),
                       "--realtime --net-port-offset " + std::to_string(offset), scratch, "robot");
    int tcp_port = robot.HostPort("tcp", 7007);
    ASSERT_EQ(tcp_port, 7007 + offset);
    int udp_port = robot.HostPort("udp", 7007);
    ASSERT_EQ(udp_port, 7007 + offset);

    EXPECT_EQ(Echo(tcp_port, "hello, robot\n"), "hello, robot\n");
    // Several clients at once, each its own connection.
    int a = Connect(tcp_port);
    int b = Connect(tcp_port);
    ASSERT_GE(a, 0);
    ASSERT_GE(b, 0);
    send(a, "first", 5, 0);
    send(b, "second", 6, 0);
    EXPECT_EQ(ReadExactly(b, 6), "second");
    EXPECT_EQ(ReadExactly(a, 5), "first");
    close(a);
    close(b);
    // A megabyte through one connection, in and out at once.
    int big = Connect(tcp_port);
    ASSERT_GE(big, 0);
    std::string payload(1 << 20, 'x');
    for (size_t i = 0; i < payload.size(); ++i) payload[i] = static_cast<char>('a' + i % 26);
    std::string back;
    std::thread writer([&] { send(big, payload.data(), payload.size(), MSG_NOSIGNAL); });
    back = ReadExactly(big, payload.size());
    writer.join();
    EXPECT_TRUE(back == payload) << back.size() << " bytes came back";
    close(big);

    int udp = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(static_cast<uint16_t>(udp_port));
    to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    timeval tv{10, 0};
    setsockopt(udp, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
    sendto(udp, "datagram", 8, 0, reinterpret_cast<sockaddr*>(&to), sizeof(to));
    char buffer[64] = {};
    EXPECT_EQ(recv(udp, buffer, sizeof(buffer), 0), 8);
    EXPECT_STREQ(buffer, "datagram");
    close(udp);

    EXPECT_EQ(robot.Stop(), 0) << robot.Err();
    EXPECT_NE(robot.Out().find("NetEcho: echoing on TCP and UDP port 7007"), std::string::npos);
}

// Two robots of one match both serve port 80 (NetEcho's port from the stick's NETECHO.CFG);
// aibo-match gives each its own offset, so each is reached on its own host port.
TEST_F(NetTest, TwoRobotsOfAMatchOnPort80EachHaveTheirOwnHostPort) {
    auto ms = aibo_test::CopyTree(BuiltTree("NetEcho"), scratch);
    aibo_test::WriteFile(ms / "OPEN-R/MW/CONF/NETECHO.CFG", "PORT 80\n");
    const int offset = RandomOffset(1000, 20000);
    aibo_test::WriteFile(scratch / "two.match",
                         "world seed=1 realtime=yes duration=60 port=0\n"
                         "robot name=one team=red start=-1000,0,0 net_port_offset=" +
                             std::to_string(offset) + " ms=" + ms.string() + "\n"
                         "robot name=two team=blue start=1000,0,180 net_port_offset=" +
                             std::to_string(offset + 100) + " ms=" + ms.string() + "\n");
    RobotProcess match(std::string(AIBO_BIN_DIR) + "/aibo-match '" +
                           (scratch / "two.match").string() + "' --out '" +
                           (scratch / "out").string() + "'",
                       scratch, "match");
    const int p1 = match.HostPort("tcp", 80, scratch / "out/one.log");
    const int p2 = match.HostPort("tcp", 80, scratch / "out/two.log");
    ASSERT_EQ(p1, 80 + offset);
    ASSERT_EQ(p2, 80 + offset + 100);
    EXPECT_EQ(Echo(p1, "to one"), "to one");
    EXPECT_EQ(Echo(p2, "to two"), "to two");
    // Ended by hand, as a user ends a match with Ctrl-C.
    EXPECT_EQ(match.Stop(), 1) << match.Err();
    EXPECT_NE(match.Err().find("interrupted; stopping the match"), std::string::npos) << match.Err();
    const std::string one = Slurp(scratch / "out/one.log");
    const std::string two = Slurp(scratch / "out/two.log");
    EXPECT_NE(one.find("NetEcho: echoing on TCP and UDP port 80\n"), std::string::npos) << one;
    EXPECT_NE(one.find("connection 0 from 127.0.0.1"), std::string::npos) << one;
    EXPECT_NE(two.find("connection 0 from 127.0.0.1"), std::string::npos) << two;
    // The match's table names the ports.
    EXPECT_NE(match.Out().find("aibo-match: net: one is 10.0.1.1"), std::string::npos)
        << match.Out();
}

TEST_F(NetTest, ClientsThatMisbehaveEndOnlyTheirOwnConnection) {
    int offset = RandomOffset();
    RobotProcess robot(BuiltTree("NetEcho"),
                       "--realtime --net-port-offset " + std::to_string(offset), scratch, "robot");
    int port = robot.HostPort("tcp", 7007);
    ASSERT_GT(port, 0);

    // A client that half-closes still gets its echo, then the close.
    int half = Connect(port);
    ASSERT_GE(half, 0);
    send(half, "bye", 3, 0);
    shutdown(half, SHUT_WR);
    EXPECT_EQ(ReadExactly(half, 3), "bye");
    char c;
    EXPECT_EQ(recv(half, &c, 1, 0), 0);
    close(half);

    // A client that resets mid-stream.
    int reset = Connect(port);
    ASSERT_GE(reset, 0);
    send(reset, "abc", 3, 0);
    linger hard{1, 0};
    setsockopt(reset, SOL_SOCKET, SO_LINGER, &hard, sizeof(hard));
    close(reset);

    // A client that floods and never reads: the robot's echo backs up, TCP
    // holds the client back, and nothing else waits on it.
    int flood = Connect(port);
    ASSERT_GE(flood, 0);
    std::string chunk(64 * 1024, 'f');
    const size_t CAP = 64u << 20;
    size_t sent = 0;
    auto until = std::chrono::steady_clock::now() + std::chrono::seconds(3);
    while (sent < CAP && std::chrono::steady_clock::now() < until) {
        ssize_t n = send(flood, chunk.data(), chunk.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
        if (n > 0) {
            sent += static_cast<size_t>(n);
        } else {
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
    }
    EXPECT_LT(sent, CAP) << "the robot read without end";

    // Meanwhile another client is served, and the robot is still there.
    EXPECT_EQ(Echo(port, "still here"), "still here");
    close(flood);
    EXPECT_EQ(Echo(port, "and again"), "and again");
    EXPECT_TRUE(robot.Running());
    EXPECT_EQ(robot.Stop(), 0) << robot.Err();
}

// Remote Processing: the robot's subject and the PC's observer, each in its
// own aibo-robot, talk through their TCPGateways; readiness crosses the link
// too, so the PC hears each number once, in order, and asks for the next.
TEST_F(NetTest, TheTcpGatewayCarriesASubjectToAnObserverOnThePc) {
    int offset = RandomOffset(1000, 5000);  // 59001 + offset stays a port
    std::string net = " --realtime --net-port-offset " + std::to_string(offset);
    RobotProcess robot(aibo_test::TestTree("GwTalker"), net, scratch, "robot");
    ASSERT_EQ(robot.HostPort("tcp", 59002), 59002 + offset);
    RobotProcess pc(aibo_test::TestTree("GwListener"), net, scratch, "pc");
    auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (pc.Out().find("heard 10") == std::string::npos &&
           std::chrono::steady_clock::now() < until) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    std::string heard = pc.Out();
    for (int i = 1; i <= 10; ++i) {
        std::string line = "GwListener: heard " + std::to_string(i) + "\n";
        EXPECT_EQ(heard.find(line), heard.rfind(line)) << heard;
        EXPECT_NE(heard.find(line), std::string::npos) << heard;
    }
    EXPECT_EQ(heard.find("heard 11"), std::string::npos) << heard;
    EXPECT_EQ(pc.Stop(), 0) << pc.Err();
    EXPECT_EQ(robot.Stop(), 0) << robot.Err();
    // The robot sent the tenth number and, with no ready from the PC, no more.
    EXPECT_NE(robot.Out().find("GwTalker: sent 10\n"), std::string::npos) << robot.Out();
    EXPECT_EQ(robot.Out().find("GwTalker: sent 11\n"), std::string::npos) << robot.Out();
}

// Sony's rule: one subject-observer connection per gateway service.
TEST_F(NetTest, AGatewayServiceConnectedTwiceIsRefused) {
    auto ms = aibo_test::CopyTree(aibo_test::TestTree("GwTalker"), scratch);
    aibo_test::WriteFile(ms / "OPEN-R/MW/CONF/CONNECT.CFG",
                         "GwTalker.Count.int.S TCPGateway.Count.int.O\n"
                         "GwTalker.Count.int.S  TCPGateway.Count.int.O  # again\n");
    aibo_test::RunResult r = aibo_test::RunRobot(ms, "--duration 1", scratch);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("CONNECT.CFG:2: error:"), std::string::npos) << r.err;
}

// The sample team talks over the world's radio: the Chaser broadcasts where it sees the ball
// to its team's subnet, the Goalie hears it. Lock-step with one seed gives the same messages at
// the same virtual times; with the link's loss at 1 nothing arrives and the Goalie keeps goal on
// its own camera.
class TeamRadioTest : public NetTest {
protected:
    // Plays red1 (Chaser) and red2 (Goalie), and blue1 (Chaser) for the other team's subnet,
    // for 6 s; returns the Goalie's log.
    std::string Play(const std::string& tag, const std::string& field_text) {
        std::filesystem::path out = scratch / tag;
        std::string field_key;
        if (!field_text.empty()) {
            aibo_test::WriteFile(scratch / (tag + ".world"), field_text);
            field_key = " field=" + (scratch / (tag + ".world")).string();
        }
        const std::string ms = std::string(AIBO_BINARY_DIR) + "/sample_robots/";
        // Host ports of this match's own: another match may run beside it.
        const int base = RandomOffset(1000, 20000);
        auto offset = [base](int k) { return " net_port_offset=" + std::to_string(base + 100 * k); };
        aibo_test::WriteFile(scratch / (tag + ".match"),
                             "world seed=7 realtime=no duration=6 port=0" + field_key + "\n"
                             "robot name=red1 team=red ms=" + ms + "Chaser/MS start=-1000,0,0" +
                                 offset(0) + "\n"
                             "robot name=red2 team=red ms=" + ms + "Goalie/MS start=-1900,0,0" +
                                 offset(1) + "\n"
                             "robot name=blue1 team=blue ms=" + ms + "Chaser/MS start=1000,0,180" +
                                 offset(2) + "\n");
        aibo_test::RunResult r = aibo_test::RunCommand(
            std::string(AIBO_BIN_DIR) + "/aibo-match '" + (scratch / (tag + ".match")).string() +
                "' --out '" + out.string() + "'",
            scratch, 180);
        EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
        EXPECT_NE(r.out.find("aibo-match: net: red2 is 10.0.1.102 on the radio"), std::string::npos)
            << r.out;
        match_out = r.out;
        chaser_log = Slurp(out / "red1.log");
        return Slurp(out / "red2.log");
    }
    static std::string Heard(const std::string& log) {
        std::istringstream in(log);
        std::string line, out;
        while (std::getline(in, line)) {
            if (line.rfind("Goalie: heard ", 0) == 0) out += line + "\n";
        }
        return out;
    }
    std::string chaser_log;
    std::string match_out;
};

TEST_F(TeamRadioTest, TheGoalieHearsItsChaserTheSameWayEachRun) {
    std::string first = Heard(Play("one", ""));
    std::string second = Heard(Play("two", ""));
    EXPECT_GE(std::count(first.begin(), first.end(), '\n'), 5) << first;
    EXPECT_EQ(first, second);
    // Only its own team's Chaser: the other team's subnet is another.
    EXPECT_NE(first.find("Goalie: heard 10.0.1.101: ball at"), std::string::npos) << first;
    EXPECT_EQ(first.find("10.0.2."), std::string::npos) << first;
}

TEST_F(TeamRadioTest, WithEveryPacketLostTheGoalieIsOnItsOwn) {
    std::string log = Play("lost", "radio_loss = 1\n");
    EXPECT_EQ(Heard(log), "");
    EXPECT_EQ(log.find("a teammate sees the ball"), std::string::npos) << log;
    // The Chaser talked all the same, and the world counted every packet lost.
    std::smatch m;
    ASSERT_TRUE(std::regex_search(match_out, m,
                                  std::regex("red1 +red .*radio sent ([0-9]+) received 0 lost 0")))
        << match_out;
    EXPECT_GE(std::stoi(m[1]), 5);
    EXPECT_TRUE(std::regex_search(match_out, std::regex("red2 +red .*radio sent 0 received 0 lost [1-9]")))
        << match_out;
}

// TCP between robots: two robots of one match, the Remote Processing pair of the gateway test,
// GwTalker at 10.0.1.100 listening and GwListener connecting to it (its HOSTGW.CFG names
// 10.0.1.100). The connection goes through the world's radio, lost and delayed as its link
// model says, and still carries each number once, in order; one seed gives one run.
class RobotTcpTest : public NetTest {
protected:
    // Plays the pair for 6 s of world time; the listener's log.
    std::string Play(const std::string& tag, const std::string& field_text, int base = 0) {
        std::filesystem::path out = scratch / tag;
        aibo_test::WriteFile(scratch / (tag + ".world"), field_text);
        if (base == 0) base = RandomOffset(1000, 5000);  // 59002 + offset stays a port
        aibo_test::WriteFile(
            scratch / (tag + ".match"),
            "world seed=3 realtime=no duration=6 port=0 field=" +
                (scratch / (tag + ".world")).string() + "\n"
                "robot name=talker team=red ip=10.0.1.100 start=-1000,0,0 net_port_offset=" +
                std::to_string(base) +
                " ms=" + aibo_test::TestTree("GwTalker").string() + "\n"
                "robot name=listener team=red ip=10.0.1.101 start=-2000,0,0 net_port_offset=" +
                std::to_string(base + 100) + " ms=" + aibo_test::TestTree("GwListener").string() +
                "\n");
        aibo_test::RunResult r = aibo_test::RunCommand(
            std::string(AIBO_BIN_DIR) + "/aibo-match '" + (scratch / (tag + ".match")).string() +
                "' --out '" + out.string() + "'",
            scratch, 180);
        EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
        match_out = r.out;
        talker_log = Slurp(out / "talker.log");
        return Slurp(out / "listener.log");
    }
    // "radio sent N received M lost K" of a robot in the match's table.
    std::string RadioOf(const std::string& robot) const {
        std::smatch m;
        if (!std::regex_search(match_out, m, std::regex(robot + " .*(radio sent [0-9]+ received [0-9]+ lost [0-9]+)"))) {
            return "";
        }
        return m[1];
    }
    static void ExpectEachNumberOnceInOrder(const std::string& heard) {
        size_t at = 0;
        for (int i = 1; i <= 10; ++i) {
            const std::string line = "GwListener: heard " + std::to_string(i) + "\n";
            EXPECT_EQ(heard.find(line), heard.rfind(line)) << heard;
            const size_t here = heard.find(line);
            EXPECT_NE(here, std::string::npos) << heard;
            if (here != std::string::npos) {
                EXPECT_GE(here, at) << heard;
                at = here;
            }
        }
        EXPECT_EQ(heard.find("heard 11"), std::string::npos) << heard;
    }
    std::string match_out, talker_log;
};

TEST_F(RobotTcpTest, TheGatewaysTalkOverTheRadio) {
    const std::string heard = Play("clean", "");
    ExpectEachNumberOnceInOrder(heard);
    EXPECT_NE(talker_log.find("GwTalker: sent 10\n"), std::string::npos) << talker_log;
    // Over the radio, not the host: both robots' datagrams were counted by the world.
    std::smatch m;
    const std::string talker = RadioOf("talker");
    ASSERT_TRUE(std::regex_search(talker, m, std::regex("sent ([0-9]+) received ([0-9]+)")))
        << match_out;
    EXPECT_GE(std::stoi(m[1]), 10) << match_out;
    EXPECT_GE(std::stoi(m[2]), 10) << match_out;
}

TEST_F(RobotTcpTest, ALossyLinkStillCarriesEveryNumberOnceTheSameWayEachRun) {
    const std::string heard = Play("lossy", "radio_loss = 0.3\n");
    ExpectEachNumberOnceInOrder(heard);
    const std::string first = RadioOf("talker") + " / " + RadioOf("listener");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(first, m, std::regex("lost ([0-9]+) /"))) << match_out;
    EXPECT_GT(std::stoi(m[1]), 0) << match_out;
    ExpectEachNumberOnceInOrder(Play("again", "radio_loss = 0.3\n"));
    EXPECT_EQ(RadioOf("talker") + " / " + RadioOf("listener"), first);
}

// The talker's host port is the PC's way in, and something else on the PC holds it (in a test
// run, another test; in a lab, another program): the robots still talk over the radio, and the
// run is the one it would be with the port free.
TEST_F(RobotTcpTest, AHostPortTakenOnThePcLeavesTheRadioAsItWas) {
    const int base = RandomOffset(1000, 5000);
    ExpectEachNumberOnceInOrder(Play("free", "radio_loss = 0.3\n", base));
    const std::string free = RadioOf("talker") + " / " + RadioOf("listener");
    int holder = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<uint16_t>(59002 + base));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(bind(holder, reinterpret_cast<sockaddr*>(&a), sizeof(a)), 0) << std::strerror(errno);
    ASSERT_EQ(listen(holder, 1), 0);
    const std::string heard = Play("taken", "radio_loss = 0.3\n", base);
    close(holder);
    ExpectEachNumberOnceInOrder(heard);
    EXPECT_NE(talker_log.find("listen on tcp 59002 (host 127.0.0.1:" + std::to_string(59002 + base) +
                              "): Address already in use; the PC reaches it on another port"),
              std::string::npos)
        << talker_log;
    EXPECT_EQ(RadioOf("talker") + " / " + RadioOf("listener"), free);
}

// A team's stick as the era's Makefiles made it: the SDK root's system tree (WCONSOLE, with
// its WLANDFLT.TXT and stand-ins for Sony's system objects), the team's MW/ copied over it.
TEST_F(NetTest, AStickOnTheSdksSystemTreeBoots) {
    const std::filesystem::path system =
        std::filesystem::path(AIBO_SDK_ROOT) / "OPEN_R/MS_ERS200/WCONSOLE/nomemprot/OPEN-R";
    ASSERT_TRUE(std::filesystem::is_regular_file(system / "SYSTEM/CONF/WLANDFLT.TXT"));
    ASSERT_TRUE(std::filesystem::is_regular_file(system / "SYSTEM/OBJS/TCPGW.BIN"));
    const std::filesystem::path ms = scratch / "MS";
    std::filesystem::create_directories(ms / "OPEN-R");
    std::filesystem::copy(system, ms / "OPEN-R", std::filesystem::copy_options::recursive);
    std::filesystem::copy(BuiltTree("NetEcho") / "OPEN-R/MW", ms / "OPEN-R/MW",
                          std::filesystem::copy_options::recursive |
                              std::filesystem::copy_options::overwrite_existing);
    aibo_test::RunResult r = aibo_test::RunRobot(
        ms, "--duration 0.5 --net-port-offset " + std::to_string(RandomOffset()), scratch);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("NetEcho: echoing on TCP and UDP port 7007"), std::string::npos) << r.out;
}

// The Console sample, as a person at a PC uses it: a prompt, commands, quit, and the
// console takes the next person.
TEST_F(NetTest, TheConsoleAnswersCommandsAndQuits) {
    int offset = RandomOffset();
    RobotProcess robot(BuiltTree("Console"), "--realtime --net-port-offset " + std::to_string(offset),
                       scratch, "console");
    int port = robot.HostPort("tcp", 2323);
    ASSERT_EQ(port, 2323 + offset);
    for (int person = 0; person < 2; ++person) {
        int fd = Connect(port);
        ASSERT_GE(fd, 0);
        const std::string greeting = "AIBO ERS-210 console; type help\r\naibo> ";
        EXPECT_EQ(ReadExactly(fd, greeting.size()), greeting);
        const std::string commands = "echo hello robot\r\nip\nnonsense\nquit\n";
        send(fd, commands.data(), commands.size(), 0);
        std::string all;
        char buffer[512];
        ssize_t n;
        while ((n = recv(fd, buffer, sizeof(buffer), 0)) > 0) all.append(buffer, static_cast<size_t>(n));
        close(fd);
        EXPECT_EQ(all,
                  "hello robot\r\naibo> ip 10.0.1.100\r\naibo> unknown command: nonsense "
                  "(try help)\r\naibo> bye\r\n");
    }
    EXPECT_EQ(robot.Stop(), 0) << robot.Err();
    EXPECT_NE(robot.Out().find("Console: 8 commands"), std::string::npos) << robot.Out();
}

}  // namespace
