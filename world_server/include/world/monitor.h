// The web monitor: an HTTP and WebSocket server (Boost.Beast) on its own port that shows the
// world from above in a browser and lets a person pause it, step it, change its speed and
// place robots and the ball by dragging them.
//
// Routes:
//   GET /, /<file>         the page and its scripts from MonitorOptions::web_root
//   GET /state             the world now, as one snapshot (JSON, the format below)
//   GET /info              {"mode":"live"|"replay","frames":N (replay only),
//                          "push_interval_ms":MS,"field":{FieldSpec's lengths}}
//   GET /camera/<id>.png   the robot's camera image from MonitorOptions::camera_png, or 404
//   GET /recording.jsonl   the recording being replayed (replay mode only)
//   GET /ws                WebSocket: snapshots pushed every push_interval; commands in.
//                          An upgrade whose Origin header names another site than the
//                          monitor's own (http://127.0.0.1:PORT, localhost, [::1], the bound
//                          address) or one in allowed_origins is refused with 403: a page
//                          from elsewhere open in a browser on this machine must not steer
//                          the world. Without an Origin (not a browser) it is accepted.
//
// A snapshot is one JSON object:
//   {"type":"snapshot","t_ms":T,"tick":N,"paused":B,"speed":S,"score":[RED,BLUE],
//    "last_touch":ID,"ball":{"x":X,"y":Y,"vx":VX,"vy":VY},
//    "robots":[{"id":I,"name":"..","team":"red"|"blue","x":X,"y":Y,"heading":H,
//               "head_pan":P,"length":L,"width":W,"frozen":B,"off_field":B,
//               "cpu":{...} (a robot run with --cpu only, below)}, ...]}
// with millimetres and radians in the world's frame (field.h); t_ms counts wall-clock
// milliseconds since the monitor started. The head looks along heading + head_pan.
// A robot run with --cpu (docs/cpu.md) carries its latest CPU report:
//   "cpu":{"model":"ers210","factor":F,"virtual_s":S,"last":B,
//          "objects":[{"object":"..","handlers":N,"cpu_percent":P,"p50_us":A,"p90_us":B,
//                      "p99_us":C,"max_us":D,"images_skipped":K,"effector_underruns":U}, ...]}
//
// Commands, one JSON object per WebSocket text message:
//   {"cmd":"pause"} {"cmd":"resume"} {"cmd":"step"} {"cmd":"speed","value":F}
//   {"cmd":"place_robot","id":I,"x":X,"y":Y,"heading":H}   (heading optional: kept)
//   {"cmd":"place_ball","x":X,"y":Y}
// Each is answered {"type":"ok","cmd":".."} or {"type":"error","message":".."} and, when it
// changed something, followed by a snapshot to every client. A bad message only earns the
// error: the connection stays open.
//
// Every pushed snapshot is also one line of the recording (record_path), so a recording is
// a JSON Lines file the page can replay: a Monitor built without a backend serves one.
//
// Everything runs on the io_context's thread, the backend's calls included.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <nlohmann/json.hpp>

#include "world/field.h"
#include "world/monitor_backend.h"
#include "world/state.h"

namespace world {

struct MonitorOptions {
    // Loopback unless told otherwise, as for the world server.
    std::string bind_address = "127.0.0.1";
    // 0 picks a free port; Monitor::Port() tells which.
    uint16_t port = 0;
    // The folder holding index.html, monitor.js and monitor.css (world_server/web).
    std::filesystem::path web_root;
    // When set, every pushed snapshot is appended there as one line (JSON Lines).
    std::optional<std::filesystem::path> record_path;
    // 0: record what is pushed, stamped with the wall clock. N: record every Nth world tick
    // instead, as OnWorldStep reports them, stamped with world time (8 ms a tick), so that a
    // match played faster than real time is recorded as finely as one played in real time.
    uint32_t record_every_ticks = 0;
    // The camera image a robot sent on request, PNG bytes, or nullopt when there is none;
    // unset: every /camera request is a 404.
    std::function<std::optional<std::string>(int robot_id)> camera_png;
    // The field the page draws (lines, walls, goals).
    FieldSpec field = DefaultField2004();
    // 25 Hz, the rate a person follows a match at.
    std::chrono::milliseconds push_interval{40};
    // A WebSocket client with this many messages still unsent is slow: snapshots for it are
    // dropped (not queued) until it catches up, so it cannot make the monitor's memory grow.
    size_t max_queued_messages = 4;
    // Origins, besides the monitor's own, whose pages may open the WebSocket (and so control
    // the world), e.g. "http://team-laptop:5280"; "*" allows any. See the Routes above.
    std::vector<std::string> allowed_origins;
    // Where log lines go (one line per call, no newline); stderr when empty.
    std::function<void(const std::string&)> log;
};

// What the monitor has done, for tests.
struct MonitorStats {
    size_t clients = 0;             // WebSocket clients connected
    uint64_t snapshots_pushed = 0;  // snapshots built and sent (and recorded)
    uint64_t frames_dropped = 0;    // snapshots not sent to a slow client
    uint64_t commands_ok = 0;
    uint64_t commands_rejected = 0;
};

class Monitor {
public:
    // Live: shows the backend's world. Binds and listens at once (a bad address or a port in
    // use throws boost::system::system_error; a record_path that cannot be opened throws
    // std::runtime_error naming it); serves once the io_context runs.
    Monitor(boost::asio::io_context& io, MonitorOptions options, MonitorBackend& backend);
    // Replay: serves the recording at `recording` for the page to play back; nothing is
    // pushed and commands are refused. Throws std::runtime_error when it cannot be read.
    Monitor(boost::asio::io_context& io, MonitorOptions options,
            const std::filesystem::path& recording);
    ~Monitor();
    Monitor(const Monitor&) = delete;
    Monitor& operator=(const Monitor&) = delete;

    uint16_t Port() const;
    MonitorStats Stats() const;
    // The world stepped to `tick` (call from the io_context's thread): records a snapshot
    // when record_every_ticks asks for one.
    void OnWorldStep(uint64_t tick);
    // Closes the acceptor, the timer and every connection; the io_context can then return.
    void Stop();

    class Impl;

private:
    std::shared_ptr<Impl> m_impl;
};

// Parses one JSON text (a command, a line of a recording) with nlohmann/json; nullopt with
// *error set ("at byte N: ...", or "nested too deeply") when it is not JSON or nests deeper
// than 32 levels, deeper than any message of ours.
std::optional<nlohmann::json> ParseJson(std::string_view text, std::string* error);

// A robot's CPU report as the snapshot and the summary write it (the "cpu" object above).
nlohmann::ordered_json CpuReportJson(const CpuReport& report);

// The snapshot format above for this world, t_ms given.
std::string SnapshotJson(const WorldState& state, const std::vector<MonitorRobotInfo>& info,
                         bool paused, double speed, uint64_t t_ms);

}  // namespace world
