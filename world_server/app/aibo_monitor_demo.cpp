// aibo-monitor-demo: the web monitor over a world of its own, so that the page can be seen
// and tested without robots: robots walk circles (two teams), the ball rolls and, when it
// has lain still for a while, is sent off again by an invisible hand (seeded). With
// --replay it serves a recording instead. The world host of aibo-world implements the same
// MonitorBackend over the real world; this one lives here, not in the library.
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <optional>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>

#include "cli/command_line.h"
#include "world/field.h"
#include "world/monitor.h"
#include "world/rng.h"
#include "world/step.h"

namespace {

namespace asio = boost::asio;

constexpr double PI = 3.14159265358979323846;
// A demo walk: 150 mm/s on a circle of 400 mm, about the ERS-210's trot.
constexpr double WALK_SPEED = 150.0;
constexpr double CIRCLE_RADIUS = 400.0;
// The ball is sent off after lying still this long (ticks of 8 ms: 2 s).
constexpr int BALL_REST_TICKS = 250;
// How often the demo's clock looks at the wall clock.
constexpr std::chrono::milliseconds STEP_PERIOD{10};
// Never more ticks than this per look, so that a stalled process does not race afterwards.
constexpr int MAX_TICKS_PER_PERIOD = 50;

class DemoWorld : public world::MonitorBackend {
public:
    DemoWorld(asio::io_context& io, int robots, uint64_t seed, bool paused)
        : m_spec(world::DefaultField2004()), m_geometry(world::BuildGeometry(m_spec)), m_rng(seed),
          m_timer(io), m_paused(paused), m_last(std::chrono::steady_clock::now()) {
        for (int i = 0; i < robots; ++i) {
            world::Robot robot;
            robot.id = i + 1;
            robot.team = i % 2 == 0 ? world::Team::Red : world::Team::Blue;
            robot.name = std::string(robot.team == world::Team::Red ? "red" : "blue") +
                         std::to_string(i / 2 + 1);
            // Circles in the four quarters of the field, red in its own half.
            double cx = (robot.team == world::Team::Red ? -1.0 : 1.0) * (1000.0 + 250.0 * (i / 4));
            double cy = ((i / 2) % 2 == 0 ? 1.0 : -1.0) * 600.0;
            robot.x = cx + CIRCLE_RADIUS;
            robot.y = cy;
            robot.heading = PI / 2.0;  // along the circle, counter-clockwise
            m_state.robots.push_back(robot);
        }
        m_state.ball.vx = 900.0;
        m_state.ball.vy = 350.0;
        Tick();
    }

    void Stop() { m_timer.cancel(); }

    world::WorldState Snapshot() const override { return m_state; }
    std::vector<world::MonitorRobotInfo> RobotInfo() const override {
        std::vector<world::MonitorRobotInfo> info;
        for (const world::Robot& robot : m_state.robots) {
            // The head sweeps left and right, each robot in its own phase.
            double t = static_cast<double>(m_state.tick) * m_spec.tick_s;
            world::MonitorRobotInfo robot_info;
            robot_info.id = robot.id;
            robot_info.name = robot.name;
            robot_info.head_pan_rad = 0.8 * std::sin(0.7 * t + robot.id);
            info.push_back(robot_info);
        }
        return info;
    }
    bool Paused() const override { return m_paused; }
    double Speed() const override { return m_speed; }
    void SetPaused(bool paused) override {
        m_paused = paused;
        m_due = 0.0;
    }
    void StepOnce() override { StepWorld(); }
    void SetSpeed(double factor) override { m_speed = factor; }

    bool PlaceRobot(int id, double x, double y, double heading) override {
        world::Robot* robot = world::FindRobot(m_state, id);
        if (!robot) return false;
        m_refusal = world::RobotPlacementError(m_spec, m_geometry, x, y, heading, robot->length,
                                               robot->width)
                        .value_or("");
        if (!m_refusal.empty()) return false;
        robot->x = x;
        robot->y = y;
        robot->heading = heading;
        return true;
    }
    bool PlaceBall(double x, double y) override {
        m_refusal = world::BallPlacementError(m_spec, m_geometry, x, y).value_or("");
        if (!m_refusal.empty()) return false;
        m_state.ball = world::Ball{x, y, 0.0, 0.0};
        m_ball_rest = 0;
        return true;
    }

    std::string PlaceRefusal() const override { return m_refusal; }

private:
    void StepWorld() {
        std::vector<world::RobotInput> inputs(m_state.robots.size());
        double dx = WALK_SPEED * m_spec.tick_s;
        for (world::RobotInput& input : inputs) {
            input.dx = dx;
            input.dtheta = dx / CIRCLE_RADIUS;
        }
        world::Step(m_spec, m_geometry, m_state, inputs, m_rng);
        bool resting = m_state.ball.vx == 0.0 && m_state.ball.vy == 0.0;
        m_ball_rest = resting ? m_ball_rest + 1 : 0;
        if (m_ball_rest >= BALL_REST_TICKS) {
            double angle = m_rng.Uniform(-PI, PI);
            double speed = m_rng.Uniform(600.0, 1200.0);
            m_state.ball.vx = speed * std::cos(angle);
            m_state.ball.vy = speed * std::sin(angle);
            m_ball_rest = 0;
        }
    }

    void Tick() {
        m_timer.expires_after(STEP_PERIOD);
        m_timer.async_wait([this](const boost::system::error_code& ec) {
            if (ec) return;
            auto now = std::chrono::steady_clock::now();
            double elapsed = std::chrono::duration<double>(now - m_last).count();
            m_last = now;
            if (!m_paused) {
                m_due += elapsed * m_speed / m_spec.tick_s;
                int ticks = 0;
                while (m_due >= 1.0 && ticks < MAX_TICKS_PER_PERIOD) {
                    StepWorld();
                    m_due -= 1.0;
                    ++ticks;
                }
                if (ticks == MAX_TICKS_PER_PERIOD) m_due = 0.0;
            }
            Tick();
        });
    }

    world::FieldSpec m_spec;
    world::FieldGeometry m_geometry;
    world::WorldState m_state;
    world::Rng m_rng;
    asio::steady_timer m_timer;
    bool m_paused;
    double m_speed = 1.0;
    double m_due = 0.0;  // ticks owed to the wall clock
    std::string m_refusal;  // why the last place was refused
    int m_ball_rest = 0;
    std::chrono::steady_clock::time_point m_last;
};

bool ParseNumber(const std::string& text, unsigned long long max, unsigned long long& value) {
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return false;
    errno = 0;
    value = std::strtoull(text.c_str(), nullptr, 10);
    return errno == 0 && value <= max;
}

std::optional<std::string> ReadFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Camera images from files, for a demo without robots to ask: robot N's is DIR/N.png.
std::function<std::optional<std::string>(int)> CameraFromDir(const std::filesystem::path& dir) {
    return [dir](int id) -> std::optional<std::string> {
        return ReadFile(dir / (std::to_string(id) + ".png"));
    };
}

}  // namespace

int main(int argc, char** argv) {
    world::MonitorOptions options;
    options.port = 5280;
    options.web_root = AIBO_MONITOR_WEB_ROOT;
    int robots = 4;
    uint64_t seed = 0;
    bool paused = false;
    std::optional<std::string> replay;
    cli::CommandLine command_line("aibo-monitor-demo", "usage: aibo-monitor-demo [options]\n", 2);
    command_line.Epilogue(
        "Prints \"aibo-monitor-demo: serving http://ADDRESS:PORT/\" once it listens.\n");
    unsigned long long number = 0;
    command_line.Value("--port", "N", "port of the monitor (default 5280; 0 picks a free one)",
                       [&](const std::string& text) -> std::string {
                           if (!ParseNumber(text, 65535, number)) {
                               return "--port needs a number from 0 to 65535";
                           }
                           options.port = static_cast<uint16_t>(number);
                           return "";
                       });
    command_line.Value("--bind", "ADDRESS", "address to listen on (default 127.0.0.1)",
                       [&](const std::string& text) -> std::string {
                           options.bind_address = text;
                           return "";
                       });
    command_line.Value("--monitor-origin", "URL",
                       "let pages from URL (* for any) use the WebSocket;\n"
                       "repeatable (default: only the monitor's own page)",
                       [&](const std::string& text) -> std::string {
                           options.allowed_origins.push_back(text);
                           return "";
                       });
    command_line.Value("--web-root", "DIR",
                       "the page's folder (default the source tree's world_server/web)",
                       [&](const std::string& text) -> std::string {
                           options.web_root = text;
                           return "";
                       });
    command_line.Value("--robots", "N", "robots on the field, 1 to 8 (default 4)",
                       [&](const std::string& text) -> std::string {
                           if (!ParseNumber(text, 8, number) || number == 0) {
                               return "--robots needs a number from 1 to 8";
                           }
                           robots = static_cast<int>(number);
                           return "";
                       });
    command_line.Value("--seed", "N", "seed of the ball's pushes (default 0)",
                       [&](const std::string& text) -> std::string {
                           if (!ParseNumber(text, ~0ULL, number)) return "--seed needs a number";
                           seed = number;
                           return "";
                       });
    command_line.Flag("--paused", "start paused", [&] { paused = true; });
    command_line.Value("--record", "FILE", "record every snapshot to FILE (JSON Lines)",
                       [&](const std::string& text) -> std::string {
                           options.record_path = text;
                           return "";
                       });
    command_line.Value("--camera-dir", "DIR",
                       "robot N's camera image is DIR/N.png (a frame that\n"
                       "aibo-robot --dump-frames wrote, say)",
                       [&](const std::string& text) -> std::string {
                           options.camera_png = CameraFromDir(text);
                           return "";
                       });
    command_line.Value("--replay", "FILE", "serve the recording FILE for the page to play back",
                       [&](const std::string& text) -> std::string {
                           replay = text;
                           return "";
                       });
    if (std::optional<int> status = command_line.Parse(argc, argv)) return *status;
    if (!std::filesystem::is_regular_file(options.web_root / "index.html")) {
        std::cerr << "aibo-monitor-demo: " << (options.web_root / "index.html").string()
                  << ": no page there (give --web-root)\n";
        return 2;
    }

    asio::io_context io;
    std::optional<DemoWorld> demo;
    std::optional<world::Monitor> monitor;
    try {
        if (replay) {
            monitor.emplace(io, options, std::filesystem::path(*replay));
        } else {
            demo.emplace(io, robots, seed, paused);
            monitor.emplace(io, options, *demo);
        }
    } catch (const std::exception& e) {
        std::cerr << "aibo-monitor-demo: " << e.what() << "\n";
        return 1;
    }
    std::cout << "aibo-monitor-demo: serving http://" << options.bind_address << ":"
              << monitor->Port() << "/" << (replay ? " (replay)" : "") << std::endl;

    asio::signal_set signals(io, SIGINT, SIGTERM);
    signals.async_wait([&](const boost::system::error_code& ec, int) {
        if (ec) return;
        monitor->Stop();
        if (demo) demo->Stop();
    });
    io.run();
    return 0;
}
