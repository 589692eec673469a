// A minimal WorldHost that keeps the lock-step protocol: it waits for every joined robot's
// input for tick t, steps a stand-in world (each body moves by the displacement its legs
// report; the ball lies still), and sends each robot its WorldTick for t. It stands in for
// the world library until that is plugged in, and drives the server's tests and benchmark.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include <boost/asio/steady_timer.hpp>

#include "world/server.h"

namespace world {

struct LockstepOptions {
    // A robot whose input for the current tick has not come this long after the tick opened
    // is dropped, and the world steps without it.
    std::chrono::milliseconds late_bound{2000};
    // A robot that leaves stays on the field where it stood, drawn for the others, instead
    // of being taken off.
    bool freeze_on_leave = false;
    uint32_t tick_us = 8000;
    // Handed to each robot in its Welcome, for its own random sources.
    uint64_t seed = 0;
    // At most this many robots on the field at once (frozen ones count).
    size_t max_robots = 64;
};

class LockstepHost : public WorldHost {
public:
    explicit LockstepHost(LockstepOptions options = {});

    void Attach(Server& server) override;
    JoinResult OnJoin(const Hello& hello, const std::string& peer) override;
    void OnInput(uint32_t robot_id, const RobotTick& tick) override;
    void OnLeave(uint32_t robot_id, const std::string& reason) override;
    void OnStop() override;

    // The tick whose inputs the host is waiting for. Call on the io_context thread.
    uint32_t CurrentTick() const { return m_tick; }
    // Robots on the field, frozen ones included, and those the host waits for.
    size_t RobotsOnField() const { return m_robots.size(); }
    size_t ActiveRobots() const;
    // Robots dropped for being late since start.
    uint64_t DroppedLate() const { return m_dropped_late; }

private:
    struct Robot {
        std::string name;
        Team team = Team::Red;
        Pose pose;
        std::vector<JointAngle> joints;
        bool frozen = false;
        bool has_input = false;
    };

    // Steps if every active robot's input is in.
    void MaybeStep();
    void Step();
    void ArmLateTimer();
    void OnLate();
    WorldTick TickFor(uint32_t robot_id) const;

    LockstepOptions m_options;
    Server* m_server = nullptr;
    std::unique_ptr<boost::asio::steady_timer> m_late_timer;
    std::map<uint32_t, Robot> m_robots;
    uint32_t m_next_id = 1;
    uint32_t m_tick = 0;
    uint64_t m_dropped_late = 0;
};

}  // namespace world
