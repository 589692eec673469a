// What the web monitor needs from the world it shows, and the controls it
// offers: a snapshot of the state, pause, single step, speed, and placing a
// robot or the ball (a drag in the browser). The world host that owns the
// simulation implements it; the monitor never touches the world otherwise.
// Every call comes from the io_context thread the host and the server share.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "world/cpu_report.h"
#include "world/state.h"

namespace world {

struct MonitorRobotInfo {
    int id = 0;
    std::string name;
    double head_pan_rad = 0.0;  // where the head looks, relative to the body
    // Its datagrams on the radio: sent, delivered to it, and lost (on the way to it, or
    // over its bandwidth).
    uint64_t radio_sent = 0;
    uint64_t radio_received = 0;
    uint64_t radio_lost = 0;
    // The ports its programs listen on, as served on the host (from its announcement).
    struct Port {
        std::string protocol;
        int robot_port = 0;
        int host_port = 0;
    };
    std::vector<Port> ports = {};
    // The latest CPU report of a robot run with --cpu (cpu_report.h); none from the others.
    std::optional<CpuReport> cpu = {};
};

class MonitorBackend {
public:
    virtual ~MonitorBackend() = default;
    // The world now, and what the monitor shows beside each robot.
    virtual WorldState Snapshot() const = 0;
    virtual std::vector<MonitorRobotInfo> RobotInfo() const = 0;
    virtual bool Paused() const = 0;
    // Simulation speed against the wall clock (real-time mode only; a
    // lock-step world runs as fast as its robots).
    virtual double Speed() const = 0;
    virtual void SetPaused(bool paused) = 0;
    // One tick while paused.
    virtual void StepOnce() = 0;
    virtual void SetSpeed(double factor) = 0;
    // Places a robot (false for an unknown id or a pose inside a wall) or the
    // ball (at rest), as a referee's hand would.
    virtual bool PlaceRobot(int id, double x_mm, double y_mm, double heading_rad) = 0;
    virtual bool PlaceBall(double x_mm, double y_mm) = 0;
    // Why the last PlaceRobot or PlaceBall that returned false refused, for the page to show
    // ("" when the backend does not say).
    virtual std::string PlaceRefusal() const { return {}; }
};

}  // namespace world
