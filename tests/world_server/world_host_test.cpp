// Tests of the world host (SimulationHost) behind the server, over loopback with fake robots:
// two robots that walk into each other stop; a paw moving into the ball kicks it; pause holds
// the world and a single step steps once; PlaceRobot and PlaceBall move things (and refuse a
// pose in a wall); nothing steps before the robots waited for are in; a robot that leaves is
// taken off or frozen; a late robot is dropped with a log line naming it while the other goes
// on; the slot of a robot that left is used again; the same seed and inputs give the same
// final HashWorldState, another seed another; the
// summary names every robot; the monitor's camera view asks a robot once until it answers,
// keeps its latest image and serves those bytes, ignores stale or empty answers, and forgets
// a robot that left. Hostile robots: a RobotTick no ERS-210 could send (13089 joints, a joint
// id the model lacks, a joint twice, a move of 100 m, a contact point far off) closes that one
// robot with a log line naming it, and the other robot goes on; a name that could break a log
// line, or another robot's name, is refused at the Hello. A robot's CPU report (--cpu) reaches
// the monitor's snapshot beside that robot only, and the summary keeps its last one after it
// left.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <future>
#include <memory>
#include <mutex>
#include <thread>

#include <boost/asio/post.hpp>
#include <nlohmann/json.hpp>

#include "world/client.h"
#include "world/monitor.h"
#include "world/server.h"
#include "world/world_host.h"

namespace {

using namespace std::chrono_literals;

constexpr auto WAIT = 10s;

// A server and the world host on their own thread, with the log captured.
class HostFixture {
public:
    explicit HostFixture(world::SimulationOptions options = {}) : m_host(std::move(options)) {
        world::ServerOptions server_options;
        server_options.port = 0;
        server_options.log = [this](const std::string& line) {
            std::lock_guard<std::mutex> lock(m_log_mutex);
            m_log.push_back(line);
        };
        m_server = std::make_unique<world::Server>(m_io, server_options, m_host);
        m_thread = std::thread([this] { m_io.run(); });
    }
    ~HostFixture() {
        boost::asio::post(m_io, [this] { m_server->Stop(); });
        m_thread.join();
    }

    uint16_t Port() const { return m_server->Port(); }

    // Runs f on the io_context thread, where the host lives, and returns what it returns.
    template <typename F>
    auto OnWorld(F f) -> decltype(f(std::declval<world::SimulationHost&>())) {
        using R = decltype(f(std::declval<world::SimulationHost&>()));
        std::promise<R> promise;
        boost::asio::post(m_io, [&] {
            if constexpr (std::is_void_v<R>) {
                f(m_host);
                promise.set_value();
            } else {
                promise.set_value(f(m_host));
            }
        });
        return promise.get_future().get();
    }

    std::string FindLog(const std::vector<std::string>& pieces) {
        auto deadline = std::chrono::steady_clock::now() + WAIT;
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

private:
    boost::asio::io_context m_io;
    world::SimulationHost m_host;
    std::unique_ptr<world::Server> m_server;
    std::thread m_thread;
    std::mutex m_log_mutex;
    std::vector<std::string> m_log;
};

struct FakeRobot {
    std::unique_ptr<world::Client> client = std::make_unique<world::Client>();
    world::Welcome welcome;
    uint32_t tick = 0;
    world::Pose pose;
};

FakeRobot Join(HostFixture& world, const std::string& name, world::Team team = world::Team::Red) {
    FakeRobot robot;
    world::Hello hello;
    hello.robot_name = name;
    hello.team = team;
    std::optional<world::Welcome> welcome =
        robot.client->Connect("127.0.0.1", world.Port(), hello, WAIT);
    EXPECT_TRUE(welcome.has_value()) << name << ": " << robot.client->Error();
    if (welcome) {
        robot.welcome = *welcome;
        robot.tick = welcome->first_tick;
        robot.pose = welcome->start;
    }
    return robot;
}

world::RobotTick Walk(uint32_t tick, double dx) {
    world::RobotTick input;
    input.tick = tick;
    input.dx = dx;
    return input;
}

// Every robot sends its input for its tick, then every robot reads the world's answer.
std::vector<world::WorldTick> Round(std::vector<FakeRobot*> robots,
                                    const std::vector<world::RobotTick>& inputs) {
    for (size_t i = 0; i < robots.size(); ++i) {
        world::RobotTick input = inputs[i];
        input.tick = robots[i]->tick;
        EXPECT_TRUE(robots[i]->client->Send(input)) << robots[i]->client->Error();
    }
    std::vector<world::WorldTick> out;
    for (FakeRobot* robot : robots) {
        std::optional<world::WorldTick> tick = robot->client->ReceiveTick(WAIT);
        EXPECT_TRUE(tick.has_value()) << robot->client->Error();
        if (!tick) return out;
        EXPECT_EQ(tick->tick, robot->tick);
        robot->tick = tick->tick + 1;
        robot->pose = tick->pose;
        out.push_back(*tick);
    }
    return out;
}

world::SimulationOptions Placed(std::map<std::string, world::Pose> placements) {
    world::SimulationOptions options;
    options.placements = std::move(placements);
    return options;
}

TEST(WorldHost, KickOffSlotsByTeamAndJoinOrder) {
    HostFixture world;
    FakeRobot red0 = Join(world, "r0");
    FakeRobot blue0 = Join(world, "b0", world::Team::Blue);
    FakeRobot red1 = Join(world, "r1");
    EXPECT_LT(red0.welcome.start.x, 0.0);
    EXPECT_DOUBLE_EQ(red0.welcome.start.heading, 0.0);
    EXPECT_GT(blue0.welcome.start.x, 0.0);
    EXPECT_NEAR(blue0.welcome.start.heading, M_PI, 1e-12);
    EXPECT_NE(red1.welcome.start.y, red0.welcome.start.y);
    EXPECT_EQ(red0.welcome.start.x, world::KickOffPose(world::Team::Red, 0).x);
    EXPECT_EQ(red1.welcome.start.y, world::KickOffPose(world::Team::Red, 1).y);
}

// Every robot's camera draws the world's field: the Welcome carries it, whole.
TEST(WorldHost, TheWelcomeCarriesTheWorldsField) {
    world::SimulationOptions options;
    options.field.goal_width = 800.0;
    options.field.beacon_x = 1200.0;
    HostFixture world(options);
    FakeRobot robot = Join(world, "r0");
    const world::FieldLoad field = world::ParseFieldSpec(robot.welcome.field, "welcome");
    ASSERT_TRUE(field.ok()) << robot.welcome.field;
    EXPECT_EQ(field.spec.goal_width, 800.0);
    EXPECT_EQ(field.spec.beacon_x, 1200.0);
    EXPECT_EQ(world::DumpFieldSpec(field.spec), world::DumpFieldSpec(options.field));
}

TEST(WorldHost, TheSlotOfARobotThatLeftIsUsedAgain) {
    HostFixture world;
    FakeRobot stays = Join(world, "stays");
    // Robots come and go; each newcomer takes the free slot, never one past the side line.
    for (int i = 0; i < 20; ++i) {
        FakeRobot visitor = Join(world, "visitor" + std::to_string(i));
        EXPECT_EQ(visitor.welcome.start.x, world::KickOffPose(world::Team::Red, 1).x);
        EXPECT_EQ(visitor.welcome.start.y, world::KickOffPose(world::Team::Red, 1).y);
        visitor.client->Leave("done");
        const std::string name = "visitor" + std::to_string(i);
        ASSERT_FALSE(world.FindLog({name, "taken off the field"}).empty());
    }
}

TEST(WorldHost, TwoRobotsWalkIntoEachOtherAndStop) {
    HostFixture world(Placed({{"a", {-400.0, 0.0, 0.0}}, {"b", {400.0, 0.0, M_PI}}}));
    FakeRobot a = Join(world, "a");
    FakeRobot b = Join(world, "b", world::Team::Blue);
    ASSERT_DOUBLE_EQ(a.pose.x, -400.0);
    std::vector<double> gaps;
    for (int i = 0; i < 200; ++i) {
        auto ticks = Round({&a, &b}, {Walk(0, 3.0), Walk(0, 3.0)});
        ASSERT_EQ(ticks.size(), 2u);
        gaps.push_back(b.pose.x - a.pose.x);
        // Each sees the other where the world has it.
        ASSERT_EQ(ticks[0].others.size(), 1u);
        EXPECT_DOUBLE_EQ(ticks[0].others[0].pose.x, b.pose.x);
    }
    // They walked towards each other, then stopped at contact: bodies 289 mm long.
    EXPECT_GT(a.pose.x, -400.0 + 100.0);
    EXPECT_LT(b.pose.x, 400.0 - 100.0);
    EXPECT_GE(gaps.back(), world::ERS210_BODY_LENGTH - 1e-9);
    EXPECT_LT(gaps.back(), world::ERS210_BODY_LENGTH + 6.0 + 1e-9);
    EXPECT_DOUBLE_EQ(gaps[150], gaps.back());
    const world::WorldState state = world.OnWorld([](auto& h) { return h.Snapshot(); });
    ASSERT_EQ(state.robots.size(), 2u);
    EXPECT_TRUE(state.robots[0].blocked);
}

TEST(WorldHost, APawMovingIntoTheBallKicksIt) {
    world::SimulationOptions options = Placed({{"kicker", {-200.0, 0.0, 0.0}}});
    options.seed = 7;
    HostFixture world(options);
    FakeRobot kicker = Join(world, "kicker");
    world::WireBall ball;
    for (int i = 0; i < 30; ++i) {
        world::RobotTick input;
        if (i == 0) {
            // A paw 50 mm behind the ball's centre, swinging forward at 1 m/s.
            world::WireContact paw;
            paw.x = -50.0;
            paw.y = 0.0;
            paw.z = 20.0;
            paw.vx = 1000.0;
            input.contacts.push_back(paw);
        }
        auto ticks = Round({&kicker}, {input});
        ASSERT_EQ(ticks.size(), 1u);
        ball = ticks[0].ball;
    }
    EXPECT_GT(ball.x, 100.0);
    EXPECT_NEAR(ball.y, 0.0, 0.2 * ball.x);
    const auto records = world.OnWorld([](auto& h) { return h.Records(); });
    ASSERT_EQ(records.size(), 1u);
    EXPECT_EQ(records[0].ball_touches, 1u);
}

TEST(WorldHost, PauseHoldsTheWorldAndStepOnceStepsOne) {
    HostFixture world;
    FakeRobot a = Join(world, "a");
    FakeRobot b = Join(world, "b");
    Round({&a, &b}, {Walk(0, 1.0), Walk(0, 1.0)});
    world.OnWorld([](auto& h) { h.SetPaused(true); });
    const uint64_t held = world.OnWorld([](auto& h) { return h.CurrentTick(); });
    ASSERT_TRUE(a.client->Send(Walk(a.tick, 1.0)));
    ASSERT_TRUE(b.client->Send(Walk(b.tick, 1.0)));
    EXPECT_FALSE(a.client->ReceiveTick(300ms).has_value());
    EXPECT_EQ(world.OnWorld([](auto& h) { return h.CurrentTick(); }), held);
    EXPECT_TRUE(world.OnWorld([](auto& h) { return h.Paused(); }));
    // One step while paused: both get that tick, and the world holds again.
    world.OnWorld([](auto& h) { h.StepOnce(); });
    for (FakeRobot* robot : {&a, &b}) {
        auto tick = robot->client->ReceiveTick(WAIT);
        ASSERT_TRUE(tick.has_value());
        EXPECT_EQ(tick->tick, robot->tick);
        robot->tick = tick->tick + 1;
    }
    ASSERT_TRUE(a.client->Send(Walk(a.tick, 1.0)));
    ASSERT_TRUE(b.client->Send(Walk(b.tick, 1.0)));
    EXPECT_FALSE(a.client->ReceiveTick(300ms).has_value());
    world.OnWorld([](auto& h) { h.SetPaused(false); });
    for (FakeRobot* robot : {&a, &b}) {
        auto tick = robot->client->ReceiveTick(WAIT);
        ASSERT_TRUE(tick.has_value()) << robot->client->Error();
        EXPECT_EQ(tick->tick, robot->tick);
        robot->tick = tick->tick + 1;
    }
    EXPECT_EQ(world.OnWorld([](auto& h) { return h.CurrentTick(); }), held + 2);
}

TEST(WorldHost, NothingStepsUntilTheRobotsWaitedForHaveJoined) {
    world::SimulationOptions options;
    options.wait_for_robots = 2;
    HostFixture world(options);
    FakeRobot a = Join(world, "a");
    ASSERT_TRUE(a.client->Send(Walk(a.tick, 1.0)));
    EXPECT_FALSE(a.client->ReceiveTick(300ms).has_value());
    FakeRobot b = Join(world, "b");
    ASSERT_TRUE(b.client->Send(Walk(b.tick, 1.0)));
    for (FakeRobot* robot : {&a, &b}) {
        auto tick = robot->client->ReceiveTick(WAIT);
        ASSERT_TRUE(tick.has_value()) << robot->client->Error();
        EXPECT_EQ(tick->tick, 0u);
    }
}

TEST(WorldHost, PlaceRobotAndBallMoveThemAndAPoseInAWallIsRefused) {
    HostFixture world;
    FakeRobot a = Join(world, "a");
    const int id = static_cast<int>(a.welcome.robot_id);
    EXPECT_TRUE(world.OnWorld([id](auto& h) { return h.PlaceRobot(id, 500.0, 400.0, 1.0); }));
    EXPECT_FALSE(world.OnWorld([id](auto& h) { return h.PlaceRobot(id, 2500.0, 0.0, 0.0); }));
    EXPECT_FALSE(world.OnWorld([id](auto& h) { return h.PlaceRobot(id + 99, 0.0, 0.0, 0.0); }));
    EXPECT_TRUE(world.OnWorld([](auto& h) { return h.PlaceBall(-300.0, 200.0); }));
    EXPECT_FALSE(world.OnWorld([](auto& h) { return h.PlaceBall(0.0, 1600.0); }));
    // The reasons the monitor shows: a body through the end wall, the ball in a goal.
    EXPECT_FALSE(world.OnWorld([id](auto& h) { return h.PlaceRobot(id, 2250.0, 1000.0, 0.0); }));
    EXPECT_NE(world.OnWorld([](auto& h) { return h.PlaceRefusal(); }).find("overlaps a wall"),
              std::string::npos);
    EXPECT_FALSE(world.OnWorld([](auto& h) { return h.PlaceBall(2250.0, 0.0); }));
    EXPECT_NE(world.OnWorld([](auto& h) { return h.PlaceRefusal(); }).find("in a goal"),
              std::string::npos);
    auto ticks = Round({&a}, {world::RobotTick{}});
    ASSERT_EQ(ticks.size(), 1u);
    EXPECT_DOUBLE_EQ(ticks[0].pose.x, 500.0);
    EXPECT_DOUBLE_EQ(ticks[0].pose.y, 400.0);
    EXPECT_DOUBLE_EQ(ticks[0].pose.heading, 1.0);
    EXPECT_DOUBLE_EQ(ticks[0].ball.x, -300.0);
    EXPECT_DOUBLE_EQ(ticks[0].ball.y, 200.0);
}

TEST(WorldHost, ALeavingRobotIsTakenOff) {
    HostFixture world;
    FakeRobot a = Join(world, "a");
    FakeRobot b = Join(world, "b");
    Round({&a, &b}, {Walk(0, 1.0), Walk(0, 1.0)});
    a.client->Close();
    EXPECT_FALSE(world.FindLog({"robot 1 a left", "taken off"}).empty());
    for (int i = 0; i < 5; ++i) {
        auto ticks = Round({&b}, {Walk(0, 1.0)});
        ASSERT_EQ(ticks.size(), 1u);
        EXPECT_TRUE(ticks[0].others.empty());
    }
    const auto records = world.OnWorld([](auto& h) { return h.Records(); });
    ASSERT_EQ(records.size(), 2u);
    EXPECT_TRUE(records[0].left);
    EXPECT_FALSE(records[1].left);
}

TEST(WorldHost, ALeavingRobotIsFrozenWithFreezeOnLeave) {
    world::SimulationOptions options;
    options.freeze_on_leave = true;
    HostFixture world(options);
    FakeRobot a = Join(world, "a");
    FakeRobot b = Join(world, "b");
    Round({&a, &b}, {Walk(0, 2.0), Walk(0, 2.0)});
    const world::Pose left_at = a.pose;
    a.client->Close();
    EXPECT_FALSE(world.FindLog({"robot 1 a left", "frozen"}).empty());
    for (int i = 0; i < 5; ++i) {
        auto ticks = Round({&b}, {Walk(0, 1.0)});
        ASSERT_EQ(ticks.size(), 1u);
        ASSERT_EQ(ticks[0].others.size(), 1u);
        EXPECT_DOUBLE_EQ(ticks[0].others[0].pose.x, left_at.x);
    }
}

TEST(WorldHost, ALateRobotIsDroppedAndTheOtherGoesOn) {
    world::SimulationOptions options;
    options.late_bound = 200ms;
    HostFixture world(options);
    FakeRobot a = Join(world, "a");
    FakeRobot sleeper = Join(world, "sleeper");
    Round({&a, &sleeper}, {Walk(0, 1.0), Walk(0, 1.0)});
    // The sleeper sends nothing more: the world waits the bound, drops it, steps on.
    ASSERT_TRUE(a.client->Send(Walk(a.tick, 1.0)));
    auto tick = a.client->ReceiveTick(WAIT);
    ASSERT_TRUE(tick.has_value()) << a.client->Error();
    EXPECT_FALSE(world.FindLog({"dropping", "(sleeper)", "late"}).empty());
    a.tick = tick->tick + 1;
    for (int i = 0; i < 5; ++i) EXPECT_EQ(Round({&a}, {Walk(0, 1.0)}).size(), 1u);
    EXPECT_EQ(world.OnWorld([](auto& h) { return h.DroppedLate(); }), 1u);
    EXPECT_FALSE(sleeper.client->ReceiveTick(WAIT).has_value());
}

// Two robots, one kicking the ball at every tick its paw reaches it, for 300 ticks; the
// world's hash at the end.
uint64_t ScriptedMatch(uint64_t seed, std::string* summary = nullptr) {
    world::SimulationOptions options =
        Placed({{"a", {-150.0, 0.0, 0.0}}, {"b", {600.0, 300.0, M_PI}}});
    options.seed = seed;
    HostFixture world(options);
    FakeRobot a = Join(world, "a");
    FakeRobot b = Join(world, "b", world::Team::Blue);
    world::WireBall ball{0.0, 0.0, 42.0, 42.0};
    for (int i = 0; i < 300; ++i) {
        world::RobotTick ia = Walk(0, 2.0);
        world::WireContact paw;
        const double c = std::cos(a.pose.heading);
        const double s = std::sin(a.pose.heading);
        paw.x = a.pose.x + 2.0 * c + 130.0 * c;
        paw.y = a.pose.y + 2.0 * s + 130.0 * s;
        paw.z = 20.0;
        paw.vx = 800.0 * c;
        paw.vy = 800.0 * s;
        ia.contacts.push_back(paw);
        world::RobotTick ib = Walk(0, 1.0);
        ib.dtheta = 0.01;
        auto ticks = Round({&a, &b}, {ia, ib});
        if (ticks.size() != 2) return 0;
        ball = ticks[0].ball;
    }
    if (summary) *summary = world.OnWorld([](auto& h) { return h.SummaryJson(); });
    return world.OnWorld([](auto& h) { return world::HashWorldState(h.Snapshot()); });
}

TEST(WorldHost, SameSeedAndInputsGiveTheSameWorld) {
    std::string summary;
    const uint64_t first = ScriptedMatch(42, &summary);
    EXPECT_EQ(ScriptedMatch(42), first);
    // The kicks draw from the seeded generator, so another seed gives another world.
    EXPECT_NE(ScriptedMatch(43), first);
    EXPECT_NE(summary.find("\"name\": \"a\""), std::string::npos) << summary;
    EXPECT_NE(summary.find("\"team\": \"blue\""), std::string::npos) << summary;
    EXPECT_NE(summary.find("\"ticks\": 300"), std::string::npos) << summary;
}

TEST(WorldHost, InRealTimeATickTheWorldHasNotReachedClosesTheRobot) {
    world::SimulationOptions options;
    options.realtime = true;
    HostFixture world(options);
    FakeRobot a = Join(world, "a");
    // The world may have stepped before the robot joined: its count starts at its Welcome.
    const std::string ahead = "RobotTick: tick " + std::to_string(a.tick + 1000000) + " after";
    ASSERT_TRUE(a.client->Send(Walk(a.tick + 1000000, 1.0)));
    std::optional<world::WorldTick> tick;
    do {
        tick = a.client->ReceiveTick(WAIT);
    } while (tick);
    EXPECT_NE(a.client->Error().find(ahead), std::string::npos) << a.client->Error();
    EXPECT_FALSE(world.FindLog({"(a)", "closed", ahead}).empty());
}

TEST(WorldHost, RealTimeStepsWithoutWaitingAndReusesTheLastInput) {
    world::SimulationOptions options = Placed({{"a", {0.0, 0.0, 0.0}}});
    options.realtime = true;
    HostFixture world(options);
    FakeRobot a = Join(world, "a");
    ASSERT_TRUE(a.client->Send(Walk(a.tick, 1.0)));
    // It sends nothing more, yet the world ticks on and its input moves it every tick.
    uint32_t last = 0;
    world::Pose pose;
    for (int i = 0; i < 20; ++i) {
        auto tick = a.client->ReceiveTick(WAIT);
        ASSERT_TRUE(tick.has_value()) << a.client->Error();
        last = tick->tick;
        pose = tick->pose;
    }
    EXPECT_GE(last, 19u);
    // Ticks before its first input came moved it nothing; every one since, 1 mm.
    EXPECT_GE(pose.x, 19.0);
    EXPECT_LE(pose.x, static_cast<double>(last) + 1.0 + 1e-9);
}

// Sends the robot's tick and reads every message up to its WorldTick; returns the
// CameraRequests met on the way.
std::vector<world::CameraRequest> RoundCountingRequests(FakeRobot& robot) {
    EXPECT_TRUE(robot.client->Send(Walk(robot.tick, 0.0))) << robot.client->Error();
    std::vector<world::CameraRequest> requests;
    while (std::optional<world::Message> message = robot.client->Receive(WAIT)) {
        if (auto* request = std::get_if<world::CameraRequest>(&*message)) {
            requests.push_back(*request);
            continue;
        }
        auto* tick = std::get_if<world::WorldTick>(&*message);
        EXPECT_NE(tick, nullptr) << world::TypeName(static_cast<uint8_t>(world::TypeOf(*message)));
        if (tick) robot.tick = tick->tick + 1;
        break;
    }
    return requests;
}

std::optional<std::string> WaitForCamera(HostFixture& world, int id, const std::string& want) {
    auto deadline = std::chrono::steady_clock::now() + WAIT;
    std::optional<std::string> png;
    do {
        png = world.OnWorld([id](world::SimulationHost& host) { return host.CameraPng(id); });
        if (png == want) return png;
        std::this_thread::sleep_for(5ms);
    } while (std::chrono::steady_clock::now() < deadline);
    return png;
}

TEST(WorldHost, CameraPngAsksTheRobotOnceAndServesItsAnswer) {
    HostFixture world;
    FakeRobot robot = Join(world, "watcher");
    const int id = static_cast<int>(robot.welcome.robot_id);
    auto ask = [&] {
        return world.OnWorld([id](world::SimulationHost& h) { return h.CameraPng(id); });
    };
    EXPECT_FALSE(ask().has_value());
    // Asked again before an answer: still one request on the wire.
    EXPECT_FALSE(ask().has_value());
    std::vector<world::CameraRequest> requests = RoundCountingRequests(robot);
    ASSERT_EQ(requests.size(), 1u);

    // A stale answer and an empty one are not kept.
    ASSERT_TRUE(robot.client->Send(world::CameraImage{requests[0].request_id + 100, 1, "stale"}));
    ASSERT_TRUE(robot.client->Send(world::CameraImage{requests[0].request_id, 1, ""}));
    EXPECT_TRUE(RoundCountingRequests(robot).empty());
    EXPECT_FALSE(ask().has_value());

    // The empty answer closed the request, so that call asked again; ReceiveTick keeps the
    // request aside and the lock-step goes on.
    world::RobotTick input = Walk(robot.tick, 0.0);
    ASSERT_TRUE(robot.client->Send(input));
    std::optional<world::WorldTick> tick = robot.client->ReceiveTick(WAIT);
    ASSERT_TRUE(tick.has_value()) << robot.client->Error();
    EXPECT_EQ(tick->tick, robot.tick);
    robot.tick = tick->tick + 1;
    std::optional<world::CameraRequest> request = robot.client->TakeCameraRequest();
    ASSERT_TRUE(request.has_value());
    EXPECT_NE(request->request_id, requests[0].request_id);
    EXPECT_FALSE(robot.client->TakeCameraRequest().has_value());

    const std::string png("\x89PNG\r\n\x1a\n-the-panel", 18);
    ASSERT_TRUE(robot.client->Send(world::CameraImage{request->request_id, tick->tick, png}));
    EXPECT_EQ(WaitForCamera(world, id, png), png);

    // Gone: nothing is served for it once the world saw it leave.
    robot.client->Leave("done");
    ASSERT_FALSE(world.FindLog({"watcher", "left"}).empty());
    EXPECT_FALSE(ask().has_value());
}

struct HostileTick {
    const char* what;
    world::RobotTick tick;
    const char* logged;
};

std::vector<HostileTick> HostileTicks() {
    std::vector<HostileTick> out;
    world::RobotTick many;
    for (int i = 0; i < 13089; ++i) many.joints.push_back({static_cast<uint8_t>(i % 15), 0});
    out.push_back({"13089 joints", many, "13089 joints, the ERS-210 has 15"});
    world::RobotTick unknown;
    unknown.joints.push_back({200, 0});
    out.push_back({"joint id 200", unknown, "joint id 200"});
    world::RobotTick twice;
    twice.joints = {{3, 0}, {3, 1000}};
    out.push_back({"a joint twice", twice, "joint id 3 twice"});
    world::RobotTick far;
    far.dx = 100000.0;
    out.push_back({"dx 100000", far, "a move of 100000"});
    world::RobotTick reach;
    reach.contacts.push_back(world::WireContact{0.0, 0.0, 0.0, 0.0, 0.0});
    out.push_back({"a paw at the centre spot, a metre away", reach, "contact point"});
    return out;
}

TEST(WorldHost, AnImpossibleRobotTickClosesOnlyThatRobot) {
    for (const HostileTick& hostile : HostileTicks()) {
        SCOPED_TRACE(hostile.what);
        HostFixture world;
        FakeRobot steady = Join(world, "steady");
        FakeRobot bad = Join(world, "hostile", world::Team::Blue);
        // The frame itself is legal: under the 64 KiB limit, every value finite.
        world::RobotTick tick = hostile.tick;
        tick.tick = bad.tick;
        const std::vector<uint8_t> frame = world::EncodeFrame(tick);
        ASSERT_LE(frame.size(), world::FRAME_HEADER_SIZE + world::MAX_PAYLOAD_SIZE);
        ASSERT_TRUE(bad.client->SendRaw(frame));
        EXPECT_FALSE(bad.client->ReceiveTick(WAIT).has_value());
        EXPECT_NE(bad.client->Error().find(hostile.logged), std::string::npos)
            << bad.client->Error();
        EXPECT_FALSE(world.FindLog({"127.0.0.1:", "(hostile)", "closed", hostile.logged}).empty());
        // The other robot plays on alone, and sees nothing of the hostile one.
        for (int i = 0; i < 3; ++i) {
            auto ticks = Round({&steady}, {Walk(0, 1.0)});
            ASSERT_EQ(ticks.size(), 1u);
            EXPECT_TRUE(ticks[0].others.empty());
        }
    }
}

TEST(WorldHost, ANameThatCouldBreakALogLineOrIsTakenIsRefused) {
    HostFixture world;
    FakeRobot first = Join(world, "red1");
    for (const std::string& name : {std::string("evil\nscore red 9 blue 0"), std::string("a b"),
                                    std::string("red1")}) {
        SCOPED_TRACE(name);
        world::Client client;
        world::Hello hello;
        hello.robot_name = name;
        EXPECT_FALSE(client.Connect("127.0.0.1", world.Port(), hello, WAIT).has_value());
        EXPECT_NE(client.Error().find("name"), std::string::npos) << client.Error();
    }
    // The refused ones never reached the field.
    EXPECT_EQ(world.OnWorld([](auto& h) { return h.Snapshot(); }).robots.size(), 1u);
}

}  // namespace

// The radio's link model: what a robot sends beyond its bandwidth waits in its card's queue
// and leaves it as the bandwidth allows, oldest first; what finds the queue full is lost.
TEST(WorldHostRadio, BeyondItsBandwidthARobotsDatagramsQueueAndAFullQueueLosesThem) {
    world::SimulationOptions options;
    world::FieldSpec& f = options.field;
    f.radio_latency_ms = 0;
    f.radio_jitter_ms = 0;
    f.radio_loss = 0;
    // One 1000-byte datagram (8496 bits with its headers) a tick of 8 ms.
    f.radio_bandwidth_kbps = 8496.0 / 8.0;
    f.radio_queue = 10;
    HostFixture world(options);
    FakeRobot a = Join(world, "a");
    FakeRobot b = Join(world, "b");
    for (int i = 0; i < 30; ++i) {
        world::RadioPacket p;
        p.tick = a.tick;
        p.src_address = 0x0a000101;
        p.src_port = 5000;
        p.dst_address = world::RADIO_BROADCAST;
        p.dst_port = 5000;
        p.payload = std::string(1000, static_cast<char>('A' + i));
        ASSERT_TRUE(a.client->Send(world::Message{p}));
    }
    std::vector<std::string> heard;
    std::vector<size_t> per_tick;
    for (int tick = 0; tick < 20; ++tick) {
        Round({&a, &b}, {Walk(0, 0), Walk(0, 0)});
        std::vector<world::RadioPacket> got = b.client->TakeRadio();
        per_tick.push_back(got.size());
        for (const world::RadioPacket& p : got) heard.push_back(p.payload.substr(0, 1));
    }
    // The first on the air at once, the next ten from the queue, in order, one a tick; the
    // other nineteen found the queue full.
    ASSERT_EQ(heard.size(), 11u);
    for (int i = 0; i < 11; ++i) EXPECT_EQ(heard[i], std::string(1, static_cast<char>('A' + i)));
    EXPECT_EQ(*std::max_element(per_tick.begin(), per_tick.end()), 1u);
    const std::string state = world.OnWorld([](auto& h) { return h.SummaryJson(); });
    const nlohmann::json summary = nlohmann::json::parse(state);
    ASSERT_EQ(summary["robots"].size(), 2u) << state;
    EXPECT_EQ(summary["robots"][0]["name"], "a") << state;
    EXPECT_EQ(summary["robots"][0]["radio"],
              nlohmann::json({{"sent", 30}, {"received", 0}, {"lost", 19}}))
        << state;
}

// A match's robots have the ids of their slots whenever they join, and the world keeps them
// in id order: the order the processes joined in changes nothing.
TEST(WorldHost, SlotsGiveTheIdsWhateverTheOrderOfJoining) {
    world::SimulationOptions options;
    options.slots = {"red1", "red2", "blue1"};
    HostFixture world(options);
    FakeRobot blue1 = Join(world, "blue1", world::Team::Blue);
    FakeRobot stranger = Join(world, "stranger");
    FakeRobot red1 = Join(world, "red1");
    EXPECT_EQ(blue1.welcome.robot_id, 3u);
    EXPECT_EQ(red1.welcome.robot_id, 1u);
    EXPECT_EQ(stranger.welcome.robot_id, 4u);  // after the slots
    const world::WorldState state = world.OnWorld([](auto& h) { return h.Snapshot(); });
    ASSERT_EQ(state.robots.size(), 3u);
    EXPECT_EQ(state.robots[0].name, "red1");
    EXPECT_EQ(state.robots[1].name, "blue1");
    EXPECT_EQ(state.robots[2].name, "stranger");
}

// Sends robot's inputs for the ticks up to the end of its quantum (each tick's packets first).
void SendQuantum(FakeRobot& robot, double dx,
                 const std::vector<world::RadioPacket>& per_tick = {}) {
    const uint32_t quantum = robot.welcome.quantum;
    do {
        for (world::RadioPacket packet : per_tick) {
            packet.tick = robot.tick;
            EXPECT_TRUE(robot.client->Send(world::Message{packet}));
        }
        EXPECT_TRUE(robot.client->Send(Walk(robot.tick, dx))) << robot.client->Error();
    } while (!world::EndsQuantum(robot.tick++, quantum));
}

// The world's one answer to a quantum.
std::optional<world::WorldTick> Answer(FakeRobot& robot) {
    std::optional<world::WorldTick> answer = robot.client->ReceiveTick(WAIT);
    if (answer) robot.pose = answer->pose;
    return answer;
}

// With a quantum of 4 the robots send four ticks without waiting and get one answer, for the
// quantum's last tick; the world stepped each of the four; a robot's packets for the ticks
// ahead go out; an input or a packet past the open quantum closes that robot (its inputs
// already in still count), and the world goes on with the third.
TEST(WorldHostQuantum, TheRobotsRunAQuantumAndTheWorldAnswersAtItsEnd) {
    world::SimulationOptions options =
        Placed({{"a", {-1000.0, 0.0, 0.0}}, {"b", {1000.0, 0.0, M_PI}}, {"c", {0.0, 1000.0, 0.0}}});
    options.quantum = 4;
    options.field.radio_latency_ms = 0;
    options.field.radio_jitter_ms = 0;
    options.field.radio_loss = 0;
    HostFixture world(options);
    FakeRobot a = Join(world, "a");
    FakeRobot b = Join(world, "b", world::Team::Blue);
    FakeRobot c = Join(world, "c");
    EXPECT_EQ(a.welcome.quantum, 4u);
    world::RadioPacket hello{0, 0x0a000101, 5000, world::RADIO_BROADCAST, 5000, "hello"};
    SendQuantum(a, 2.0, {hello});
    SendQuantum(b, 1.0);
    SendQuantum(c, 0.0);
    std::optional<world::WorldTick> answer_a = Answer(a);
    std::optional<world::WorldTick> answer_b = Answer(b);
    std::optional<world::WorldTick> answer_c = Answer(c);
    ASSERT_TRUE(answer_a && answer_b && answer_c) << a.client->Error() << b.client->Error();
    // The first WorldTick is the quantum's last: none came for ticks 0 to 2.
    EXPECT_EQ(answer_a->tick, 3u);
    EXPECT_EQ(answer_b->tick, 3u);
    EXPECT_DOUBLE_EQ(answer_a->pose.x, -1000.0 + 4 * 2.0);
    EXPECT_DOUBLE_EQ(answer_b->pose.x, 1000.0 - 4 * 1.0);
    EXPECT_EQ(world.OnWorld([](auto& h) { return h.CurrentTick(); }), 4u);
    // One packet a tick, handed over before the answer.
    EXPECT_EQ(b.client->TakeRadio().size(), 4u);
    // c holds the world at tick 4: tick 8 lies past the quantum of ticks 4 to 7, for an input
    // and for a packet.
    for (uint32_t tick = 4; tick <= 8; ++tick) ASSERT_TRUE(a.client->Send(Walk(tick, 2.0)));
    EXPECT_FALSE(world.FindLog({"(a)", "tick 8", "7 the last of its quantum"}).empty());
    for (uint32_t tick = 4; tick <= 7; ++tick) ASSERT_TRUE(b.client->Send(Walk(tick, 1.0)));
    hello.tick = 8;
    ASSERT_TRUE(b.client->Send(world::Message{hello}));
    EXPECT_FALSE(world.FindLog({"(b)", "RadioPacket for tick 8", "quantum's last 7"}).empty());
    SendQuantum(c, 0.0);
    answer_c = Answer(c);
    ASSERT_TRUE(answer_c) << c.client->Error();
    EXPECT_EQ(answer_c->tick, 7u);
    ASSERT_EQ(answer_c->others.size(), 2u);
    EXPECT_DOUBLE_EQ(answer_c->others[0].pose.x, -1000.0 + 8 * 2.0);
    SendQuantum(c, 0.0);
    answer_c = Answer(c);
    ASSERT_TRUE(answer_c) << c.client->Error();
    EXPECT_TRUE(answer_c->others.empty());
}

// Robots that walk into each other, the same inputs each tick: the world steps every tick of
// a quantum, so it ends where lock-step ends, hash for hash.
uint64_t WalkIntoEachOther(uint32_t quantum) {
    world::SimulationOptions options =
        Placed({{"a", {-400.0, 0.0, 0.0}}, {"b", {400.0, 10.0, M_PI}}});
    options.quantum = quantum;
    HostFixture world(options);
    FakeRobot a = Join(world, "a");
    FakeRobot b = Join(world, "b", world::Team::Blue);
    while (a.tick < 160) {
        SendQuantum(a, 3.0);
        SendQuantum(b, 2.5);
        if (!Answer(a) || !Answer(b)) return 0;
    }
    const world::WorldState state = world.OnWorld([](auto& h) { return h.Snapshot(); });
    EXPECT_EQ(state.tick, 160u);
    EXPECT_TRUE(state.robots.at(0).blocked);
    return world::HashWorldState(state);
}

TEST(WorldHostQuantum, TheWorldStepsEveryTickOfAQuantum) {
    const uint64_t lockstep = WalkIntoEachOther(1);
    ASSERT_NE(lockstep, 0u);
    EXPECT_EQ(WalkIntoEachOther(8), lockstep);
    EXPECT_EQ(WalkIntoEachOther(16), lockstep);
}

// A robot that says Bye with inputs for ticks not yet stepped leaves after the last of them:
// the other robot's answer at the quantum's end still shows it, where its inputs took it.
TEST(WorldHostQuantum, ARobotThatLeavesInsideAQuantumLeavesAfterItsLastInput) {
    world::SimulationOptions options =
        Placed({{"a", {-1000.0, 0.0, 0.0}}, {"b", {1000.0, 0.0, M_PI}}});
    options.quantum = 4;
    HostFixture world(options);
    FakeRobot a = Join(world, "a");
    FakeRobot b = Join(world, "b", world::Team::Blue);
    for (uint32_t tick = 0; tick < 4; ++tick) ASSERT_TRUE(a.client->Send(Walk(tick, 2.0)));
    a.client->Leave("done");
    ASSERT_FALSE(world.FindLog({"(a)", "closed"}).empty());
    SendQuantum(b, 1.0);
    std::optional<world::WorldTick> answer = Answer(b);
    ASSERT_TRUE(answer) << b.client->Error();
    ASSERT_EQ(answer->others.size(), 1u);
    EXPECT_DOUBLE_EQ(answer->others[0].pose.x, -1000.0 + 4 * 2.0);
    EXPECT_FALSE(world.FindLog({"robot 1 a left", "taken off the field"}).empty());
    SendQuantum(b, 1.0);
    answer = Answer(b);
    ASSERT_TRUE(answer) << b.client->Error();
    EXPECT_TRUE(answer->others.empty());
}

namespace {

world::CpuReport EyeReport(uint64_t skipped, bool last) {
    world::CpuReport report;
    report.model = "ers210";
    report.factor = 300.0;
    report.virtual_s = 1.0;
    report.last = last;
    world::CpuObjectLine eye;
    eye.object = "slowEye";
    eye.handlers = 13;
    eye.cpu_percent = 81.5;
    eye.p50_us = 60000;
    eye.p90_us = 62000;
    eye.p99_us = 70000;
    eye.max_us = 71000;
    eye.images_skipped = skipped;
    report.objects = {eye};
    return report;
}

}  // namespace

TEST(WorldHost, ARobotsCpuReportReachesTheMonitorAndTheSummary) {
    HostFixture world;
    FakeRobot a = Join(world, "a");
    FakeRobot b = Join(world, "b");
    world::CpuReport first = EyeReport(12, false);
    first.tick = a.tick;
    ASSERT_TRUE(a.client->Send(world::Message{first}));
    Round({&a, &b}, {Walk(0, 0), Walk(0, 0)});
    const std::string text = world.OnWorld(
        [](auto& h) { return world::SnapshotJson(h.Snapshot(), h.RobotInfo(), false, 1.0, 0); });
    const nlohmann::json snapshot = nlohmann::json::parse(text);
    ASSERT_EQ(snapshot["robots"].size(), 2u) << text;
    const nlohmann::json& cpu = snapshot["robots"][0]["cpu"];
    EXPECT_EQ(cpu["model"], "ers210") << text;
    EXPECT_EQ(cpu["factor"], 300.0) << text;
    EXPECT_EQ(cpu["last"], false) << text;
    ASSERT_EQ(cpu["objects"].size(), 1u) << text;
    EXPECT_EQ(cpu["objects"][0], nlohmann::json({{"object", "slowEye"},
                                                 {"handlers", 13},
                                                 {"cpu_percent", 81.5},
                                                 {"p50_us", 60000},
                                                 {"p90_us", 62000},
                                                 {"p99_us", 70000},
                                                 {"max_us", 71000},
                                                 {"images_skipped", 12},
                                                 {"effector_underruns", 0}}))
        << text;
    // A robot without --cpu sends none and shows none.
    EXPECT_FALSE(snapshot["robots"][1].contains("cpu")) << text;

    // The newest report replaces the one before; the last one stays after the robot left.
    ASSERT_TRUE(a.client->Send(world::Message{EyeReport(25, true)}));
    a.client->Leave("done");
    EXPECT_FALSE(world.FindLog({"robot 1 a left"}).empty());
    const nlohmann::json summary =
        nlohmann::json::parse(world.OnWorld([](auto& h) { return h.SummaryJson(); }));
    ASSERT_EQ(summary["robots"].size(), 2u);
    EXPECT_EQ(summary["robots"][0]["left"], true);
    EXPECT_EQ(summary["robots"][0]["cpu"]["last"], true);
    EXPECT_EQ(summary["robots"][0]["cpu"]["objects"][0]["images_skipped"], 25);
    EXPECT_FALSE(summary["robots"][1].contains("cpu"));
    const auto records = world.OnWorld([](auto& h) { return h.Records(); });
    ASSERT_TRUE(records[0].cpu.has_value());
    EXPECT_EQ(records[0].cpu->objects[0].images_skipped, 25u);
}
