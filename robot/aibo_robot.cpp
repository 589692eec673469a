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
#include <unistd.h>

#include "aperios/cpu.h"
#include "aperios/crash.h"
#include "aperios/ms_path.h"
#include "aperios/runner.h"
#include "body/body_state.h"
#include "body/power.h"
#include "body/psd.h"
#include "body/touch.h"
#include "body/virtual_robot.h"
#include "camera/camera_source.h"
#include "net/ip_stack.h"
#include "net/tcp_gateway.h"
#include "net/process_net.h"
#include "sound/audio_robot.h"
#include "find_races.h"
#include "world_link.h"

namespace {

void Usage(FILE* out) {
    std::fprintf(
        out,
        "usage: aibo-robot MS_DIR [options]\n"
        "Boots the OPEN-R objects of a memory-stick tree (MS_DIR/OPEN-R/MW/CONF/OBJECT.CFG)\n"
        "on the emulated ERS-210 and runs them in virtual time.\n\n"
        "options:\n"
        "  --duration SECONDS   stop after this much virtual time (default: until SIGINT)\n"
        "  --watchdog SECONDS   end the run when one entry runs this long (wall time;\n"
        "                       default 30, 0: off)\n"
        "  --realtime           pace virtual time to the wall clock\n"
        "  --design NAME        robot design for [NAME] config sections (default ERS-210)\n"
        "  --message-cost US    virtual microseconds one message costs (default %lld)\n"
        "  --trace FILE         write one line per dispatched message to FILE (also\n"
        "                       --trace messages=FILE)\n"
        "  --trace outputs=FILE what the effector sets, as CSV\n"
        "  --trace joints=FILE  each joint's command and measured angle, as CSV\n"
        "  --trace body=FILE    the body's pose, stance and camera height, as CSV\n"
        "  --trace-hash         print a hash of the whole run at the end (stderr), and of its\n"
        "                       outcome (each object's console; what --find-races compares)\n"
        "  --pause-at SECONDS   press the pause switch at this virtual time\n"
        "  --lifted             hold the body in the air: no paw touches the ground\n"
        "  --press NAME@T+D     press a touch sensor (head, head-front, chin, back) at T s\n"
        "                       for D s; repeatable\n"
        "  --start X,Y,DEG      start on the field at X, Y mm facing DEG (default 0,0,0:\n"
        "                       the centre, facing +x)\n"
        "  --speaker-wav FILE   write what the speaker plays to FILE (WAV, its own format)\n"
        "  --mic-wav FILE       the mic hears FILE (WAV, 16000 Hz 16-bit, mono or stereo),\n"
        "                       then silence (default: silence)\n"
        "the robot's CPU and the order of messages (docs/cpu.md):\n"
        "  --cpu MODEL          ers210, ers210a or host: each handler's CPU time on the host,\n"
        "                       scaled for the model, keeps its object busy (its messages wait,\n"
        "                       images it was too busy for are skipped); a report at the end\n"
        "                       (default: every message costs --message-cost, deterministic)\n"
        "  --cpu-factor X       scale the host's CPU time by X instead of the model's factor\n"
        "  --cpu-costs FILE     write each handler's cost to FILE (one line each)\n"
        "  --cpu-replay FILE    take each handler's cost from FILE (from --cpu-costs): the\n"
        "                       measured run again, message for message\n"
        "  --schedule-seed S    deliver the messages due at one time all at that time, in an\n"
        "                       order drawn from S among those the OPEN-R rules leave unordered\n"
        "                       (from different objects, or for different services); 0: the\n"
        "                       default order (without the option each waits the one before's\n"
        "                       cost)\n"
        "  --find-races N       run seeds 0..N of this run as child processes; report the first\n"
        "                       whose outcome differs from seed 0's, with the two message orders\n"
        "                       (exit status %d then)\n"
        "camera (OVirtualRobotComm.FbkImageSensor, on the embedded field):\n"
        "  --scene FILE         the field (default %s/scenes/field_2004.scene)\n"
        "  --scenario FILE      the ball and robots; the first robot is this one (default:\n"
        "                       no ball, this robot at the centre facing the +x goal)\n"
        "  --ball-at T,X,Y      at T seconds the ball is at X,Y mm (repeatable)\n"
        "  --camera-profile P   ideal, paper, full (default) or a profile file\n"
        "  --dump-frames DIR    every 25th image as DIR/frame_N.png: render, CMOS image,\n"
        "                       colour classes; layers H, M, L\n"
        "  --dump-every N       dump every Nth image instead\n"
        "world server (aibo-world):\n"
        "  --world HOST:PORT    join the world there: it places the robot (its start pose\n"
        "                       replaces --start), moves it each 8 ms frame in lock-step, and\n"
        "                       the camera draws its ball and robots (replacing --scenario's)\n"
        "  --name NAME          the robot's name in the world (default: MS_DIR's last part)\n"
        "  --team red|blue      its team (default red)\n"
        "  --world-timeout S    a world silent this long is gone: stop (default 600)\n"
        "network (the IPStack object, over the host's sockets):\n"
        "  --net-port-offset K  the robot's port P is served on host port P + K (default 0)\n"
        "  --net-ip ADDR        the robot's own address (default: ETHER_IP of its\n"
        "                       WLANCONF.TXT, else 10.0.1.100); aibo-match gives each its own\n"
        "  --net-bind ADDR      host address the robot's ports are served on (default\n"
        "                       127.0.0.1)\n"
        "  --net-route A=HOST   the robot's packets to address A go to HOST (default: every\n"
        "                       address but the robot's own and 127.x goes to 127.0.0.1)\n"
        "                       (the robot's own addresses: MS/OPEN-R/SYSTEM/CONF/WLANCONF.TXT,\n"
        "                       its host table: MS/OPEN-R/SYSTEM/CONF/HOSTS)\n"
        "  --help               this text\n\n"
        "exit status: 0 clean end, 1 usage, %d bad input (nothing started), %d an object "
        "crashed\n",
        static_cast<long long>(aperios::KernelOptions().message_cost), aibo_robot::EXIT_RACE_FOUND,
        AIBO_DATA_DIR,
        aperios::EXIT_BAD_INPUT, aperios::EXIT_OBJECT_CRASHED);
}

bool ParseDouble(const char* text, double* value) {
    char* end = nullptr;
    *value = std::strtod(text, &end);
    return end != text && *end == 0 && *value >= 0;
}

}  // namespace

int main(int argc, char** argv) {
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
    bool lifted = false;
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
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        auto value = [&](const char* name) -> const char* {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "aibo-robot: %s needs a value\n", name);
                std::exit(1);
            }
            return argv[++i];
        };
        double number = 0;
        if (arg == "--help" || arg == "-h") {
            Usage(stdout);
            return 0;
        } else if (arg == "--duration") {
            const char* text = value("--duration");
            // Up to about 31 years: the microseconds of virtual time must fit their int64.
            if (!ParseDouble(text, &number) || !(number >= 0.0 && number <= 1e9)) {
                std::fprintf(stderr, "aibo-robot: --duration: not a number of seconds from 0 to "
                                     "1e9: %s\n", text);
                return 1;
            }
            options.duration_s = number;
        } else if (arg == "--watchdog") {
            const char* text = value("--watchdog");
            if (!ParseDouble(text, &number) || !(number >= 0.0 && number <= 1e6)) {
                std::fprintf(stderr, "aibo-robot: --watchdog: not a number of seconds from 0 "
                                     "(off) to 1e6: %s\n", text);
                return 1;
            }
            options.watchdog.entry_limit_s = number;
        } else if (arg == "--pause-at") {
            const char* text = value("--pause-at");
            if (!ParseDouble(text, &number)) {
                std::fprintf(stderr, "aibo-robot: --pause-at: not a number of seconds: %s\n", text);
                return 1;
            }
            pause_at = number;
        } else if (arg == "--press") {
            const char* text = value("--press");
            std::string error;
            std::optional<openr::body::Press> press = openr::body::ParsePress(text, &error);
            if (!press) {
                std::fprintf(stderr, "aibo-robot: --press: %s\n", error.c_str());
                return 1;
            }
            openr::body::ProcessTouch().Schedule(*press);
        } else if (arg == "--start") {
            start_given = true;
            const char* text = value("--start");
            char* end = nullptr;
            const char* at = text;
            for (int k = 0; k < 3; ++k) {
                start[k] = std::strtod(at, &end);
                bool separator_ok = k < 2 ? *end == ',' : *end == 0;
                if (end == at || !separator_ok || !std::isfinite(start[k])) {
                    std::fprintf(stderr,
                                 "aibo-robot: --start: expected X,Y,DEG (mm, mm, degrees): %s\n",
                                 text);
                    return 1;
                }
                at = end + 1;
            }
            const openr::body::EmbeddedField field;
            if (std::fabs(start[0]) >= field.half_length_mm ||
                std::fabs(start[1]) >= field.half_width_mm) {
                std::fprintf(stderr,
                             "aibo-robot: --start: %s is outside the field's walls (|x| < %g, "
                             "|y| < %g mm)\n",
                             text, field.half_length_mm, field.half_width_mm);
                return 1;
            }
        } else if (arg == "--lifted") {
            lifted = true;
        } else if (arg == "--realtime") {
            options.realtime = true;
        } else if (arg == "--design") {
            options.design = value("--design");
        } else if (arg == "--message-cost") {
            const char* text = value("--message-cost");
            if (!ParseDouble(text, &number)) {
                std::fprintf(stderr, "aibo-robot: --message-cost: not a number: %s\n", text);
                return 1;
            }
            options.message_cost = static_cast<aperios::Micros>(number);
        } else if (arg == "--trace") {
            std::string what = value("--trace");
            if (what.rfind("outputs=", 0) == 0) {
                outputs_file = what.substr(8);
            } else if (what.rfind("joints=", 0) == 0) {
                joints_file = what.substr(7);
            } else if (what.rfind("body=", 0) == 0) {
                body_file = what.substr(5);
            } else if (what.rfind("messages=", 0) == 0) {
                options.trace_file = what.substr(9);
            } else {
                options.trace_file = what;
            }
        } else if (arg == "--speaker-wav") {
            speaker_wav = value("--speaker-wav");
        } else if (arg == "--mic-wav") {
            mic_wav = value("--mic-wav");
        } else if (arg == "--scene") {
            camera.scene_path = value("--scene");
        } else if (arg == "--scenario") {
            scenario_file = value("--scenario");
        } else if (arg == "--ball-at") {
            const char* text = value("--ball-at");
            openr::image::BallMove move;
            if (!openr::image::ParseBallMove(text, &move)) {
                std::fprintf(stderr,
                             "aibo-robot: --ball-at: not T,X,Y (s from 0 to %g, mm within %g of the "
                             "centre): %s\n",
                             openr::image::MAX_BALL_MOVE_S, openr::image::MAX_BALL_MOVE_MM, text);
                return 1;
            }
            ball_moves.push_back(move);
        } else if (arg == "--camera-profile") {
            camera.profile = value("--camera-profile");
        } else if (arg == "--dump-frames") {
            camera.dump_dir = value("--dump-frames");
        } else if (arg == "--dump-every") {
            const char* text = value("--dump-every");
            if (!ParseDouble(text, &number) || number < 1) {
                std::fprintf(stderr, "aibo-robot: --dump-every: not a positive count: %s\n", text);
                return 1;
            }
            camera.dump_every = static_cast<int>(number);
        } else if (arg == "--world") {
            const char* text = value("--world");
            if (!aibo_robot::ParseWorldAddress(text, &world_options)) {
                std::fprintf(stderr, "aibo-robot: --world: expected HOST:PORT: %s\n", text);
                return 1;
            }
            world_given = true;
        } else if (arg == "--name") {
            world_options.name = value("--name");
            if (world_options.name.empty() || world_options.name.size() > world::MAX_NAME_LENGTH) {
                std::fprintf(stderr, "aibo-robot: --name: 1 to %zu characters\n",
                             world::MAX_NAME_LENGTH);
                return 1;
            }
        } else if (arg == "--team") {
            std::string team = value("--team");
            if (team == "red") {
                world_options.team = world::Team::Red;
            } else if (team == "blue") {
                world_options.team = world::Team::Blue;
            } else {
                std::fprintf(stderr, "aibo-robot: --team: red or blue, not %s\n", team.c_str());
                return 1;
            }
        } else if (arg == "--world-timeout") {
            const char* text = value("--world-timeout");
            if (!ParseDouble(text, &number) || number <= 0) {
                std::fprintf(stderr, "aibo-robot: --world-timeout: not a number of seconds: %s\n",
                             text);
                return 1;
            }
            world_options.timeout = std::chrono::milliseconds(static_cast<long long>(number * 1e3));
        } else if (arg == "--net-port-offset") {
            const char* text = value("--net-port-offset");
            char* end = nullptr;
            long offset = std::strtol(text, &end, 10);
            if (end == text || *end != 0 || offset < -65535 || offset > 65535) {
                std::fprintf(stderr,
                             "aibo-robot: --net-port-offset: an integer from -65535 to 65535, "
                             "not %s\n",
                             text);
                return 1;
            }
            net.port_offset = static_cast<int>(offset);
        } else if (arg == "--net-ip") {
            std::string text = value("--net-ip");
            openr::net::Ip4 address = 0;
            if (!openr::net::ParseIp4(text, &address)) {
                std::fprintf(stderr, "aibo-robot: --net-ip: not an IPv4 address: %s\n",
                             text.c_str());
                return 1;
            }
            net_ip = address;
        } else if (arg == "--net-bind") {
            net.bind_address = value("--net-bind");
            openr::net::Ip4 ignored = 0;
            if (!openr::net::ParseIp4(net.bind_address, &ignored)) {
                std::fprintf(stderr, "aibo-robot: --net-bind: not an IPv4 address: %s\n",
                             net.bind_address.c_str());
                return 1;
            }
        } else if (arg == "--net-route") {
            std::string text = value("--net-route");
            size_t eq = text.find('=');
            openr::net::Ip4 from = 0;
            openr::net::Ip4 to = 0;
            if (eq == std::string::npos || !openr::net::ParseIp4(text.substr(0, eq), &from) ||
                !openr::net::ParseIp4(text.substr(eq + 1), &to)) {
                std::fprintf(stderr, "aibo-robot: --net-route: expected A.B.C.D=E.F.G.H: %s\n",
                             text.c_str());
                return 1;
            }
            net.routes[from] = text.substr(eq + 1);
        } else if (arg == "--trace-hash") {
            print_hash = true;
        } else if (arg == "--cpu") {
            const char* text = value("--cpu");
            std::optional<aperios::CpuModel> model = aperios::ParseCpuModel(text);
            if (!model) {
                std::fprintf(stderr, "aibo-robot: --cpu: ers210, ers210a, host or fixed, not %s\n",
                             text);
                return 1;
            }
            cpu_model = *model;
        } else if (arg == "--cpu-factor") {
            const char* text = value("--cpu-factor");
            if (!ParseDouble(text, &number) || number <= 0) {
                std::fprintf(stderr, "aibo-robot: --cpu-factor: not a positive number: %s\n", text);
                return 1;
            }
            cpu_factor = number;
        } else if (arg == "--cpu-costs") {
            cpu_costs_file = value("--cpu-costs");
        } else if (arg == "--cpu-replay") {
            cpu_replay_file = value("--cpu-replay");
        } else if (arg == "--schedule-seed") {
            const char* text = value("--schedule-seed");
            char* end = nullptr;
            options.schedule_seed = std::strtoull(text, &end, 10);
            options.group_ties = true;
            if (end == text || *end != 0) {
                std::fprintf(stderr, "aibo-robot: --schedule-seed: not a number: %s\n", text);
                return 1;
            }
        } else if (arg == "--find-races") {
            const char* text = value("--find-races");
            if (!ParseDouble(text, &number) || number < 1 || number > 100000) {
                std::fprintf(stderr, "aibo-robot: --find-races: a count of seeds from 1: %s\n",
                             text);
                return 1;
            }
            find_races = static_cast<int>(number);
        } else if (!arg.empty() && arg[0] == '-') {
            std::fprintf(stderr, "aibo-robot: unknown option %s\n", arg.c_str());
            Usage(stderr);
            return 1;
        } else if (options.ms_dir.empty()) {
            options.ms_dir = arg;
        } else {
            std::fprintf(stderr, "aibo-robot: more than one MS_DIR given\n");
            return 1;
        }
    }
    if (options.ms_dir.empty()) {
        Usage(stderr);
        return 1;
    }
    setvbuf(stdout, nullptr, _IOLBF, 0);
    if (find_races > 0) {
        return aibo_robot::FindRaces("/proc/self/exe", aibo_robot::ChildArgs(argc, argv),
                                     find_races);
    }
    aperios::InstallCrashHandlers("aibo-robot");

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
        if (start_given) {
            std::fprintf(stderr, "aibo-robot: --start is ignored: the world places the robot\n");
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
    std::unique_ptr<openr::image::CameraImageSource> camera_source;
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
                                      &body, &camera_source, &world_link, &ip_stack, &gateway,
                                      &net, &net_ip, pause_at, lifted,
                                      start](aperios::Kernel& kernel) {
        robot = std::make_unique<openr::body::VirtualRobot>(kernel);
        robot->SetImageSource(std::move(camera_source));
        if (lifted) openr::body::ProcessBody().SetLifted(true);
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
        if (outputs) {
            std::ofstream* out = outputs.get();
            robot->SetEventSink([out](const openr::body::EffectorEvent& e) {
                *out << openr::body::EffectorCsvLine(e);
            });
        }
        if (world_link) {
            aibo_robot::WorldLink* link = world_link.get();
            robot->SetFrameHook([link](longword) { link->OnFrame(); });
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
    if (int status = runner.Boot(); status != 0) return status;
    int status = runner.Run();
    measured->Flush();
    if (cpu_on) {
        std::fprintf(stderr, "%s",
                     aperios::CpuReport(runner.kernel(), runner.kernel().Now(), cpu_model, factor)
                         .c_str());
    }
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
