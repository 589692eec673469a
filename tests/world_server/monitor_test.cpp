// The web monitor over loopback with a fake backend: the page and its files over HTTP, /state
// with the robots where the backend has them, /info, the camera route, WebSocket snapshots,
// every command (and a garbled one answered with an error on a socket that stays open), a
// slow client that has frames dropped, the recording (one parseable line per snapshot) and
// its replay; and the monitor's own JSON reader and writer. A WebSocket upgrade from another
// origin than the monitor's own (or one allowed by flag) is refused with 403, and an acceptor
// out of file descriptors backs off and logs once.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <future>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
// GCC 12 with the sanitizers sees an uninitialised boost::optional in Beast's response
// parser (the test's HTTP client) that is not there; the warning is Boost's, not ours.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#include <gtest/gtest.h>

#include "descriptor_table.h"

#include "world/monitor.h"

namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

const std::filesystem::path WEB_ROOT = std::filesystem::path(AIBO_SOURCE_DIR) / "world_server/web";

// A world that only moves when told: the monitor calls it on the io thread, the test reads it
// on its own, hence the lock.
class FakeBackend : public world::MonitorBackend {
public:
    explicit FakeBackend(int robots = 2) {
        for (int i = 0; i < robots; ++i) {
            world::Robot robot;
            robot.id = 10 + i;
            robot.name = "robot" + std::to_string(i);
            robot.team = i % 2 == 0 ? world::Team::Red : world::Team::Blue;
            robot.x = -1000.0 + 700.0 * i;
            robot.y = 300.0 - 150.0 * i;
            robot.heading = 0.25 * i;
            m_state.robots.push_back(robot);
        }
        m_state.ball.x = 120.0;
        m_state.ball.y = -40.0;
        m_state.score[1] = 2;
    }

    world::WorldState Snapshot() const override {
        std::lock_guard<std::mutex> lock(m_mutex);
        return m_state;
    }
    std::vector<world::MonitorRobotInfo> RobotInfo() const override {
        std::lock_guard<std::mutex> lock(m_mutex);
        std::vector<world::MonitorRobotInfo> info;
        for (const world::Robot& robot : m_state.robots) {
            info.push_back({robot.id, robot.name, 0.5});
        }
        return info;
    }
    bool Paused() const override {
        std::lock_guard<std::mutex> lock(m_mutex);
        return m_paused;
    }
    double Speed() const override {
        std::lock_guard<std::mutex> lock(m_mutex);
        return m_speed;
    }
    void SetPaused(bool paused) override {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_paused = paused;
    }
    void StepOnce() override {
        std::lock_guard<std::mutex> lock(m_mutex);
        ++m_state.tick;
    }
    void SetSpeed(double factor) override {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_speed = factor;
    }
    bool PlaceRobot(int id, double x, double y, double heading) override {
        std::lock_guard<std::mutex> lock(m_mutex);
        world::Robot* robot = world::FindRobot(m_state, id);
        if (!robot || std::fabs(x) > 2300.0 || std::fabs(y) > 1550.0) return false;
        robot->x = x;
        robot->y = y;
        robot->heading = heading;
        return true;
    }
    bool PlaceBall(double x, double y) override {
        std::lock_guard<std::mutex> lock(m_mutex);
        if (std::fabs(x) > 2300.0 || std::fabs(y) > 1550.0) return false;
        m_state.ball = world::Ball{x, y, 0.0, 0.0};
        return true;
    }
    std::string PlaceRefusal() const override { return "the fake field ends at 2300 mm"; }

private:
    mutable std::mutex m_mutex;
    world::WorldState m_state;
    bool m_paused = false;
    double m_speed = 1.0;
};

world::MonitorOptions TestOptions() {
    world::MonitorOptions options;
    options.web_root = WEB_ROOT;
    options.log = [](const std::string&) {};
    return options;
}

// A monitor on its own io thread.
class Harness {
public:
    explicit Harness(world::MonitorOptions options, int robots = 2) : backend(robots) {
        monitor = std::make_unique<world::Monitor>(io, std::move(options), backend);
        thread = std::thread([this] { io.run(); });
    }
    // Replay mode.
    Harness(world::MonitorOptions options, const std::filesystem::path& recording) {
        monitor = std::make_unique<world::Monitor>(io, std::move(options), recording);
        thread = std::thread([this] { io.run(); });
    }
    ~Harness() { Stop(); }

    void Stop() {
        if (!thread.joinable()) return;
        asio::post(io, [this] { monitor->Stop(); });
        thread.join();
    }

    world::MonitorStats Stats() {
        if (!thread.joinable()) return monitor->Stats();  // stopped: nothing else runs
        std::promise<world::MonitorStats> stats;
        asio::post(io, [&] { stats.set_value(monitor->Stats()); });
        return stats.get_future().get();
    }

    uint16_t Port() const { return monitor->Port(); }

    FakeBackend backend;
    asio::io_context io;
    std::unique_ptr<world::Monitor> monitor;
    std::thread thread;
};

struct HttpResult {
    unsigned status = 0;
    std::string content_type;
    std::string body;
};

HttpResult HttpGet(uint16_t port, const std::string& target) {
    asio::io_context io;
    beast::tcp_stream stream(io);
    stream.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
    http::request<http::empty_body> request{http::verb::get, target, 11};
    request.set(http::field::host, "127.0.0.1");
    http::write(stream, request);
    beast::flat_buffer buffer;
    http::response<http::string_body> response;
    http::read(stream, buffer, response);
    beast::error_code ignored;
    stream.socket().shutdown(tcp::socket::shutdown_both, ignored);
    return {response.result_int(), std::string(response[http::field::content_type]),
            response.body()};
}

nlohmann::json Parse(const std::string& text) {
    std::string error;
    std::optional<nlohmann::json> value = world::ParseJson(text, &error);
    EXPECT_TRUE(value) << error << " in " << text;
    return value ? *value : nlohmann::json();
}

// The member `key` of an object; null (and a failure) when it is not there.
const nlohmann::json& Member(const nlohmann::json& object, const std::string& key) {
    static const nlohmann::json NONE;
    auto value = object.find(key);
    EXPECT_NE(value, object.end()) << key << " in " << object.dump();
    return value == object.end() ? NONE : *value;
}

double Number(const nlohmann::json& object, const std::string& key) {
    const nlohmann::json& value = Member(object, key);
    EXPECT_TRUE(value.is_number()) << key;
    return value.is_number() ? value.get<double>() : NAN;
}

std::string String(const nlohmann::json& object, const std::string& key) {
    const nlohmann::json& value = Member(object, key);
    EXPECT_TRUE(value.is_string()) << key;
    return value.is_string() ? value.get<std::string>() : "";
}

bool Bool(const nlohmann::json& object, const std::string& key) {
    const nlohmann::json& value = Member(object, key);
    EXPECT_TRUE(value.is_boolean()) << key;
    return value.is_boolean() && value.get<bool>();
}

class WsClient {
public:
    explicit WsClient(uint16_t port) : m_ws(m_io) {
        tcp::endpoint endpoint(asio::ip::make_address("127.0.0.1"), port);
        m_ws.next_layer().connect(endpoint);
        m_ws.handshake("127.0.0.1:" + std::to_string(port), "/ws");
    }

    void Send(const std::string& text, bool binary = false) {
        m_ws.binary(binary);
        m_ws.write(asio::buffer(text));
    }

    nlohmann::json Read() {
        beast::flat_buffer buffer;
        m_ws.read(buffer);
        return Parse(beast::buffers_to_string(buffer.data()));
    }

    // The next message that is not a snapshot (an answer), skipping pushes.
    nlohmann::json ReadAnswer() {
        for (int i = 0; i < 1000; ++i) {
            nlohmann::json message = Read();
            auto type = message.find("type");
            if (type != message.end() && *type != "snapshot") return message;
        }
        ADD_FAILURE() << "no answer among 1000 messages";
        return {};
    }

    websocket::stream<tcp::socket>& Stream() { return m_ws; }

private:
    asio::io_context m_io;
    websocket::stream<tcp::socket> m_ws;
};

std::string Type(const nlohmann::json& message) {
    auto type = message.find("type");
    return type != message.end() && type->is_string() ? type->get<std::string>() : "";
}

TEST(MonitorHttp, ServesThePageAndItsFiles) {
    Harness harness(TestOptions());
    HttpResult page = HttpGet(harness.Port(), "/");
    EXPECT_EQ(page.status, 200u);
    EXPECT_EQ(page.content_type, "text/html; charset=utf-8");
    EXPECT_NE(page.body.find("<canvas id=\"field\""), std::string::npos);
    HttpResult script = HttpGet(harness.Port(), "/monitor.js");
    EXPECT_EQ(script.status, 200u);
    EXPECT_EQ(script.content_type, "text/javascript; charset=utf-8");
    EXPECT_NE(script.body.find("window.__monitor"), std::string::npos);
    EXPECT_EQ(HttpGet(harness.Port(), "/monitor.css").status, 200u);
    EXPECT_EQ(HttpGet(harness.Port(), "/no-such.js").status, 404u);
    // Nothing outside web_root, however the path is spelt.
    EXPECT_EQ(HttpGet(harness.Port(), "/../monitor_backend.h").status, 404u);
    EXPECT_EQ(HttpGet(harness.Port(), "/%2e%2e/CMakeLists.txt").status, 404u);
    EXPECT_EQ(HttpGet(harness.Port(), "/ws").status, 426u);
}

TEST(MonitorHttp, StateHasTheRobotsWhereTheBackendHasThem) {
    Harness harness(TestOptions(), 3);
    harness.backend.PlaceRobot(11, 777.5, -123.25, 1.5);
    nlohmann::json state = Parse(HttpGet(harness.Port(), "/state").body);
    EXPECT_EQ(Type(state), "snapshot");
    const nlohmann::json& robots = Member(state, "robots");
    ASSERT_EQ(robots.size(), 3u);
    world::WorldState world_state = harness.backend.Snapshot();
    for (size_t i = 0; i < 3; ++i) {
        const nlohmann::json& robot = robots.at(i);
        const world::Robot& truth = world_state.robots[i];
        EXPECT_EQ(Number(robot, "id"), truth.id);
        EXPECT_NEAR(Number(robot, "x"), truth.x, 1e-6);
        EXPECT_NEAR(Number(robot, "y"), truth.y, 1e-6);
        EXPECT_NEAR(Number(robot, "heading"), truth.heading, 1e-6);
        EXPECT_DOUBLE_EQ(Number(robot, "head_pan"), 0.5);
        EXPECT_EQ(String(robot, "team"), i % 2 == 0 ? "red" : "blue");
        EXPECT_EQ(String(robot, "name"), truth.name);
    }
    EXPECT_NEAR(Number(robots.at(1), "x"), 777.5, 1e-9);
    EXPECT_NEAR(Number(Member(state, "ball"), "x"), 120.0, 1e-9);
    EXPECT_EQ(Member(state, "score").at(1), 2);
    EXPECT_FALSE(Bool(state, "paused"));
}

TEST(MonitorHttp, InfoDescribesTheField) {
    world::MonitorOptions options = TestOptions();
    options.field.field_length = 6000.0;
    Harness harness(options);
    nlohmann::json info = Parse(HttpGet(harness.Port(), "/info").body);
    EXPECT_EQ(String(info, "mode"), "live");
    EXPECT_DOUBLE_EQ(Number(Member(info, "field"), "field_length"), 6000.0);
    EXPECT_DOUBLE_EQ(Number(Member(info, "field"), "goal_width"), 600.0);
}

TEST(MonitorHttp, CameraImagesComeFromTheCallback) {
    world::MonitorOptions options = TestOptions();
    options.camera_png = [](int id) -> std::optional<std::string> {
        if (id == 10) return std::string("\x89PNG fake", 9);
        return std::nullopt;
    };
    Harness harness(options);
    HttpResult image = HttpGet(harness.Port(), "/camera/10.png");
    EXPECT_EQ(image.status, 200u);
    EXPECT_EQ(image.content_type, "image/png");
    EXPECT_EQ(image.body, std::string("\x89PNG fake", 9));
    EXPECT_EQ(HttpGet(harness.Port(), "/camera/11.png").status, 404u);
    EXPECT_EQ(HttpGet(harness.Port(), "/camera/abc.png").status, 404u);

    Harness without(TestOptions());
    EXPECT_EQ(HttpGet(without.Port(), "/camera/10.png").status, 404u);
}

// A browser's WebSocket upgrade, as a page served from origin would send it: the status and
// body of the answer (101 when accepted).
HttpResult UpgradeFrom(uint16_t port, const std::string& origin) {
    asio::io_context io;
    beast::tcp_stream stream(io);
    stream.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
    http::request<http::empty_body> request{http::verb::get, "/ws", 11};
    request.set(http::field::host, "127.0.0.1:" + std::to_string(port));
    request.set(http::field::connection, "Upgrade");
    request.set(http::field::upgrade, "websocket");
    request.set(http::field::sec_websocket_version, "13");
    request.set(http::field::sec_websocket_key, "dGhlIHNhbXBsZSBub25jZQ==");
    if (!origin.empty()) request.set(http::field::origin, origin);
    http::write(stream, request);
    beast::flat_buffer buffer;
    http::response_parser<http::string_body> parser;
    parser.skip(false);
    http::read_header(stream, buffer, parser);
    HttpResult result;
    result.status = parser.get().result_int();
    if (result.status != 101) {
        http::read(stream, buffer, parser);
        result.body = parser.get().body();
    }
    beast::error_code ignored;
    stream.socket().shutdown(tcp::socket::shutdown_both, ignored);
    return result;
}

TEST(MonitorWebSocket, OnlyTheMonitorsOwnOriginMayOpenTheSocket) {
    std::vector<std::string> log;
    std::mutex log_mutex;
    world::MonitorOptions options;
    options.log = [&](const std::string& line) {
        std::lock_guard<std::mutex> lock(log_mutex);
        log.push_back(line);
    };
    Harness harness(options);
    const std::string port = std::to_string(harness.Port());
    // Any other page open in a browser on this machine: refused, with how to allow it.
    const HttpResult evil = UpgradeFrom(harness.Port(), "http://evil.example");
    EXPECT_EQ(evil.status, 403u);
    EXPECT_NE(evil.body.find("origin http://evil.example is not the monitor's own"),
              std::string::npos)
        << evil.body;
    EXPECT_NE(evil.body.find("--monitor-origin"), std::string::npos) << evil.body;
    // Another port on the same host is another origin.
    EXPECT_EQ(UpgradeFrom(harness.Port(), "http://127.0.0.1:1").status, 403u);
    // The monitor's own page, by either name, and a program that sends no Origin.
    EXPECT_EQ(UpgradeFrom(harness.Port(), "http://127.0.0.1:" + port).status, 101u);
    EXPECT_EQ(UpgradeFrom(harness.Port(), "http://localhost:" + port).status, 101u);
    EXPECT_EQ(UpgradeFrom(harness.Port(), "").status, 101u);
    harness.Stop();
    std::lock_guard<std::mutex> lock(log_mutex);
    EXPECT_TRUE(std::any_of(log.begin(), log.end(), [](const std::string& line) {
        return line.find("refused a WebSocket: origin http://evil.example") != std::string::npos;
    }));
}

TEST(MonitorWebSocket, AnOriginAllowedByFlagMayOpenTheSocket) {
    world::MonitorOptions options;
    options.allowed_origins = {"http://team-laptop:5280"};
    Harness harness(options);
    EXPECT_EQ(UpgradeFrom(harness.Port(), "http://team-laptop:5280").status, 101u);
    EXPECT_EQ(UpgradeFrom(harness.Port(), "http://team-laptop:5281").status, 403u);
}

TEST(MonitorHttp, OutOfDescriptorsTheAcceptorBacksOffAndLogsOnce) {
    std::vector<std::string> log;
    std::mutex log_mutex;
    world::MonitorOptions options = TestOptions();
    options.log = [&](const std::string& line) {
        std::lock_guard<std::mutex> lock(log_mutex);
        log.push_back(line);
    };
    Harness harness(options);
    // The browser's socket is made while descriptors are left; then the table is filled, so
    // that its connection waits in the backlog and every accept fails.
    const int client = socket(AF_INET, SOCK_STREAM, 0);
    ASSERT_GE(client, 0);
    aibo_test::FullDescriptorTable table;
    ASSERT_TRUE(table.Full());
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(harness.Port());
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(connect(client, reinterpret_cast<sockaddr*>(&address), sizeof(address)), 0);
    auto reports = [&] {
        std::lock_guard<std::mutex> lock(log_mutex);
        return std::count_if(log.begin(), log.end(), [](const std::string& line) {
            return line.find("accept failed: Too many open files") != std::string::npos;
        });
    };
    for (int i = 0; i < 2000 && reports() == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    // A spinning loop logged hundreds of thousands of lines in this time.
    std::this_thread::sleep_for(std::chrono::milliseconds(600));
    const long seen = reports();
    table.Release();
    EXPECT_EQ(seen, 1);
    // With descriptors back, the waiting page gets its answer.
    const std::string request = "GET /info HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
    ASSERT_EQ(write(client, request.data(), request.size()), static_cast<ssize_t>(request.size()));
    char answer[16] = {};
    ASSERT_GT(read(client, answer, sizeof(answer) - 1), 0);
    EXPECT_EQ(std::string(answer).rfind("HTTP/1.1 200", 0), 0u) << answer;
    close(client);
}

TEST(MonitorWebSocket, PushesSnapshots) {
    Harness harness(TestOptions());
    WsClient client(harness.Port());
    for (int i = 0; i < 3; ++i) {
        nlohmann::json message = client.Read();
        EXPECT_EQ(Type(message), "snapshot");
        EXPECT_EQ(Member(message, "robots").size(), 2u);
    }
    EXPECT_EQ(harness.Stats().clients, 1u);
}

TEST(MonitorWebSocket, ManyClientsAtOnce) {
    Harness harness(TestOptions());
    std::vector<std::unique_ptr<WsClient>> clients;
    for (int i = 0; i < 5; ++i) clients.push_back(std::make_unique<WsClient>(harness.Port()));
    for (auto& client : clients) EXPECT_EQ(Type(client->Read()), "snapshot");
    EXPECT_EQ(harness.Stats().clients, 5u);
}

TEST(MonitorWebSocket, PlaceRobotMovesTheBackendsRobot) {
    Harness harness(TestOptions());
    WsClient client(harness.Port());
    client.Send(R"({"cmd":"place_robot","id":11,"x":500,"y":-300,"heading":1.0})");
    nlohmann::json answer = client.ReadAnswer();
    EXPECT_EQ(Type(answer), "ok");
    world::WorldState state = harness.backend.Snapshot();
    const world::Robot* robot = world::FindRobot(state, 11);
    ASSERT_NE(robot, nullptr);
    EXPECT_DOUBLE_EQ(robot->x, 500.0);
    EXPECT_DOUBLE_EQ(robot->y, -300.0);
    EXPECT_DOUBLE_EQ(robot->heading, 1.0);
    // The change is pushed at once, before the next tick of the push timer would.
    nlohmann::json snapshot = client.Read();
    EXPECT_EQ(Type(snapshot), "snapshot");

    // Without a heading the robot keeps its own.
    client.Send(R"({"cmd":"place_robot","id":11,"x":-20.5,"y":40})");
    EXPECT_EQ(Type(client.ReadAnswer()), "ok");
    state = harness.backend.Snapshot();
    EXPECT_DOUBLE_EQ(world::FindRobot(state, 11)->x, -20.5);
    EXPECT_DOUBLE_EQ(world::FindRobot(state, 11)->heading, 1.0);

    client.Send(R"({"cmd":"place_ball","x":-800,"y":250})");
    EXPECT_EQ(Type(client.ReadAnswer()), "ok");
    EXPECT_DOUBLE_EQ(harness.backend.Snapshot().ball.x, -800.0);
    EXPECT_DOUBLE_EQ(harness.backend.Snapshot().ball.y, 250.0);

    // The backend's refusals reach the page.
    client.Send(R"({"cmd":"place_robot","id":99,"x":0,"y":0})");
    nlohmann::json unknown = client.ReadAnswer();
    EXPECT_EQ(Type(unknown), "error");
    EXPECT_NE(String(unknown, "message").find("no robot 99"), std::string::npos);
    client.Send(R"({"cmd":"place_ball","x":9000,"y":0})");
    nlohmann::json off = client.ReadAnswer();
    EXPECT_EQ(Type(off), "error");
    // With the backend's reason, for the page to show.
    EXPECT_EQ(String(off, "message"), "place_ball: the fake field ends at 2300 mm");
}

TEST(MonitorWebSocket, PauseStepAndSpeed) {
    Harness harness(TestOptions());
    WsClient client(harness.Port());
    client.Send(R"({"cmd":"step"})");
    nlohmann::json refused = client.ReadAnswer();
    EXPECT_EQ(Type(refused), "error");
    EXPECT_NE(String(refused, "message").find("pause"), std::string::npos);

    client.Send(R"({"cmd":"pause"})");
    EXPECT_EQ(Type(client.ReadAnswer()), "ok");
    EXPECT_TRUE(harness.backend.Paused());
    client.Send(R"({"cmd":"step"})");
    EXPECT_EQ(Type(client.ReadAnswer()), "ok");
    client.Send(R"({"cmd":"step"})");
    EXPECT_EQ(Type(client.ReadAnswer()), "ok");
    EXPECT_EQ(harness.backend.Snapshot().tick, 2u);
    client.Send(R"({"cmd":"resume"})");
    EXPECT_EQ(Type(client.ReadAnswer()), "ok");
    EXPECT_FALSE(harness.backend.Paused());

    client.Send(R"({"cmd":"speed","value":2.5})");
    EXPECT_EQ(Type(client.ReadAnswer()), "ok");
    EXPECT_DOUBLE_EQ(harness.backend.Speed(), 2.5);
    client.Send(R"({"cmd":"speed","value":0})");
    EXPECT_EQ(Type(client.ReadAnswer()), "error");
    client.Send(R"({"cmd":"speed","value":"fast"})");
    EXPECT_EQ(Type(client.ReadAnswer()), "error");
    EXPECT_DOUBLE_EQ(harness.backend.Speed(), 2.5);
}

TEST(MonitorWebSocket, AGarbledCommandGetsAnErrorAndTheSocketStaysOpen) {
    Harness harness(TestOptions());
    WsClient client(harness.Port());
    const std::vector<std::pair<std::string, std::string>> bad = {
        {"{not json", "not JSON"},
        {"[1,2,3]", "JSON object"},
        {R"({"x":1})", "needs \"cmd\""},
        {R"({"cmd":"fly"})", "unknown command"},
        {R"({"cmd":"place_robot","id":10.5,"x":0,"y":0})", "integer"},
        {R"({"cmd":"place_robot","id":10,"y":0})", "missing \"x\""},
    };
    for (const auto& [text, why] : bad) {
        client.Send(text);
        nlohmann::json answer = client.ReadAnswer();
        EXPECT_EQ(Type(answer), "error") << text;
        EXPECT_NE(String(answer, "message").find(why), std::string::npos)
            << String(answer, "message");
    }
    // Bytes that are not text at all, in a binary message (a text message that is not UTF-8
    // fails the WebSocket itself, as RFC 6455 says).
    client.Send(std::string("\xff\xfe", 2), true);
    EXPECT_EQ(Type(client.ReadAnswer()), "error");
    // Still open, still obeyed.
    client.Send(R"({"cmd":"pause"})");
    EXPECT_EQ(Type(client.ReadAnswer()), "ok");
    EXPECT_TRUE(harness.backend.Paused());
    EXPECT_EQ(harness.Stats().commands_rejected, bad.size() + 1);
    EXPECT_EQ(harness.Stats().clients, 1u);
}

TEST(MonitorWebSocket, ASlowClientHasFramesDroppedNotQueued) {
    world::MonitorOptions options = TestOptions();
    // Large snapshots, often: the socket's buffers fill soon while the client reads nothing.
    options.push_interval = std::chrono::milliseconds(1);
    Harness harness(options, 400);
    WsClient slow(harness.Port());
    auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (harness.Stats().frames_dropped == 0 && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    world::MonitorStats stats = harness.Stats();
    EXPECT_GT(stats.frames_dropped, 0u);
    EXPECT_EQ(stats.clients, 1u);  // dropped frames, not a dropped client
    // It catches up: the next message it reads is a whole snapshot.
    EXPECT_EQ(Type(slow.Read()), "snapshot");
}

TEST(MonitorRecording, OneParseableLinePerSnapshot) {
    std::filesystem::path path = std::filesystem::temp_directory_path() /
                                 ("aibo_monitor_test_" + std::to_string(::getpid()) + ".jsonl");
    world::MonitorOptions options = TestOptions();
    options.record_path = path;
    uint64_t pushed = 0;
    {
        Harness harness(options);
        WsClient client(harness.Port());
        for (int i = 0; i < 5; ++i) client.Read();
        client.Send(R"({"cmd":"place_ball","x":1,"y":2})");
        client.ReadAnswer();
        // The snapshots sent at connect and right after a command are the client's own;
        // three more come from the push timer, which records them.
        for (int i = 0; i < 3; ++i) client.Read();
        harness.Stop();
        pushed = harness.Stats().snapshots_pushed;
    }
    std::ifstream in(path);
    std::string line;
    uint64_t lines = 0;
    double last_t = -1.0;
    bool saw_ball_move = false;
    while (std::getline(in, line)) {
        ++lines;
        nlohmann::json snapshot = Parse(line);
        EXPECT_EQ(Type(snapshot), "snapshot");
        EXPECT_EQ(Member(snapshot, "robots").size(), 2u);
        EXPECT_GE(Number(snapshot, "t_ms"), last_t);
        last_t = Number(snapshot, "t_ms");
        if (Number(Member(snapshot, "ball"), "x") == 1.0) saw_ball_move = true;
    }
    EXPECT_GE(lines, 6u);
    EXPECT_EQ(lines, pushed);
    EXPECT_TRUE(saw_ball_move);
    std::filesystem::remove(path);
}

TEST(MonitorRecording, EveryNthWorldTickStampedWithWorldTime) {
    std::filesystem::path path = std::filesystem::temp_directory_path() /
                                 ("aibo_monitor_ticks_" + std::to_string(::getpid()) + ".jsonl");
    world::MonitorOptions options = TestOptions();
    options.record_path = path;
    options.record_every_ticks = 5;
    {
        Harness harness(options);
        std::promise<void> done;
        asio::post(harness.io, [&] {
            for (uint64_t tick = 1; tick <= 20; ++tick) harness.monitor->OnWorldStep(tick);
            done.set_value();
        });
        done.get_future().wait();
        harness.Stop();
    }
    std::ifstream in(path);
    std::string line;
    std::vector<double> stamps;
    while (std::getline(in, line)) stamps.push_back(Number(Parse(line), "t_ms"));
    // Ticks 5, 10, 15, 20 and nothing from the push timer.
    EXPECT_EQ(stamps, (std::vector<double>{40, 80, 120, 160}));
    std::filesystem::remove(path);
}

TEST(MonitorRecording, AnUnwritableRecordingIsAnErrorNamingIt) {
    world::MonitorOptions options = TestOptions();
    options.record_path = "/nonexistent-dir/match.jsonl";
    asio::io_context io;
    FakeBackend backend;
    try {
        world::Monitor monitor(io, options, backend);
        FAIL() << "opened a recording in a folder that does not exist";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/match.jsonl"), std::string::npos);
    }
}

TEST(MonitorReplay, ServesTheRecordingAndRefusesCommands) {
    std::filesystem::path path = std::filesystem::temp_directory_path() /
                                 ("aibo_monitor_replay_" + std::to_string(::getpid()) + ".jsonl");
    FakeBackend backend;
    {
        std::ofstream out(path);
        for (int i = 0; i < 4; ++i) {
            backend.StepOnce();
            out << world::SnapshotJson(backend.Snapshot(), backend.RobotInfo(), false, 1.0,
                                       static_cast<uint64_t>(40 * i))
                << "\n";
        }
    }
    std::string recording;
    {
        std::ifstream in(path);
        std::ostringstream text;
        text << in.rdbuf();
        recording = text.str();
    }
    Harness harness(TestOptions(), path);
    nlohmann::json info = Parse(HttpGet(harness.Port(), "/info").body);
    EXPECT_EQ(String(info, "mode"), "replay");
    EXPECT_EQ(Number(info, "frames"), 4.0);
    HttpResult served = HttpGet(harness.Port(), "/recording.jsonl");
    EXPECT_EQ(served.status, 200u);
    EXPECT_EQ(served.body, recording);
    EXPECT_EQ(HttpGet(harness.Port(), "/state").status, 404u);
    EXPECT_EQ(HttpGet(harness.Port(), "/").status, 200u);

    WsClient client(harness.Port());
    client.Send(R"({"cmd":"pause"})");
    nlohmann::json answer = client.ReadAnswer();
    EXPECT_EQ(Type(answer), "error");
    EXPECT_NE(String(answer, "message").find("replay"), std::string::npos);
    std::filesystem::remove(path);
}

TEST(MonitorReplay, ABadLineIsAnErrorNamingFileAndLine) {
    std::filesystem::path path = std::filesystem::temp_directory_path() /
                                 ("aibo_monitor_bad_" + std::to_string(::getpid()) + ".jsonl");
    {
        FakeBackend backend;
        std::ofstream out(path);
        out << world::SnapshotJson(backend.Snapshot(), backend.RobotInfo(), false, 1.0, 0) << "\n";
        out << "{\"type\":\"snapshot\",\"robots\":[\n";
    }
    asio::io_context io;
    try {
        world::Monitor monitor(io, TestOptions(), path);
        FAIL() << "replayed a broken recording";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(path.string() + ":2:"), std::string::npos) << e.what();
    }
    std::filesystem::remove(path);
}

TEST(MonitorJson, ReadsStandardJson) {
    nlohmann::json value = Parse(
        R"( {"a": [1, -2.5e2, true, false, null], "s": "q\"\\\/\n\u00e9\ud83d\ude00", "o": {}} )");
    ASSERT_TRUE(value.is_object());
    const nlohmann::json& a = Member(value, "a");
    ASSERT_EQ(a.size(), 5u);
    EXPECT_EQ(a.at(1).get<double>(), -250.0);
    EXPECT_EQ(a.at(2), true);
    EXPECT_TRUE(a.at(4).is_null());
    EXPECT_EQ(String(value, "s"), "q\"\\/\n\xc3\xa9\xf0\x9f\x98\x80");
    EXPECT_TRUE(Member(value, "o").is_object());
    EXPECT_FALSE(value.contains("missing"));
}

TEST(MonitorJson, RefusesWhatIsNotJson) {
    for (const std::string text : {"", "{", "{\"a\":}", "[1,]", "01", "1.", "\"abc", "{\"a\" 1}",
                                   "tru", "{} {}", "\"\\x\"", "\"a\nb\"", "-"}) {
        std::string error;
        EXPECT_FALSE(world::ParseJson(text, &error)) << text;
        EXPECT_NE(error.find("at byte"), std::string::npos) << text;
    }
    std::string deep(100, '[');
    std::string error;
    EXPECT_FALSE(world::ParseJson(deep + std::string(100, ']'), &error));
    EXPECT_NE(error.find("deeply"), std::string::npos);
    // 32 levels below the outermost value are still read; one more is not.
    EXPECT_TRUE(world::ParseJson(std::string(33, '[') + std::string(33, ']'), &error)) << error;
    EXPECT_FALSE(world::ParseJson(std::string(34, '[') + std::string(34, ']'), &error));
}

TEST(MonitorJson, SnapshotRoundTrips) {
    world::WorldState state;
    state.tick = 1234;
    world::Robot robot;
    robot.id = 7;
    robot.name = "say \"hi\"\n";
    robot.team = world::Team::Blue;
    robot.x = 1.0 / 3.0;
    robot.y = -2100.125;
    robot.heading = -3.0;
    robot.frozen = true;
    state.robots.push_back(robot);
    state.ball.x = NAN;  // not JSON: written as null, the line stays readable
    nlohmann::json value = Parse(world::SnapshotJson(state, {{7, "", -0.75}}, true, 0.5, 99));
    EXPECT_EQ(Number(value, "tick"), 1234.0);
    EXPECT_EQ(Number(value, "t_ms"), 99.0);
    EXPECT_TRUE(Bool(value, "paused"));
    EXPECT_EQ(Number(value, "speed"), 0.5);
    EXPECT_TRUE(Member(Member(value, "ball"), "x").is_null());
    const nlohmann::json& r = Member(value, "robots").at(0);
    EXPECT_EQ(String(r, "name"), robot.name);
    EXPECT_EQ(String(r, "team"), "blue");
    EXPECT_NEAR(Number(r, "x"), 1.0 / 3.0, 1e-9);
    // Nine significant digits, as many as a millimetre pose needs: the lines stay short.
    EXPECT_NE(world::SnapshotJson(state, {}, false, 1.0, 0).find("\"x\":0.333333333,"),
              std::string::npos);
    EXPECT_EQ(Number(r, "y"), -2100.125);
    EXPECT_EQ(Number(r, "head_pan"), -0.75);
    EXPECT_TRUE(Bool(r, "frozen"));
    // A name that is not UTF-8 cannot break the browser's WebSocket.
    robot.name = "a\xff";
    state.robots = {robot};
    std::string text = world::SnapshotJson(state, {}, false, 1.0, 0);
    EXPECT_NE(text.find("\"a?\""), std::string::npos);
}

}  // namespace
