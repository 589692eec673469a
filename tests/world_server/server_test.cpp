// Tests of the world server over loopback with the lock-step stand-in host: robots join and
// step in lock-step; a garbled, oversized or truncated frame closes only that robot's
// connection with a logged reason naming it; a robot that stops answering is dropped after
// the bound while the others go on; a robot that leaves is taken off or frozen; a bad
// handshake is refused; 32 robots joining and leaving in a loop leave no session behind; and
// an acceptor out of file descriptors backs off and logs once instead of spinning.
#include <gtest/gtest.h>

#include "descriptor_table.h"

#include <algorithm>
#include <fstream>
#include <memory>
#include <mutex>
#include <thread>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>

#include <boost/asio/connect.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/read.hpp>

#include "world/client.h"
#include "world/lockstep_host.h"
#include "world/server.h"

namespace {

using namespace std::chrono_literals;

// Long enough never to be hit by a healthy run on a loaded machine.
constexpr auto WAIT = 10s;

// A server and lock-step host running on their own thread, with the log captured.
class WorldFixture {
public:
    explicit WorldFixture(world::LockstepOptions host_options = {},
                          std::chrono::milliseconds handshake = 2000ms,
                          size_t max_write_queue_bytes = 1024 * 1024)
        : m_host(host_options) {
        world::ServerOptions options;
        options.port = 0;
        options.handshake_timeout = handshake;
        options.max_write_queue_bytes = max_write_queue_bytes;
        options.log = [this](const std::string& line) {
            std::lock_guard<std::mutex> lock(m_log_mutex);
            m_log.push_back(line);
        };
        m_server = std::make_unique<world::Server>(m_io, options, m_host);
        m_thread = std::thread([this] { m_io.run(); });
    }
    ~WorldFixture() {
        boost::asio::post(m_io, [this] { m_server->Stop(); });
        m_thread.join();
    }

    uint16_t Port() const { return m_server->Port(); }
    world::ServerStats Stats() { return m_server->StatsFromOtherThread(); }

    // The first log line holding every one of the given pieces, waiting for it a while.
    std::string FindLog(const std::vector<std::string>& pieces,
                        std::chrono::milliseconds wait = WAIT) {
        auto deadline = std::chrono::steady_clock::now() + wait;
        do {
            {
                std::lock_guard<std::mutex> lock(m_log_mutex);
                for (const std::string& line : m_log) {
                    bool all = std::all_of(pieces.begin(), pieces.end(), [&](const auto& piece) {
                        return line.find(piece) != std::string::npos;
                    });
                    if (all) return line;
                }
            }
            std::this_thread::sleep_for(5ms);
        } while (std::chrono::steady_clock::now() < deadline);
        return {};
    }
    std::string AllLog() {
        std::lock_guard<std::mutex> lock(m_log_mutex);
        std::string all;
        for (const std::string& line : m_log) all += line + "\n";
        return all;
    }

    // Waits until the server holds only this many sessions, objects included.
    bool WaitIdle(size_t sessions = 0) {
        auto deadline = std::chrono::steady_clock::now() + WAIT;
        while (std::chrono::steady_clock::now() < deadline) {
            world::ServerStats stats = Stats();
            if (stats.sessions == sessions && stats.live_session_objects == sessions) return true;
            std::this_thread::sleep_for(5ms);
        }
        return false;
    }

private:
    boost::asio::io_context m_io;
    world::LockstepHost m_host;
    std::unique_ptr<world::Server> m_server;
    std::thread m_thread;
    std::mutex m_log_mutex;
    std::vector<std::string> m_log;
};

world::Hello HelloFor(const std::string& name, world::Team team = world::Team::Red) {
    world::Hello hello;
    hello.robot_name = name;
    hello.team = team;
    return hello;
}

std::unique_ptr<world::Client> Join(WorldFixture& world, const std::string& name,
                                    world::Welcome* welcome_out = nullptr,
                                    world::Team team = world::Team::Red) {
    auto client = std::make_unique<world::Client>();
    std::optional<world::Welcome> welcome =
        client->Connect("127.0.0.1", world.Port(), HelloFor(name, team), WAIT);
    EXPECT_TRUE(welcome.has_value()) << name << ": " << client->Error();
    if (welcome && welcome_out) *welcome_out = *welcome;
    return client;
}

world::RobotTick Input(uint32_t tick, double dx = 0.0) {
    world::RobotTick input;
    input.tick = tick;
    input.dx = dx;
    input.joints = {{0, static_cast<int32_t>(tick)}};
    return input;
}

const world::OtherRobot* FindOther(const world::WorldTick& tick, uint32_t id) {
    for (const auto& other : tick.others) {
        if (other.robot_id == id) return &other;
    }
    return nullptr;
}

TEST(WorldServer, TwoRobotsStepInLockStep) {
    WorldFixture world;
    world::Welcome welcome_a;
    world::Welcome welcome_b;
    auto a = Join(world, "alpha", &welcome_a);
    auto b = Join(world, "bravo", &welcome_b, world::Team::Blue);
    ASSERT_NE(welcome_a.robot_id, welcome_b.robot_id);
    EXPECT_EQ(welcome_a.tick_us, 8000u);
    EXPECT_EQ(welcome_b.first_tick, welcome_a.first_tick);
    uint32_t first = welcome_a.first_tick;
    for (uint32_t t = first; t < first + 50; ++t) {
        ASSERT_TRUE(a->Send(Input(t, 10.0)));
        ASSERT_TRUE(b->Send(Input(t)));
        std::optional<world::WorldTick> tick_a = a->ReceiveTick(WAIT);
        std::optional<world::WorldTick> tick_b = b->ReceiveTick(WAIT);
        ASSERT_TRUE(tick_a && tick_b) << a->Error() << " / " << b->Error();
        EXPECT_EQ(tick_a->tick, t);
        EXPECT_EQ(tick_b->tick, t);
        // Red faces +x: ten millimetres forward per tick.
        EXPECT_DOUBLE_EQ(tick_a->pose.x, welcome_a.start.x + 10.0 * (t - first + 1));
        EXPECT_DOUBLE_EQ(tick_b->pose.x, welcome_b.start.x);
        const world::OtherRobot* a_seen_by_b = FindOther(*tick_b, welcome_a.robot_id);
        ASSERT_NE(a_seen_by_b, nullptr);
        EXPECT_EQ(a_seen_by_b->pose.x, tick_a->pose.x);
        ASSERT_EQ(a_seen_by_b->joints.size(), 1u);
        EXPECT_EQ(a_seen_by_b->joints[0].microrad, static_cast<int32_t>(t));
        ASSERT_EQ(tick_a->others.size(), 1u);
        EXPECT_EQ(tick_a->others[0].team, world::Team::Blue);
    }
    EXPECT_FALSE(world.FindLog({"joined as robot", "(alpha)"}).empty());
}

// A world that waits for a second robot must not answer the first alone.
TEST(WorldServer, NoTickUntilEveryRobotsInputIsIn) {
    WorldFixture world;
    world::Welcome welcome;
    auto a = Join(world, "alpha", &welcome);
    auto b = Join(world, "bravo");
    ASSERT_TRUE(a->Send(Input(welcome.first_tick)));
    EXPECT_FALSE(a->ReceiveTick(100ms).has_value());
    EXPECT_NE(a->Error().find("timed out waiting for the world"), std::string::npos) << a->Error();
    EXPECT_TRUE(a->IsConnected());
    ASSERT_TRUE(b->Send(Input(welcome.first_tick)));
    EXPECT_TRUE(a->ReceiveTick(WAIT).has_value()) << a->Error();
}

struct Garbage {
    const char* name;
    std::vector<uint8_t> bytes;
    const char* logged;
};

std::vector<Garbage> Garbages() {
    std::vector<uint8_t> truncated = world::EncodeFrame(Input(0));
    truncated[0] = 10;  // claims 10 payload bytes: a RobotTick cut short
    truncated.resize(world::FRAME_HEADER_SIZE + 10);
    return {
        {"unknown type", {3, 0, 0, 0, 200, 1, 2, 3}, "unknown message type"},
        {"oversized", {0xFF, 0xFF, 0xFF, 0x7F, 4}, "oversized frame"},
        {"truncated", truncated, "truncated payload"},
    };
}

TEST(WorldServer, GarbledFrameClosesOnlyThatRobot) {
    for (const Garbage& garbage : Garbages()) {
        SCOPED_TRACE(garbage.name);
        WorldFixture world;
        world::Welcome welcome;
        auto bad = Join(world, "garbler", &welcome);
        auto good = Join(world, "steady");
        uint32_t t = welcome.first_tick;
        for (; t < welcome.first_tick + 3; ++t) {
            ASSERT_TRUE(bad->Send(Input(t)));
            ASSERT_TRUE(good->Send(Input(t)));
            ASSERT_TRUE(bad->ReceiveTick(WAIT) && good->ReceiveTick(WAIT));
        }
        ASSERT_TRUE(bad->SendRaw(garbage.bytes));
        // The world says why before it closes.
        std::optional<world::Message> last = bad->Receive(WAIT);
        ASSERT_TRUE(last.has_value()) << bad->Error();
        ASSERT_TRUE(std::holds_alternative<world::Bye>(*last));
        EXPECT_NE(std::get<world::Bye>(*last).reason.find(garbage.logged), std::string::npos);
        EXPECT_FALSE(bad->Receive(WAIT).has_value());
        std::string line = world.FindLog({"127.0.0.1:", "(garbler)", garbage.logged});
        EXPECT_FALSE(line.empty()) << world.AllLog();
        for (uint32_t end = t + 5; t < end; ++t) {
            ASSERT_TRUE(good->Send(Input(t)));
            std::optional<world::WorldTick> tick = good->ReceiveTick(WAIT);
            ASSERT_TRUE(tick.has_value()) << good->Error();
            EXPECT_EQ(tick->tick, t);
            EXPECT_TRUE(tick->others.empty());
        }
    }
}

TEST(WorldServer, SilentRobotIsDroppedAfterTheBound) {
    world::LockstepOptions options;
    options.late_bound = 200ms;
    WorldFixture world(options);
    world::Welcome welcome;
    auto silent = Join(world, "sleeper", &welcome);
    auto good = Join(world, "steady");
    uint32_t t = welcome.first_tick;
    ASSERT_TRUE(silent->Send(Input(t)));
    ASSERT_TRUE(good->Send(Input(t)));
    ASSERT_TRUE(silent->ReceiveTick(WAIT) && good->ReceiveTick(WAIT));
    ++t;
    // The sleeper answers no more; the other robot's tick comes once the bound has passed.
    ASSERT_TRUE(good->Send(Input(t)));
    std::optional<world::WorldTick> tick = good->ReceiveTick(WAIT);
    ASSERT_TRUE(tick.has_value()) << good->Error();
    EXPECT_EQ(tick->tick, t);
    EXPECT_TRUE(tick->others.empty());
    std::string line = world.FindLog({"dropping", "127.0.0.1:", "(sleeper)", "200 ms"});
    EXPECT_FALSE(line.empty()) << world.AllLog();
    std::optional<world::Message> bye = silent->Receive(WAIT);
    ASSERT_TRUE(bye && std::holds_alternative<world::Bye>(*bye)) << silent->Error();
    EXPECT_NE(std::get<world::Bye>(*bye).reason.find("late"), std::string::npos);
    for (++t; t < welcome.first_tick + 10; ++t) {
        ASSERT_TRUE(good->Send(Input(t)));
        ASSERT_TRUE(good->ReceiveTick(WAIT).has_value()) << good->Error();
    }
}

TEST(WorldServer, RobotThatLeavesIsTakenOffOrFrozen) {
    for (bool freeze : {false, true}) {
        SCOPED_TRACE(freeze ? "frozen" : "taken off");
        world::LockstepOptions options;
        options.freeze_on_leave = freeze;
        WorldFixture world(options);
        world::Welcome welcome_gone;
        world::Welcome welcome;
        auto gone = Join(world, "crasher", &welcome_gone);
        auto good = Join(world, "steady", &welcome);
        uint32_t t = welcome.first_tick;
        ASSERT_TRUE(gone->Send(Input(t, 25.0)));
        ASSERT_TRUE(good->Send(Input(t)));
        ASSERT_TRUE(gone->ReceiveTick(WAIT) && good->ReceiveTick(WAIT));
        // Closed abruptly, as a crashed robot process would; then the other goes on.
        gone->Close();
        for (++t; t < welcome.first_tick + 6; ++t) {
            ASSERT_TRUE(good->Send(Input(t)));
            std::optional<world::WorldTick> tick = good->ReceiveTick(WAIT);
            ASSERT_TRUE(tick.has_value()) << good->Error();
            const world::OtherRobot* other = FindOther(*tick, welcome_gone.robot_id);
            if (freeze) {
                ASSERT_NE(other, nullptr);
                EXPECT_DOUBLE_EQ(other->pose.x, welcome_gone.start.x + 25.0);
            } else if (t > welcome.first_tick + 1) {
                // The tick right after the close may still have been waiting for it.
                EXPECT_EQ(other, nullptr);
            }
        }
        EXPECT_FALSE(world.FindLog({"(crasher)", "closed"}).empty()) << world.AllLog();
    }
}

TEST(WorldServer, BadHandshakesAreRefused) {
    WorldFixture world(world::LockstepOptions{}, 200ms);
    world::Client client;
    world::Hello hello = HelloFor("future");
    hello.protocol_version = world::PROTOCOL_VERSION + 1;
    EXPECT_FALSE(client.Connect("127.0.0.1", world.Port(), hello, WAIT).has_value());
    EXPECT_NE(client.Error().find("protocol version"), std::string::npos) << client.Error();

    hello = HelloFor("puppy");
    hello.model = "ERS-7";
    EXPECT_FALSE(client.Connect("127.0.0.1", world.Port(), hello, WAIT).has_value());
    EXPECT_NE(client.Error().find("ERS-7"), std::string::npos) << client.Error();

    // A connection that never says Hello is closed after the handshake timeout.
    boost::asio::io_context io;
    boost::asio::ip::tcp::socket mute(io);
    mute.connect({boost::asio::ip::make_address("127.0.0.1"), world.Port()});
    std::array<uint8_t, 16> buffer{};
    boost::system::error_code ec;
    boost::asio::read(mute, boost::asio::buffer(buffer), ec);
    EXPECT_EQ(ec, boost::asio::error::eof);
    EXPECT_FALSE(world.FindLog({"no Hello within the handshake timeout"}).empty());
    EXPECT_TRUE(world.WaitIdle());
}

// A robot that sends its inputs but never reads its ticks makes the world's answers pile up;
// past the write-queue bound the world closes it rather than hold them all.
TEST(WorldServer, RobotThatNeverReadsIsClosedAtTheQueueBound) {
    constexpr size_t QUEUE_BOUND = 16 * 1024;
    WorldFixture world(world::LockstepOptions{}, 2000ms, QUEUE_BOUND);
    world::Welcome welcome;
    auto hoarder = Join(world, "hoarder", &welcome);
    // Far more answers than the kernel's socket buffers hold on loopback.
    bool sending = true;
    for (uint32_t t = welcome.first_tick; sending && t < welcome.first_tick + 2000000; ++t) {
        sending = hoarder->Send(Input(t));
        if (t % 1024 == 0 && !world.FindLog({"(hoarder) closed: not reading"}, 0ms).empty()) {
            break;
        }
    }
    EXPECT_FALSE(world.FindLog({"127.0.0.1:", "(hoarder) closed: not reading"}).empty())
        << world.AllLog();
    hoarder->Close();
    EXPECT_TRUE(world.WaitIdle());
    EXPECT_EQ(world.Stats().buffered_bytes, 0u);
}

// The bytes the process holds, for the record of the loop below (not asserted: allocators
// keep freed memory).
long ResidentKiB() {
    std::ifstream status("/proc/self/status");
    std::string key;
    while (status >> key) {
        if (key == "VmRSS:") {
            long kib = 0;
            status >> kib;
            return kib;
        }
        status.ignore(1 << 10, '\n');
    }
    return -1;
}

// Rounds of 32 robots joining, stepping and leaving (half with Bye, half abruptly) beside
// one robot that stays throughout: it keeps stepping, sees the field empty after each
// round, and the server ends each round holding its session alone.
TEST(WorldServer, ThirtyTwoRobotsJoinAndLeaveInALoop) {
    WorldFixture world;
    constexpr int ROBOTS = 32;
    constexpr int ROUNDS = 10;
    world::Welcome steady_welcome;
    auto steady = Join(world, "steady", &steady_welcome);
    uint32_t t = steady_welcome.first_tick;
    long resident_before = 0;
    size_t peak_buffered = 0;
    for (int round = 0; round < ROUNDS; ++round) {
        std::vector<std::unique_ptr<world::Client>> clients;
        for (int i = 0; i < ROBOTS; ++i) {
            world::Welcome welcome;
            clients.push_back(Join(world, "r" + std::to_string(round) + "-" + std::to_string(i),
                                   &welcome, i % 2 ? world::Team::Blue : world::Team::Red));
            ASSERT_TRUE(clients.back()->IsConnected());
            // Nobody has sent the open tick yet: every newcomer is asked for it.
            ASSERT_EQ(welcome.first_tick, t);
        }
        clients.push_back(std::move(steady));
        for (uint32_t end = t + 3; t < end; ++t) {
            for (auto& client : clients) ASSERT_TRUE(client->Send(Input(t)));
            for (auto& client : clients) {
                std::optional<world::WorldTick> tick = client->ReceiveTick(WAIT);
                ASSERT_TRUE(tick.has_value()) << client->Error();
                EXPECT_EQ(tick->tick, t);
                EXPECT_EQ(tick->others.size(), size_t{ROBOTS});
            }
        }
        peak_buffered = std::max(peak_buffered, world.Stats().buffered_bytes);
        steady = std::move(clients.back());
        clients.pop_back();
        for (int i = 0; i < ROBOTS; ++i) {
            if (i % 2) {
                clients[i]->Leave("round over");
            } else {
                clients[i]->Close();
            }
        }
        clients.clear();
        // The world steps once the leavers are gone, and the steady robot is alone.
        ASSERT_TRUE(steady->Send(Input(t)));
        std::optional<world::WorldTick> tick = steady->ReceiveTick(WAIT);
        ASSERT_TRUE(tick.has_value()) << steady->Error();
        EXPECT_EQ(tick->tick, t);
        EXPECT_TRUE(tick->others.empty());
        ++t;
        ASSERT_TRUE(world.WaitIdle(1)) << "round " << round;
        if (round == 0) resident_before = ResidentKiB();
    }
    world::ServerStats stats = world.Stats();
    EXPECT_EQ(stats.joined, 1u);
    EXPECT_EQ(stats.accepted_total, uint64_t{ROBOTS * ROUNDS + 1});
    steady->Leave("done");
    ASSERT_TRUE(world.WaitIdle());
    stats = world.Stats();
    EXPECT_EQ(stats.sessions, 0u);
    EXPECT_EQ(stats.joined, 0u);
    EXPECT_EQ(stats.live_session_objects, 0u);
    EXPECT_EQ(stats.buffered_bytes, 0u);
    // Only the frames of one tick can be pending: far below a megabyte.
    EXPECT_LT(peak_buffered, size_t{64 * 1024});
    ::testing::Test::RecordProperty("resident_kib_after_round_1", std::to_string(resident_before));
    ::testing::Test::RecordProperty("resident_kib_after_last", std::to_string(ResidentKiB()));
}

TEST(WorldServer, OutOfDescriptorsTheAcceptorBacksOffAndLogsOnce) {
    WorldFixture world;
    // The client's socket is made while descriptors are left; its connection then waits in
    // the listen backlog, which the acceptor cannot take while the table is full.
    const int client = socket(AF_INET, SOCK_STREAM, 0);
    ASSERT_GE(client, 0);
    aibo_test::FullDescriptorTable table;
    ASSERT_TRUE(table.Full());
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(world.Port());
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(connect(client, reinterpret_cast<sockaddr*>(&address), sizeof(address)), 0);
    // Every accept fails while the table is full; a spinning loop logged thousands of lines.
    ASSERT_FALSE(world.FindLog({"accept failed: Too many open files", "retrying"}).empty());
    std::this_thread::sleep_for(600ms);
    const std::string log = world.AllLog();
    table.Release();
    size_t reports = 0;
    for (size_t at = log.find("accept failed"); at != std::string::npos;
         at = log.find("accept failed", at + 1)) {
        ++reports;
    }
    EXPECT_EQ(reports, 1u) << log;
    // With descriptors back, the waiting connection is taken.
    const auto deadline = std::chrono::steady_clock::now() + WAIT;
    while (world.Stats().accepted_total == 0 && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(5ms);
    }
    EXPECT_EQ(world.Stats().accepted_total, 1u);
    close(client);
}

}  // namespace
