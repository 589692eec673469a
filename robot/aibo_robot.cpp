// aibo-robot: boots one robot's memory-stick tree and runs it.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <vector>
#include <string>
#include <malloc.h>
#include <unistd.h>

#include "aperios/cpu.h"
#include "aperios/crash.h"
#include "cli/command_line.h"
#include "aperios/ms_path.h"
#include "aperios/runner.h"
#include "body/body_state.h"
#include "body/power.h"
#include "body/psd.h"
#include "body/touch.h"
#include "body/virtual_robot.h"
#include "camera/camera_source.h"
#include "camera/fbk_image_vector.h"
#include "net/ip_stack.h"
#include "net/tcp_gateway.h"
#include "net/process_net.h"
#include "sound/audio_robot.h"
#include "find_races.h"
#include "sense_record.h"
#include "world/field.h"
#include "world/step.h"
#include "embedded_world.h"
#include "world_link.h"

namespace {

bool ParseDouble(const std::string& text, double* value) {
    char* end = nullptr;
    *value = std::strtod(text.c_str(), &end);
    return end != text.c_str() && *end == 0 && *value >= 0;
}

}  // namespace

int main(int argc, char** argv) {
    // llvmpipe allocates its scene's memory for every band it draws and frees it after; by
    // default glibc hands blocks that large back to the kernel and faults them in again
    // the next time. Kept in the process.
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    mallopt(M_TOP_PAD, 16 << 20);
    aperios::RunnerOptions options;
    bool print_hash = false;
    std::string outputs_file;
    std::string joints_file;
    std::string body_file;
    double pause_at = -1;
    std::string speaker_wav;
    std::string mic_wav;
    openr::image::CameraSourceOptions camera;
    camera.scene_path = std::string(AIBO_DATA_DIR) + "/scenes/field_2004.scene";
    std::string scenario_file;
    std::vector<openr::image::BallMove> ball_moves;
    std::vector<openr::body::BodyMove> body_moves;
    bool lifted = false;
    double slip = 0.0;
    unsigned long long slip_seed = 0;
    double start[3] = {0, 0, 0};
    bool start_given = false;
    bool world_given = false;
    aibo_robot::WorldLinkOptions world_options;
    world_options.name.clear();
    openr::net::NetConfig net;
    std::optional<openr::net::Ip4> net_ip;
    aperios::CpuModel cpu_model = aperios::CpuModel::Fixed;
    std::optional<double> cpu_factor;
    std::string cpu_costs_file;
    std::string cpu_replay_file;
    int find_races = 0;
    std::string record_file;
    std::string replay_file;
    char exit_text[200];
    std::snprintf(exit_text, sizeof exit_text,
                  "\nexit status: 0 clean end, 1 usage, %d bad input (nothing started), %d an "
                  "object crashed, %d a race found (--find-races)\n",
                  aperios::EXIT_BAD_INPUT, aperios::EXIT_OBJECT_CRASHED,
                  aibo_robot::EXIT_RACE_FOUND);
    cli::CommandLine command_line(
        "aibo-robot",
        "usage: aibo-robot MS_DIR [options]\n"
        "Boots the OPEN-R objects of a memory-stick tree (MS_DIR/OPEN-R/MW/CONF/OBJECT.CFG)\n"
        "on the emulated ERS-210 and runs them in virtual time.\n\n",
        1);
    command_line.Epilogue(exit_text);
    command_line.Value(
        "--duration", "SECONDS", "stop after this much virtual time (default: until SIGINT)",
        [&](const std::string& text) -> std::string {
            double number = 0;
            // Up to about 31 years: the microseconds of virtual time must fit their int64.
            if (!ParseDouble(text, &number) || !(number >= 0.0 && number <= 1e9)) {
                return "--duration: not a number of seconds from 0 to 1e9: " + text;
            }
            options.duration_s = number;
            return "";
        });
    command_line.Value("--watchdog", "SECONDS",
                       "end the run when one entry runs this long (wall time;\n"
                       "default 30, 0: off)",
                       [&](const std::string& text) -> std::string {
                           double number = 0;
                           if (!ParseDouble(text, &number) || !(number >= 0.0 && number <= 1e6)) {
                               return "--watchdog: not a number of seconds from 0 (off) to 1e6: " +
                                      text;
                           }
                           options.watchdog.entry_limit_s = number;
                           return "";
                       });
    command_line.Flag("--realtime", "pace virtual time to the wall clock",
                      [&] { options.realtime = true; });
    command_line.Value("--design", "NAME",
                       "robot design for [NAME] config sections (default ERS-210)",
                       [&](const std::string& text) -> std::string {
                           options.design = text;
                           return "";
                       });
    command_line.Value("--message-cost", "US",
                       "virtual microseconds one message costs (default " +
                           std::to_string(aperios::KernelOptions().message_cost) + ")",
                       [&](const std::string& text) -> std::string {
                           double number = 0;
                           if (!ParseDouble(text, &number)) {
                               return "--message-cost: not a number: " + text;
                           }
                           options.message_cost = static_cast<aperios::Micros>(number);
                           return "";
                       });
    auto trace_to = [](std::string& file) {
        return [&file](const std::string& text) -> std::string {
            file = text;
            return "";
        };
    };
    command_line.Kind("--trace", "", "FILE",
                      "write one line per dispatched message to FILE (also\n"
                      "--trace messages=FILE)",
                      trace_to(options.trace_file));
    command_line.Kind("--trace", "messages", "FILE", "the same as --trace FILE",
                      trace_to(options.trace_file));
    command_line.Kind("--trace", "outputs", "FILE", "what the effector sets, as CSV",
                      trace_to(outputs_file));
    command_line.Kind("--trace", "joints", "FILE",
                      "each joint's command and measured angle, as CSV", trace_to(joints_file));
    command_line.Kind("--trace", "body", "FILE",
                      "the body's pose, stance and camera height, as CSV", trace_to(body_file));
    command_line.Flag("--trace-hash",
                      "print a hash of the whole run at the end (stderr), and of its\n"
                      "outcome (each object's console; what --find-races compares)",
                      [&] { print_hash = true; });
    command_line.Value("--pause-at", "SECONDS", "press the pause switch at this virtual time",
                       [&](const std::string& text) -> std::string {
                           double number = 0;
                           if (!ParseDouble(text, &number)) {
                               return "--pause-at: not a number of seconds: " + text;
                           }
                           pause_at = number;
                           return "";
                       });
    command_line.Flag("--lifted", "hold the body in the air: no paw touches the ground",
                      [&] { lifted = true; });
    command_line.Value("--slip", "SIGMA",
                       "the body's move each frame slips by SIGMA of itself (a fraction,\n"
                       "seeded by --slip-seed; default 0: the contacts hold exactly)",
                       [&](const std::string& text) -> std::string {
                           char* end = nullptr;
                           slip = std::strtod(text.c_str(), &end);
                           if (end == text.c_str() || *end != 0 || !(slip >= 0.0) || slip > 1.0)
                               return "--slip: expected a fraction from 0 to 1: " + text;
                           return "";
                       });
    command_line.Value("--slip-seed", "N", "the seed of --slip's noise (default 0)",
                       [&](const std::string& text) -> std::string {
                           char* end = nullptr;
                           slip_seed = std::strtoull(text.c_str(), &end, 10);
                           if (end == text.c_str() || *end != 0)
                               return "--slip-seed: not a number: " + text;
                           return "";
                       });
    command_line.Value("--press", "NAME@T+D",
                       "press a touch sensor (head, head-front, chin, back) at T s\n"
                       "for D s; repeatable",
                       [&](const std::string& text) -> std::string {
                           std::string error;
                           std::optional<openr::body::Press> press =
                               openr::body::ParsePress(text, &error);
                           if (!press) return "--press: " + error;
                           openr::body::ProcessTouch().Schedule(*press);
                           return "";
                       });
    command_line.Value(
        "--start", "X,Y,DEG",
        "start on the field at X, Y mm facing DEG (default 0,0,0:\n"
        "the centre, facing +x)",
        [&](const std::string& text) -> std::string {
            start_given = true;
            char* end = nullptr;
            const char* at = text.c_str();
            for (int k = 0; k < 3; ++k) {
                start[k] = std::strtod(at, &end);
                bool separator_ok = k < 2 ? *end == ',' : *end == 0;
                if (end == at || !separator_ok || !std::isfinite(start[k])) {
                    return "--start: expected X,Y,DEG (mm, mm, degrees): " + text;
                }
                at = end + 1;
            }
            const openr::body::EmbeddedField field;
            if (std::fabs(start[0]) >= field.half_length_mm ||
                std::fabs(start[1]) >= field.half_width_mm) {
                char message[256];
                std::snprintf(message, sizeof message,
                              "--start: %s is outside the field's walls (|x| < %g, |y| < %g mm)",
                              text.c_str(), field.half_length_mm, field.half_width_mm);
                return message;
            }
            return "";
        });
    command_line.Value("--move-at", "T,X,Y,DEG",
                       "at T seconds pick the robot up and put it at X, Y mm facing\n"
                       "DEG (a kidnapping; repeatable; not with --world)",
                       [&](const std::string& text) -> std::string {
                           openr::body::BodyMove move;
                           std::string error;
                           if (!openr::body::ParseBodyMove(text, &move, &error)) {
                               return "--move-at: " + error;
                           }
                           body_moves.push_back(move);
                           return "";
                       });
    command_line.Value("--speaker-wav", "FILE",
                       "write what the speaker plays to FILE (WAV, its own format)",
                       [&](const std::string& text) -> std::string {
                           speaker_wav = text;
                           return "";
                       });
    command_line.Value("--mic-wav", "FILE",
                       "the mic hears FILE (WAV, 16000 Hz 16-bit, mono or stereo),\n"
                       "then silence (default: silence)",
                       [&](const std::string& text) -> std::string {
                           mic_wav = text;
                           return "";
                       });

    command_line.Section("the robot's CPU and the order of messages (docs/cpu.md):");
    command_line.Value(
        "--cpu", "MODEL",
        "ers210, ers210a or host: each handler's CPU time on the host,\n"
        "scaled for the model, keeps its object busy (its messages wait,\n"
        "images it was too busy for are skipped); a report at the end,\n"
        "and with --world to the world once a virtual second (the monitor)\n"
        "(default: every message costs --message-cost, deterministic)",
        [&](const std::string& text) -> std::string {
            std::optional<aperios::CpuModel> model = aperios::ParseCpuModel(text.c_str());
            if (!model) return "--cpu: ers210, ers210a, host or fixed, not " + text;
            cpu_model = *model;
            return "";
        });
    command_line.Value("--cpu-factor", "X",
                       "scale the host's CPU time by X instead of the model's factor",
                       [&](const std::string& text) -> std::string {
                           double number = 0;
                           if (!ParseDouble(text, &number) || number <= 0) {
                               return "--cpu-factor: not a positive number: " + text;
                           }
                           cpu_factor = number;
                           return "";
                       });
    command_line.Value("--cpu-costs", "FILE", "write each handler's cost to FILE (one line each)",
                       [&](const std::string& text) -> std::string {
                           cpu_costs_file = text;
                           return "";
                       });
    command_line.Value("--cpu-replay", "FILE",
                       "take each handler's cost from FILE (from --cpu-costs): the\n"
                       "measured run again, message for message",
                       [&](const std::string& text) -> std::string {
                           cpu_replay_file = text;
                           return "";
                       });
    command_line.Value(
        "--schedule-seed", "S",
        "deliver the messages due at one time all at that time, in an order\n"
        "drawn from S among those the OPEN-R rules leave unordered (from\n"
        "different objects, or for different services); 0: the default\n"
        "order (without the option each waits the one before's cost)",
        [&](const std::string& text) -> std::string {
            char* end = nullptr;
            options.schedule_seed = std::strtoull(text.c_str(), &end, 10);
            options.group_ties = true;
            if (end == text.c_str() || *end != 0) return "--schedule-seed: not a number: " + text;
            return "";
        });
    command_line.Value(
        "--find-races", "N",
        "run seeds 0..N of this run as child processes; report the first\n"
        "whose outcome differs from seed 0's, with the two message orders",
        [&](const std::string& text) -> std::string {
            double number = 0;
            if (!ParseDouble(text, &number) || number < 1 || number > 100000) {
                return "--find-races: a count of seeds from 1: " + text;
            }
            find_races = static_cast<int>(number);
            return "";
        });
    command_line.Section("camera (OVirtualRobotComm.FbkImageSensor, on the embedded field):");
    command_line.Value("--scene", "FILE",
                       "the field (default " + std::string(AIBO_DATA_DIR) +
                           "/scenes/field_2004.scene)",
                       [&](const std::string& text) -> std::string {
                           camera.scene_path = text;
                           return "";
                       });
    command_line.Value("--scenario", "FILE",
                       "the ball and robots; the first robot is this one (default:\n"
                       "no ball, this robot at the centre facing the +x goal)",
                       [&](const std::string& text) -> std::string {
                           scenario_file = text;
                           return "";
                       });
    command_line.Value("--ball-at", "T,X,Y", "at T seconds the ball is at X,Y mm (repeatable)",
                       [&](const std::string& text) -> std::string {
                           openr::image::BallMove move;
                           if (!openr::image::ParseBallMove(text, &move)) {
                               char message[256];
                               std::snprintf(message, sizeof message,
                                             "--ball-at: not T,X,Y (s from 0 to %g, mm within %g "
                                             "of the centre): %s",
                                             openr::image::MAX_BALL_MOVE_S,
                                             openr::image::MAX_BALL_MOVE_MM, text.c_str());
                               return message;
                           }
                           ball_moves.push_back(move);
                           return "";
                       });
    command_line.Value("--camera-profile", "P", "ideal, paper, full (default) or a profile file",
                       [&](const std::string& text) -> std::string {
                           camera.profile = text;
                           return "";
                       });
    command_line.Value("--dump-frames", "DIR",
                       "every 25th image as DIR/frame_N.png: render, CMOS image,\n"
                       "colour classes; layers H, M, L",
                       [&](const std::string& text) -> std::string {
                           camera.dump_dir = text;
                           return "";
                       });
    command_line.Value("--dump-every", "N", "dump every Nth image instead",
                       [&](const std::string& text) -> std::string {
                           double number = 0;
                           if (!ParseDouble(text, &number) || number < 1) {
                               return "--dump-every: not a positive count: " + text;
                           }
                           camera.dump_every = static_cast<int>(number);
                           return "";
                       });

    command_line.Section("the robot's senses, recorded and replayed (docs/record.md):");
    command_line.Value("--record", "FILE",
                       "write every sensor and image vector the objects receive, the\n"
                       "effector's outputs and the true pose and ball to FILE (a sense\n"
                       "log: zstd chunks, an index at the end)",
                       [&](const std::string& text) -> std::string {
                           record_file = text;
                           return "";
                       });
    command_line.Value("--replay", "FILE",
                       "feed the sensor and image vectors of FILE (a sense log) to the\n"
                       "objects at their logged times in place of the body's and the\n"
                       "camera's; the effector's outputs are compared with the log's\n"
                       "(default --duration: the log's)",
                       [&](const std::string& text) -> std::string {
                           replay_file = text;
                           return "";
                       });

    command_line.Section("world server (aibo-world):");
    command_line.Value("--world", "HOST:PORT",
                       "join the world there: it places the robot (its start pose\n"
                       "replaces --start), moves it each 8 ms frame in lock-step, and\n"
                       "the camera draws its ball and robots (replacing --scenario's)",
                       [&](const std::string& text) -> std::string {
                           if (!aibo_robot::ParseWorldAddress(text, &world_options)) {
                               return "--world: expected HOST:PORT: " + text;
                           }
                           world_given = true;
                           return "";
                       });
    command_line.Value("--name", "NAME",
                       "the robot's name in the world (default: MS_DIR's last part)",
                       [&](const std::string& text) -> std::string {
                           world_options.name = text;
                           if (world_options.name.empty() ||
                               world_options.name.size() > world::MAX_NAME_LENGTH) {
                               return "--name: 1 to " + std::to_string(world::MAX_NAME_LENGTH) +
                                      " characters";
                           }
                           return "";
                       });
    command_line.Value("--team", "red|blue", "its team (default red)",
                       [&](const std::string& team) -> std::string {
                           if (team == "red") {
                               world_options.team = world::Team::Red;
                           } else if (team == "blue") {
                               world_options.team = world::Team::Blue;
                           } else {
                               return "--team: red or blue, not " + team;
                           }
                           return "";
                       });
    command_line.Value("--world-timeout", "S",
                       "a world silent this long is gone: stop (default 600)",
                       [&](const std::string& text) -> std::string {
                           double number = 0;
                           if (!ParseDouble(text, &number) || number <= 0) {
                               return "--world-timeout: not a number of seconds: " + text;
                           }
                           world_options.timeout =
                               std::chrono::milliseconds(static_cast<long long>(number * 1e3));
                           return "";
                       });

    command_line.Section("network (the IPStack object, over the host's sockets):");
    command_line.Value("--net-port-offset", "K",
                       "the robot's port P is served on host port P + K (default 0)",
                       [&](const std::string& text) -> std::string {
                           char* end = nullptr;
                           long offset = std::strtol(text.c_str(), &end, 10);
                           if (end == text.c_str() || *end != 0 || offset < -65535 ||
                               offset > 65535) {
                               return "--net-port-offset: an integer from -65535 to 65535, not " +
                                      text;
                           }
                           net.port_offset = static_cast<int>(offset);
                           return "";
                       });
    command_line.Value("--net-ip", "ADDR",
                       "the robot's own address (default: ETHER_IP of its\n"
                       "WLANCONF.TXT, else 10.0.1.100); aibo-match gives each its own",
                       [&](const std::string& text) -> std::string {
                           openr::net::Ip4 address = 0;
                           if (!openr::net::ParseIp4(text, &address)) {
                               return "--net-ip: not an IPv4 address: " + text;
                           }
                           net_ip = address;
                           return "";
                       });
    command_line.Value("--net-bind", "ADDR",
                       "host address the robot's ports are served on (default\n"
                       "127.0.0.1)",
                       [&](const std::string& text) -> std::string {
                           net.bind_address = text;
                           openr::net::Ip4 ignored = 0;
                           if (!openr::net::ParseIp4(net.bind_address, &ignored)) {
                               return "--net-bind: not an IPv4 address: " + net.bind_address;
                           }
                           return "";
                       });
    command_line.Value("--net-route", "A=HOST",
                       "the robot's packets to address A go to HOST (default: every\n"
                       "address but the robot's own and 127.x goes to 127.0.0.1);\n"
                       "repeatable (the robot's own addresses:\n"
                       "MS/OPEN-R/SYSTEM/CONF/WLANCONF.TXT, its host table:\n"
                       "MS/OPEN-R/SYSTEM/CONF/HOSTS)",
                       [&](const std::string& text) -> std::string {
                           size_t eq = text.find('=');
                           openr::net::Ip4 from = 0;
                           openr::net::Ip4 to = 0;
                           if (eq == std::string::npos ||
                               !openr::net::ParseIp4(text.substr(0, eq), &from) ||
                               !openr::net::ParseIp4(text.substr(eq + 1), &to)) {
                               return "--net-route: expected A.B.C.D=E.F.G.H: " + text;
                           }
                           net.routes[from] = text.substr(eq + 1);
                           return "";
                       });
    command_line.Positional([&](const std::string& arg) -> std::string {
        if (!options.ms_dir.empty()) return "more than one MS_DIR given";
        options.ms_dir = arg;
        return "";
    });
    if (std::optional<int> status = command_line.Parse(argc, argv)) return *status;
    if (options.ms_dir.empty()) {
        std::fputs(command_line.Help().c_str(), stderr);
        return 1;
    }
    setvbuf(stdout, nullptr, _IOLBF, 0);
    if (find_races > 0) {
        return aibo_robot::FindRaces(
            "/proc/self/exe", command_line.Arguments(argc, argv, aibo_robot::ChildSetsItself),
            find_races);
    }
    aperios::InstallCrashHandlers("aibo-robot");

    // The senses' log: one to replay is checked whole before anything boots.
    std::unique_ptr<aibo_robot::SenseReplay> replay;
    if (!replay_file.empty()) {
        replay = std::make_unique<aibo_robot::SenseReplay>();
        std::string error;
        if (!replay->Open(replay_file, &error)) {
            std::fprintf(stderr, "aibo-robot: --replay: %s\n", error.c_str());
            return aperios::EXIT_BAD_INPUT;
        }
        replay->SetNotice([](const std::string& line) {
            std::fprintf(stderr, "aibo-robot: --replay: %s\n", line.c_str());
        });
        if (!options.duration_s && replay->DurationS() > 0) {
            options.duration_s = replay->DurationS();
        }
    }
    std::unique_ptr<aibo_robot::SenseRecorder> recorder;
    if (!record_file.empty()) {
        recorder = std::make_unique<aibo_robot::SenseRecorder>();
        sense_log::LogMeta meta;
        meta.tree = options.ms_dir;
        meta.duration_s = options.duration_s.value_or(0.0);
        meta.image_vector_bytes = openr::image::FbkImageVectorBytes();
        std::string error;
        if (!recorder->Open(record_file, meta, &error)) {
            std::fprintf(stderr, "aibo-robot: --record: %s\n", error.c_str());
            return 1;
        }
    }

    // The world, when there is one, says where the robot stands before anything boots.
    std::unique_ptr<aibo_robot::WorldLink> world_link;
    if (world_given) {
        if (world_options.name.empty()) {
            world_options.name =
                std::filesystem::path(options.ms_dir).lexically_normal().filename().string();
            if (world_options.name.empty()) {
                world_options.name = std::filesystem::path(options.ms_dir)
                                         .lexically_normal()
                                         .parent_path()
                                         .filename()
                                         .string();
            }
            if (world_options.name.empty()) world_options.name = "aibo";
            if (world_options.name.size() > world::MAX_NAME_LENGTH) {
                world_options.name.resize(world::MAX_NAME_LENGTH);
            }
        }
        world_link = std::make_unique<aibo_robot::WorldLink>();
        std::string error;
        std::optional<world::Welcome> welcome = world_link->Connect(world_options, &error);
        if (!welcome) {
            std::fprintf(stderr, "aibo-robot: --world %s:%u: %s\n", world_options.host.c_str(),
                         static_cast<unsigned>(world_options.port), error.c_str());
            return aperios::EXIT_BAD_INPUT;
        }
        if (!body_moves.empty()) {
            std::fprintf(stderr,
                         "aibo-robot: --move-at: the world places the robot; a referee "
                         "or a scenario of the world's moves it\n");
            return aperios::EXIT_BAD_INPUT;
        }
        if (start_given) {
            std::fprintf(stderr, "aibo-robot: --start is ignored: the world places the robot\n");
        }
        // The camera draws the world's field: the walls, goals and lines its ball bounces off.
        if (!welcome->field.empty()) {
            const world::FieldLoad field = world::ParseFieldSpec(welcome->field, "the world's field");
            if (!field.ok()) {
                std::fprintf(stderr, "aibo-robot: --world: %s\n",
                             field.errors.front().ToString().c_str());
                return aperios::EXIT_BAD_INPUT;
            }
            camera.field = field.spec;
        }
        start_given = true;
        start[0] = welcome->start.x;
        start[1] = welcome->start.y + 0.0;  // no "-0 mm" in the line below
        start[2] = welcome->start.heading * 180.0 / 3.14159265358979;
        std::fprintf(stderr,
                     "aibo-robot: joined the world at %s:%u as robot %u (%s), at %.0f, %.0f mm, "
                     "%.0f deg\n",
                     world_options.host.c_str(), static_cast<unsigned>(world_options.port),
                     welcome->robot_id, world_options.name.c_str(), start[0], start[1], start[2]);
    }

    std::unique_ptr<openr::body::VirtualRobot> robot;
    std::unique_ptr<openr::sound::VirtualAudio> audio;
    std::vector<std::uint8_t> mic_samples;
    if (!mic_wav.empty()) {
        std::string error;
        if (!openr::sound::VirtualAudio::ReadMicWav(mic_wav, &mic_samples, &error)) {
            std::fprintf(stderr, "aibo-robot: --mic-wav: %s\n", error.c_str());
            return aperios::EXIT_BAD_INPUT;
        }
    }
    // The embedded field and the camera: bad files are bad input, found
    // before anything starts.
    std::unique_ptr<openr::image::EmbeddedField> field;
    world::FieldSpec embedded_spec;
    std::unique_ptr<aibo_robot::EmbeddedWorld> embedded_world;
    std::unique_ptr<openr::image::CameraImageSource> camera_source;
    std::unique_ptr<openr::body::ImageSource> image_source;
    try {
        camera::WorldState scenario;
        if (!scenario_file.empty()) scenario = camera::LoadScenario(scenario_file);
        // The scenario's first robot is this one: where it starts, unless
        // --start says otherwise.
        if (!scenario.robots.empty() && !start_given) {
            start[0] = scenario.robots[0].x;
            start[1] = scenario.robots[0].y;
            start[2] = scenario.robots[0].heading * 180.0 / 3.14159265358979;
        }
        field = std::make_unique<openr::image::EmbeddedField>(std::move(scenario), ball_moves);
        if (world_link) world_link->SetField(field.get());
        openr::image::EmbeddedField* f = field.get();
        camera_source = std::make_unique<openr::image::CameraImageSource>(
            camera, [f] { return f->CameraNow(); },
            [f](aperios::Micros at, camera::WorldState& out) { f->StateAt(at, out); });
        if (world_link) world_link->SetCamera(camera_source.get());
        // With no world, the field the camera draws is the one the body walks on: its walls,
        // goals and posts stop it (EmbeddedWorld) and its walls meet the PSD's ray.
        if (!world_link) {
            embedded_spec = camera_source->Scene().field.value_or(world::DefaultField2004());
            openr::body::SetProcessField(openr::body::FieldOfWalls(
                embedded_spec.HalfLength() + embedded_spec.wall_margin,
                embedded_spec.HalfWidth() + embedded_spec.wall_margin, embedded_spec.wall_height));
            // Put down where the world's referee could put it: not on a goal post.
            if (std::optional<std::string> refused = world::RobotPlacementError(
                    embedded_spec, world::BuildGeometry(embedded_spec), start[0], start[1],
                    start[2] * 3.14159265358979 / 180.0)) {
                std::fprintf(stderr, "aibo-robot: --start %g,%g,%g: %s\n", start[0], start[1],
                             start[2], refused->c_str());
                return 1;
            }
        }
        image_source = std::move(camera_source);
        if (replay) image_source = replay->ImageSource(std::move(image_source));
        if (recorder) {
            image_source = std::make_unique<aibo_robot::RecordingImageSource>(
                std::move(image_source), recorder.get());
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "aibo-robot: %s\n", e.what());
        return aperios::EXIT_BAD_INPUT;
    }
    if (!camera.dump_dir.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(camera.dump_dir, ec);
        if (ec) {
            std::fprintf(stderr, "aibo-robot: --dump-frames: cannot make %s: %s\n",
                         camera.dump_dir.c_str(), ec.message().c_str());
            return 1;
        }
    }
    // The CSV traces: none, or a file that opens, with its header line.
    auto open_csv = [](const std::string& path, const char* header) {
        std::unique_ptr<std::ofstream> out;
        if (path.empty()) return out;
        out = std::make_unique<std::ofstream>(path);
        if (!*out) {
            std::fprintf(stderr, "aibo-robot: cannot write %s\n", path.c_str());
            std::exit(1);
        }
        *out << header;
        return out;
    };
    std::unique_ptr<std::ofstream> outputs =
        open_csv(outputs_file, openr::body::EFFECTOR_CSV_HEADER);
    std::unique_ptr<std::ofstream> joints = open_csv(joints_file, openr::body::JOINTS_CSV_HEADER);
    std::unique_ptr<std::ofstream> body = open_csv(body_file, openr::body::BODY_CSV_HEADER);
    std::unique_ptr<openr::net::IpStack> ip_stack;
    std::unique_ptr<openr::net::TcpGateway> gateway;
    options.system_files = {"/MS/OPEN-R/SYSTEM/OBJS/TCPGW.BIN"};
    options.install_system_objects = [&robot, &audio, &mic_samples, &speaker_wav, &outputs, &joints,
                                      &body, &image_source, &world_link, &recorder, &replay,
                                      &field, &ip_stack, &gateway, &net, &net_ip, &body_moves,
                                      pause_at, lifted, start, &embedded_spec, &embedded_world,
                                      slip, slip_seed](aperios::Kernel& kernel) {
        robot = std::make_unique<openr::body::VirtualRobot>(kernel);
        robot->SetImageSource(std::move(image_source));
        if (lifted) openr::body::ProcessBody().SetLifted(true);
        openr::body::ProcessBody().SetSlip(slip, slip_seed);
        robot->SetNoticeSink([](const std::string& text) {
            std::fprintf(stderr, "aibo-robot: %s\n", text.c_str());
        });
        openr::body::ProcessBody().SetStart(start[0], start[1],
                                            start[2] * 3.14159265358979 / 180.0);
        if (joints) {
            std::ofstream* out = joints.get();
            robot->SetJointSink([out](const std::string& line) { *out << line; });
        }
        if (body) {
            std::ofstream* out = body.get();
            robot->SetBodySink([out](const std::string& line) { *out << line; });
        }
        if (outputs || recorder || replay) {
            std::ofstream* out = outputs.get();
            aibo_robot::SenseRecorder* rec = recorder.get();
            aibo_robot::SenseReplay* rep = replay.get();
            robot->SetEventSink([out, rec, rep](const openr::body::EffectorEvent& e) {
                if (out) *out << openr::body::EffectorCsvLine(e);
                if (rec) rec->OnOutput(e);
                if (rep) rep->OnOutput(e);
            });
        }
        if (recorder || replay) {
            // A replay's vectors first, so that a replay can be recorded again.
            aibo_robot::SenseRecorder* rec = recorder.get();
            aibo_robot::SenseReplay* rep = replay.get();
            const openr::image::EmbeddedField* f = field.get();
            robot->SetSensorHook([rec, rep, f](aperios::Micros now, OSensorFrameVectorData* vector,
                                               std::size_t size) {
                if (rep) rep->OnSensors(now, vector, size);
                if (!rec) return;
                sense_log::TruthRecord truth;
                truth.at_us = now;
                const openr::body::BodyPose pose = openr::body::ProcessBody().Pose();
                truth.x_mm = pose.x_mm;
                truth.y_mm = pose.y_mm;
                truth.heading_rad = pose.heading_rad;
                camera::WorldState world;
                f->StateAt(now, world);
                truth.has_ball = world.has_ball;
                truth.ball_x_mm = world.ball.position[0];
                truth.ball_y_mm = world.ball.position[1];
                rec->OnSensors(now, vector, size, truth);
            });
        }
        if (world_link) {
            aibo_robot::WorldLink* link = world_link.get();
            robot->SetFrameHook([link](longword) { link->OnFrame(); });
        } else {
            embedded_world = std::make_unique<aibo_robot::EmbeddedWorld>(
                embedded_spec, start[0], start[1], start[2] * 3.14159265358979 / 180.0);
            aibo_robot::EmbeddedWorld* w = embedded_world.get();
            // A kidnapping (--move-at) puts the body down after the frame's step, and the
            // field's physics goes on from there.
            std::shared_ptr<openr::body::BodyMoves> moves;
            if (!body_moves.empty()) moves = std::make_shared<openr::body::BodyMoves>(body_moves);
            aperios::Kernel* k = &kernel;
            robot->SetFrameHook([w, moves, k](longword) {
                w->OnFrame();
                if (moves && moves->Apply(k->Now(), openr::body::ProcessBody())) {
                    const openr::body::BodyPose p = openr::body::ProcessBody().Pose();
                    w->Place(p.x_mm, p.y_mm, p.heading_rad);
                }
            });
        }
        OID oid = robot->Install();
        if (pause_at >= 0) robot->SchedulePause(static_cast<aperios::Micros>(pause_at * 1e6));
        audio = std::make_unique<openr::sound::VirtualAudio>(kernel);
        std::string error;
        if (!speaker_wav.empty() && !audio->SetSpeakerWav(speaker_wav, &error)) {
            std::fprintf(stderr, "aibo-robot: %s\n", error.c_str());
            std::exit(1);
        }
        audio->SetMicSamples(std::move(mic_samples));
        OID audio_oid = audio->Install();
        // The network: the tree's WLAN settings and host table, mapped onto the host.
        std::vector<std::string> net_errors;
        const std::filesystem::path ms_root =
            aperios::ProcessMsRoot() ? aperios::ProcessMsRoot()->Root() : ".";
        openr::net::NetConfig loaded = openr::net::LoadNetConfig(ms_root, &net_errors);
        // Remote Processing: the TCPGateway's links, the robot's side or the PC's.
        std::vector<openr::net::GatewayLine> gateway_lines;
        bool wants_gateway = false;
        aperios::MsPath ms(ms_root);
        for (const char* name : {"ROBOTGW.CFG", "HOSTGW.CFG"}) {
            if (auto file = ms.Resolve(std::string("/MS/OPEN-R/MW/CONF/") + name)) {
                wants_gateway = true;
                std::ifstream in(*file, std::ios::binary);
                std::string text((std::istreambuf_iterator<char>(in)),
                                 std::istreambuf_iterator<char>());
                for (openr::net::GatewayLine& l :
                     openr::net::ParseGatewayConfig(text, file->string(), &net_errors)) {
                    gateway_lines.push_back(std::move(l));
                }
            }
        }
        for (const std::string& e : net_errors) std::fprintf(stderr, "%s\n", e.c_str());
        if (!net_errors.empty()) {
            std::fprintf(stderr, "aibo-robot: %zu error(s); no object was started\n",
                         net_errors.size());
            std::exit(aperios::EXIT_BAD_INPUT);
        }
        if (net_ip) loaded.address = *net_ip;
        loaded.port_offset = net.port_offset;
        loaded.bind_address = net.bind_address;
        loaded.routes = net.routes;
        ip_stack = std::make_unique<openr::net::IpStack>(kernel, std::move(loaded));
        ip_stack->SetInterruptCheck([] { return aperios::Runner::Interrupted(); });
        ip_stack->Install();
        if (world_link) world_link->SetStack(ip_stack.get());
        // libERA201D1 (linked into objects) reports the same settings.
        openr::net::SetProcessNetConfig(ip_stack->Config());
        // The stack gets no lifecycle hooks: it is up before any object's DoInit
        // and goes with the process.
        std::vector<OID> system{oid, audio_oid};
        if (wants_gateway) {
            gateway = std::make_unique<openr::net::TcpGateway>(kernel);
            system.push_back(gateway->Install(gateway_lines));
        }
        return system;
    };
    options.poll_io = [&ip_stack](aperios::Micros max_wait) {
        if (ip_stack) {
            ip_stack->Poll(max_wait);
        } else if (max_wait > 0) {
            usleep(static_cast<useconds_t>(max_wait));
        }
    };
    aperios::Runner runner(options);
    // The robot's CPU: measured, scaled, and written or read back.
    const bool cpu_on = cpu_model != aperios::CpuModel::Fixed || !cpu_replay_file.empty() ||
                        cpu_factor.has_value();
    if (cpu_on && cpu_model == aperios::CpuModel::Fixed) cpu_model = aperios::CpuModel::Ers210;
    const double factor = cpu_factor.value_or(aperios::CpuFactor(cpu_model));
    auto measured = std::make_shared<aperios::MeasuredCosts>(factor);
    if (!cpu_costs_file.empty() && !measured->RecordTo(cpu_costs_file)) {
        std::fprintf(stderr, "aibo-robot: cannot write %s\n", cpu_costs_file.c_str());
        return 1;
    }
    if (!cpu_replay_file.empty()) {
        auto replayed = std::make_shared<aperios::ReplayedCosts>(factor);
        std::string error;
        if (!replayed->Open(cpu_replay_file, &error)) {
            std::fprintf(stderr, "aibo-robot: --cpu-replay: %s\n", error.c_str());
            return aperios::EXIT_BAD_INPUT;
        }
        runner.kernel().SetCostSource(
            [replayed](const aperios::ObjectInfo& o, Selector s, std::int64_t ns) {
                return (*replayed)(o, s, ns);
            });
    } else if (cpu_on) {
        runner.kernel().SetCostSource(
            [measured](const aperios::ObjectInfo& o, Selector s, std::int64_t ns) {
                return (*measured)(o, s, ns);
            });
    }
    if (cpu_on && world_link) {
        // The world shows the report beside the robot (the monitor) and in its summary.
        const aperios::Kernel* k = &runner.kernel();
        const std::string model = aperios::CpuModelName(cpu_model);
        world_link->SetCpuReport([k, model, factor] {
            world::CpuReport report;
            report.model = model;
            report.factor = factor;
            report.virtual_s = static_cast<double>(k->Now()) / 1e6;
            for (const aperios::CpuObjectStats& o : aperios::CpuObjectReport(*k, k->Now())) {
                if (report.objects.size() == world::MAX_CPU_REPORT_OBJECTS) break;
                world::CpuObjectLine line;
                line.object = o.name.substr(0, world::MAX_NAME_LENGTH);
                line.handlers = o.handlers;
                line.cpu_percent = o.cpu_percent;
                line.p50_us = static_cast<uint64_t>(o.p50_us);
                line.p90_us = static_cast<uint64_t>(o.p90_us);
                line.p99_us = static_cast<uint64_t>(o.p99_us);
                line.max_us = static_cast<uint64_t>(o.max_us);
                line.images_skipped = o.images_skipped;
                line.effector_underruns = o.effector_underruns;
                report.objects.push_back(std::move(line));
            }
            return report;
        });
    }
    if (int status = runner.Boot(); status != 0) return status;
    int status = runner.Run();
    measured->Flush();
    if (cpu_on) {
        std::fprintf(stderr, "%s",
                     aperios::CpuReport(runner.kernel(), runner.kernel().Now(), cpu_model, factor)
                         .c_str());
    }
    if (recorder) {
        std::string error;
        if (!recorder->Close(runner.kernel().Now(), &error)) {
            std::fprintf(stderr, "aibo-robot: --record: %s\n", error.c_str());
            if (status == 0) status = 1;
        }
    }
    if (replay) std::fprintf(stderr, "aibo-robot: --replay: %s\n", replay->Summary().c_str());
    if (openr::body::ProcessPower().ShutdownRequested()) {
        std::fprintf(stderr, "aibo-robot: the robot shut down (OPENR::Shutdown)\n");
    }
    if (print_hash) {
        std::fprintf(stderr, "trace hash %016llx after %llu messages\n",
                     static_cast<unsigned long long>(runner.kernel().TraceHash()),
                     static_cast<unsigned long long>(runner.kernel().DispatchCount()));
        std::fprintf(stderr, "outcome hash %016llx\n",
                     static_cast<unsigned long long>(runner.kernel().OutcomeHash()));
        for (const auto& [name, hash] : runner.kernel().OutcomeByObject()) {
            std::fprintf(stderr, "outcome of %s %016llx\n", name.c_str(),
                         static_cast<unsigned long long>(hash));
        }
    }
    if (world_link) {
        world_link->Leave("the robot's run ended");
        std::fprintf(stderr, "aibo-robot: %llu world ticks\n",
                     static_cast<unsigned long long>(world_link->Ticks()));
    }
    std::fflush(stdout);
    if (outputs) outputs->flush();
    if (joints) joints->flush();
    if (body) body->flush();
    if (audio) audio->Finish();
    // Objects' global destructors never run on the robot; skip them here too.
    _exit(status);
}
