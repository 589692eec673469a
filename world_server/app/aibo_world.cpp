// aibo-world: the world server. Parses its options and wires the server to the world host
// (SimulationHost: the world library's field, ball, kicks and goals); at the end it prints a
// line per robot and the score, and writes them as JSON with --summary.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/signal_set.hpp>

#include "cli/command_line.h"
#include "world/input_check.h"
#include "world/match.h"
#include "world/monitor.h"
#include "world/server.h"
#include "world/world_host.h"

namespace {

// The wire's tick is a u32 (protocol.h): no match may run longer.
constexpr unsigned long long MAX_TICKS = 0xFFFFFFFFull;
// About 11 days of world time: far past any match, and within the ticks' limit even at the
// shortest tick a field file may set (1 ms).
constexpr double MAX_SECONDS = 1e6;

bool ParseNumber(const std::string& text, unsigned long long max, unsigned long long& value) {
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return false;
    errno = 0;
    value = std::strtoull(text.c_str(), nullptr, 10);
    return errno == 0 && value <= max;
}

}  // namespace

namespace {

std::string MatchSummaryText(const world::SimulationHost& host) {
    world::MatchSummary s;
    const world::WorldState& state = host.State();
    s.ticks = static_cast<long long>(state.tick);
    s.virtual_s = static_cast<double>(state.tick) * 0.008;
    s.red = static_cast<int>(state.score[0]);
    s.blue = static_cast<int>(state.score[1]);
    for (const world::RobotRecord& r : host.Records()) {
        world::RobotSummary robot;
        robot.name = r.name;
        robot.touches = static_cast<int>(r.ball_touches);
        robot.distance_mm = r.distance_walked;
        robot.radio_sent = static_cast<long long>(r.radio_sent);
        robot.radio_received = static_cast<long long>(r.radio_received);
        robot.radio_lost = static_cast<long long>(r.radio_lost);
        if (r.cpu) {
            for (const world::CpuObjectLine& o : r.cpu->objects) {
                world::CpuSummaryLine line;
                // A summary line is words: an object's name keeps to its letters.
                for (char c : o.object) {
                    line.object += std::isgraph(static_cast<unsigned char>(c)) ? c : '_';
                }
                if (line.object.empty()) line.object = "_";
                line.handlers = static_cast<long long>(o.handlers);
                line.cpu_percent = o.cpu_percent;
                line.p50_us = static_cast<long long>(o.p50_us);
                line.p90_us = static_cast<long long>(o.p90_us);
                line.p99_us = static_cast<long long>(o.p99_us);
                line.max_us = static_cast<long long>(o.max_us);
                line.skipped = static_cast<long long>(o.images_skipped);
                line.underruns = static_cast<long long>(o.effector_underruns);
                robot.cpu.push_back(line);
            }
        }
        s.robots.push_back(robot);
    }
    return world::WriteSummaryText(s);
}

}  // namespace

int main(int argc, char** argv) {
    world::ServerOptions server_options;
    world::SimulationOptions host_options;
    unsigned long long stop_after = 0;
    double duration_s = 0;
    std::string summary_file;
    int monitor_port = -1;  // none
    std::string record_file;
    std::string replay_file;
    std::vector<std::string> monitor_origins;
    cli::CommandLine command_line("aibo-world", "usage: aibo-world [options]\n", 2);
    auto into = [](std::string& out) {
        return [&out](const std::string& text) -> std::string {
            out = text;
            return "";
        };
    };
    unsigned long long number = 0;
    command_line.Value("--port", "N", "TCP port to listen on (default 5210; 0 picks a free one)",
                       [&](const std::string& text) -> std::string {
                           if (!ParseNumber(text, 65535, number)) {
                               return "--port needs a number from 0 to 65535";
                           }
                           server_options.port = static_cast<uint16_t>(number);
                           return "";
                       });
    command_line.Value("--bind", "ADDRESS",
                       "address to listen on (default 127.0.0.1, loopback only;\n"
                       "0.0.0.0 serves robots on other machines)",
                       into(server_options.bind_address));
    command_line.Value("--late-ms", "N",
                       "drop a robot whose input for a tick is N ms late (default 2000)",
                       [&](const std::string& text) -> std::string {
                           if (!ParseNumber(text, 3600000, number) || number == 0) {
                               return "--late-ms needs a number of milliseconds from 1";
                           }
                           host_options.late_bound = std::chrono::milliseconds(number);
                           return "";
                       });
    command_line.Flag("--freeze-on-leave",
                      "leave a robot that goes away on the field, frozen, instead of\n"
                      "taking it off",
                      [&] { host_options.freeze_on_leave = true; });
    command_line.Value("--seed", "N",
                       "seed of the world's random draws (kicks), also handed to every\n"
                       "robot in its Welcome (default 0)",
                       [&](const std::string& text) -> std::string {
                           if (!ParseNumber(text, ~0ull, number)) return "--seed needs a number";
                           host_options.seed = number;
                           return "";
                       });
    command_line.Flag("--realtime",
                      "step every 8 ms of the wall clock, reusing the last input of a\n"
                      "robot that sent nothing new (default: lock-step)",
                      [&] { host_options.realtime = true; });
    command_line.Value("--quantum", "TICKS",
                       "lock-step: the robots run up to TICKS ticks of 8 ms between two\n"
                       "exchanges with the world, which steps every tick and answers at\n"
                       "the quantum's end (default 1: every tick; at most 125)",
                       [&](const std::string& text) -> std::string {
                           if (!ParseNumber(text, world::MAX_QUANTUM, number) || number == 0) {
                               return "--quantum needs a number of ticks from 1 to " +
                                      std::to_string(world::MAX_QUANTUM);
                           }
                           host_options.quantum = static_cast<uint32_t>(number);
                           return "";
                       });
    command_line.Value("--field", "FILE",
                       "the field and physics (default: the built-in 2004 field, the\n"
                       "same as data/world/field_2004.world)",
                       [&](const std::string& text) -> std::string {
                           world::FieldLoad load = world::LoadFieldSpec(text);
                           std::string errors;
                           for (const auto& error : load.errors) {
                               errors += (errors.empty() ? "" : "\n") + error.ToString();
                           }
                           if (!load.ok()) return errors.empty() ? text + ": not a field" : errors;
                           host_options.field = load.spec;
                           return "";
                       });
    command_line.Value(
        "--place", "NAME=X,Y,DEG",
        "start the robot called NAME there (mm, mm, degrees) instead\n"
        "of its team's kick-off slot; repeatable",
        [&](const std::string& text) -> std::string {
            const size_t eq = text.find('=');
            double x = 0, y = 0, deg = 0;
            char tail = 0;
            if (eq == std::string::npos || eq == 0 ||
                std::sscanf(text.c_str() + eq + 1, "%lf,%lf,%lf%c", &x, &y, &deg, &tail) != 3 ||
                !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(deg)) {
                return "--place needs NAME=X,Y,DEG (mm, mm, degrees): " + text;
            }
            host_options.placements[text.substr(0, eq)] = world::Pose{x, y, deg * M_PI / 180.0};
            return "";
        });
    command_line.Value("--slots", "A,B,...",
                       "the robots of a match in order: A is robot 1, B robot 2 ...\n"
                       "whenever they join, and the world steps robots in id order\n"
                       "(a match repeats whatever order the processes join in)",
                       [&](const std::string& text) -> std::string {
                           host_options.slots.clear();
                           std::stringstream names(text);
                           for (std::string name; std::getline(names, name, ',');) {
                               if (name.empty() ||
                                   std::find(host_options.slots.begin(), host_options.slots.end(),
                                             name) != host_options.slots.end()) {
                                   return "--slots needs distinct names, comma-separated: " + text;
                               }
                               host_options.slots.push_back(name);
                           }
                           return "";
                       });
    command_line.Value("--max-robots", "N", "refuse robots beyond N on the field (default 32)",
                       [&](const std::string& text) -> std::string {
                           if (!ParseNumber(text, 1000, number) || number == 0) {
                               return "--max-robots needs a number from 1 to 1000";
                           }
                           host_options.max_robots = number;
                           return "";
                       });
    command_line.Value("--wait-for", "N", "step nothing until N robots have joined",
                       [&](const std::string& text) -> std::string {
                           if (!ParseNumber(text, 1000, number)) {
                               return "--wait-for needs a number of robots";
                           }
                           host_options.wait_for_robots = number;
                           return "";
                       });
    command_line.Value("--ticks", "N", "stop after N ticks of the world",
                       [&](const std::string& text) -> std::string {
                           if (!ParseNumber(text, MAX_TICKS, number) || number == 0) {
                               return "--ticks needs a number from 1 to " +
                                      std::to_string(MAX_TICKS);
                           }
                           stop_after = number;
                           return "";
                       });
    command_line.Value("--duration", "SECONDS", "stop after SECONDS of world time (ticks of 8 ms)",
                       [&](const std::string& text) -> std::string {
                           char* end = nullptr;
                           const double seconds = std::strtod(text.c_str(), &end);
                           if (end == text.c_str() || *end != 0 || !(seconds > 0) ||
                               !(seconds <= MAX_SECONDS)) {
                               std::ostringstream message;
                               message << "--duration needs a number of seconds in (0, "
                                       << MAX_SECONDS << "]";
                               return message.str();
                           }
                           duration_s = seconds;
                           return "";
                       });
    command_line.Value("--summary", "FILE",
                       "write the summary (robots, goals, touches, distance): JSON\n"
                       "for a .json file, else the text aibo-match reads",
                       into(summary_file));
    command_line.Value("--monitor", "PORT", "serve the web monitor on PORT (0 picks one; printed)",
                       [&](const std::string& text) -> std::string {
                           unsigned long long port = 0;
                           if (!ParseNumber(text, 65535, port)) {
                               return "--monitor: not a port: " + text;
                           }
                           monitor_port = static_cast<int>(port);
                           return "";
                       });
    command_line.Value("--monitor-origin", "URL",
                       "let pages from URL (e.g. http://laptop:5280; * for any)\n"
                       "control the world through the monitor; repeatable (default:\n"
                       "only the monitor's own page)",
                       [&](const std::string& text) -> std::string {
                           monitor_origins.push_back(text);
                           return "";
                       });
    command_line.Value("--record", "FILE", "record the match for the monitor (JSON lines)",
                       into(record_file));
    command_line.Value("--replay", "FILE", "serve a recording in the monitor and nothing else",
                       into(replay_file));
    if (std::optional<int> status = command_line.Parse(argc, argv)) return *status;

    // Checked once the field is known, whatever the order of the options.
    const world::FieldGeometry geometry = world::BuildGeometry(host_options.field);
    for (const auto& [name, pose] : host_options.placements) {
        std::optional<std::string> bad = world::CheckRobotName(name);
        if (!bad) {
            bad = world::RobotPlacementError(host_options.field, geometry, pose.x, pose.y,
                                             pose.heading);
        }
        if (bad) {
            std::cerr << "aibo-world: --place " << name << ": " << *bad << "\n";
            return 2;
        }
    }
    if (host_options.realtime && host_options.quantum > 1) {
        std::cerr << "aibo-world: --quantum is for lock-step; in real time the world answers "
                     "every tick\n";
        return 2;
    }
    if (duration_s > 0) {
        const auto ticks =
            static_cast<unsigned long long>(std::ceil(duration_s / host_options.field.tick_s));
        if (stop_after == 0 || ticks < stop_after) stop_after = ticks;
    }
    host_options.stop_after_ticks = stop_after;
    if (!summary_file.empty()) {
        // Found unwritable now, not after the match.
        std::ofstream probe(summary_file);
        if (!probe) {
            std::cerr << "aibo-world: --summary: cannot write " << summary_file << "\n";
            return 2;
        }
    }

    boost::asio::io_context io;
    world::MonitorOptions monitor_options;
    monitor_options.web_root = AIBO_MONITOR_WEB_ROOT;
    monitor_options.field = host_options.field;
    monitor_options.allowed_origins = monitor_origins;
    if (!record_file.empty()) monitor_options.record_path = record_file;
    // A frame every 40 ms of world time, however fast the match runs.
    monitor_options.record_every_ticks = 5;
    world::Monitor* live_monitor = nullptr;
    if (!replay_file.empty()) {
        // Replay only: no world, no robots.
        try {
            monitor_options.port = static_cast<uint16_t>(monitor_port < 0 ? 5280 : monitor_port);
            world::Monitor monitor(io, monitor_options, std::filesystem::path(replay_file));
            std::cout << "aibo-world: replaying " << replay_file << " at http://"
                      << monitor_options.bind_address << ":" << monitor.Port() << "/\n"
                      << std::flush;
            boost::asio::signal_set signals(io, SIGINT, SIGTERM);
            signals.async_wait([&](const boost::system::error_code&, int) { io.stop(); });
            io.run();
        } catch (const std::exception& e) {
            std::cerr << "aibo-world: --replay: " << e.what() << "\n";
            return 2;
        }
        return 0;
    }
    world::Server* running = nullptr;
    bool stopping = false;
    host_options.on_step = [&](const world::WorldState& state) {
        if (live_monitor) live_monitor->OnWorldStep(state.tick);
        // Progress for a person or aibo-match: a line per second of world time.
        if (state.tick % 125 == 0) {
            std::cout << "tick " << state.tick << " score red " << state.score[0] << " blue "
                      << state.score[1] << "\n"
                      << std::flush;
        }
        if (stop_after == 0 || stopping || state.tick < stop_after) return;
        stopping = true;
        std::cerr << "aibo-world: " << state.tick << " ticks done; stopping\n";
        // Not from inside the step: the server is still sending this tick.
        boost::asio::post(io, [&] {
            if (running) running->Stop();
            io.stop();
        });
    };
    world::SimulationHost host(host_options);
    try {
        world::Server server(io, server_options, host);
        running = &server;
        // The monitor (and the recording) on the same thread as the world.
        std::unique_ptr<world::Monitor> monitor;
        if (monitor_port >= 0 || !record_file.empty()) {
            monitor_options.port = static_cast<uint16_t>(monitor_port < 0 ? 0 : monitor_port);
            // A click on a robot: the host asks the robot for its camera and serves the last
            // image it sent; 404 until the first arrives (the page polls).
            monitor_options.camera_png = [&host](int robot_id) { return host.CameraPng(robot_id); };
            try {
                monitor = std::make_unique<world::Monitor>(io, monitor_options, host);
                live_monitor = monitor.get();
            } catch (const std::runtime_error& e) {
                std::cerr << "aibo-world: " << e.what() << "\n";
                return 2;
            }
            if (monitor_port >= 0) {
                std::cout << "aibo-world: monitor at http://" << monitor_options.bind_address << ":"
                          << monitor->Port() << "/\n"
                          << std::flush;
            }
        }
        // On stderr with the other log lines, and on stdout, flushed, where
        // aibo-match reads the port.
        std::cerr << "aibo-world: listening on " << server_options.bind_address << ":"
                  << server.Port() << "\n";
        std::cout << "aibo-world: listening on " << server_options.bind_address << ":"
                  << server.Port() << "\n"
                  << std::flush;
        boost::asio::signal_set signals(io, SIGINT, SIGTERM);
        signals.async_wait([&](const boost::system::error_code&, int) {
            std::cerr << "aibo-world: stopping\n";
            server.Stop();
            io.stop();
        });
        io.run();
        running = nullptr;
    } catch (const boost::system::system_error& error) {
        std::cerr << "aibo-world: cannot listen on " << server_options.bind_address << ":"
                  << server_options.port << ": " << error.code().message() << "\n";
        return 1;
    }
    std::cout << host.SummaryText() << std::flush;
    if (!summary_file.empty()) {
        // JSON for a .json file, else the text aibo-match reads (world/match.h).
        std::ofstream out(summary_file);
        const bool json = summary_file.size() > 5 &&
                          summary_file.compare(summary_file.size() - 5, 5, ".json") == 0;
        out << (json ? host.SummaryJson() : MatchSummaryText(host));
        if (!out) {
            std::cerr << "aibo-world: --summary: cannot write " << summary_file << "\n";
            return 1;
        }
    }
    return 0;
}
