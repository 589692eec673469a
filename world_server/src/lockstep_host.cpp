// The stand-in world behind the lock-step protocol. Its physics is deliberately trivial;
// what it must get right is who is waited for, when a tick closes, and who is dropped.
#include "world/lockstep_host.h"

#include <cmath>
#include <vector>

#include "world/input_check.h"

namespace world {

namespace {

// Where a robot starts: its team's half, spread along the half-way line's parallels so that
// no two start in one place.
Pose StartPose(uint32_t robot_id, Team team) {
    constexpr double SPACING_MM = 300.0;
    Pose pose;
    pose.x = team == Team::Red ? -1000.0 : 1000.0;
    pose.y = SPACING_MM * static_cast<double>(robot_id % 8) - 1050.0;
    pose.heading = team == Team::Red ? 0.0 : M_PI;
    return pose;
}

// The ERS-210 ball: 40 mm radius, lying on the centre spot.
constexpr WireBall BALL{0.0, 0.0, 40.0, 40.0};

}  // namespace

LockstepHost::LockstepHost(LockstepOptions options) : m_options(options) {}

void LockstepHost::Attach(Server& server) {
    m_server = &server;
    m_late_timer = std::make_unique<boost::asio::steady_timer>(server.Context());
}

size_t LockstepHost::ActiveRobots() const {
    size_t active = 0;
    for (const auto& entry : m_robots) active += entry.second.frozen ? 0 : 1;
    return active;
}

WorldHost::JoinResult LockstepHost::OnJoin(const Hello& hello, const std::string& peer) {
    JoinResult result;
    if (m_robots.size() >= m_options.max_robots) {
        result.reject_reason =
            "the field is full (" + std::to_string(m_options.max_robots) + " robots)";
        return result;
    }
    uint32_t id = m_next_id++;
    Robot robot;
    robot.name = hello.robot_name;
    robot.team = hello.team;
    robot.pose = StartPose(id, hello.team);
    bool was_idle = ActiveRobots() == 0;
    m_robots.emplace(id, robot);
    Welcome welcome;
    welcome.robot_id = id;
    welcome.tick_us = m_options.tick_us;
    welcome.first_tick = m_tick;
    welcome.start = robot.pose;
    welcome.seed = m_options.seed;
    result.welcome = welcome;
    // With no one to wait for, no tick was open: the newcomer opens this one.
    if (was_idle) ArmLateTimer();
    return result;
}

void LockstepHost::OnInput(uint32_t robot_id, const RobotTick& tick) {
    auto it = m_robots.find(robot_id);
    if (it == m_robots.end() || it->second.frozen) return;
    Robot& robot = it->second;
    if (tick.tick != m_tick) {
        // In lock-step a robot can only answer the open tick; anything else means it lost
        // count, and its inputs would be applied to the wrong moment.
        m_server->Drop(robot_id, "sent tick " + std::to_string(tick.tick) + " while tick " +
                                     std::to_string(m_tick) + " is open");
        return;
    }
    if (robot.has_input) {
        m_server->Drop(robot_id, "sent tick " + std::to_string(tick.tick) + " twice");
        return;
    }
    if (std::optional<std::string> bad = CheckRobotTick(tick, robot.pose.x, robot.pose.y)) {
        m_server->Drop(robot_id, *bad);
        return;
    }
    robot.has_input = true;
    // The displacement is in the body frame at the start of the tick.
    double c = std::cos(robot.pose.heading);
    double s = std::sin(robot.pose.heading);
    robot.pose.x += c * tick.dx - s * tick.dy;
    robot.pose.y += s * tick.dx + c * tick.dy;
    robot.pose.heading = std::remainder(robot.pose.heading + tick.dtheta, 2.0 * M_PI);
    robot.joints = tick.joints;
    MaybeStep();
}

void LockstepHost::OnLeave(uint32_t robot_id, const std::string& reason) {
    auto it = m_robots.find(robot_id);
    if (it == m_robots.end()) return;
    if (m_options.freeze_on_leave) {
        it->second.frozen = true;
        it->second.has_input = false;
    } else {
        m_robots.erase(it);
    }
    // The others may have been waiting only for this one.
    MaybeStep();
}

void LockstepHost::OnStop() {
    if (m_late_timer) m_late_timer->cancel();
}

void LockstepHost::MaybeStep() {
    size_t active = 0;
    for (const auto& entry : m_robots) {
        if (entry.second.frozen) continue;
        if (!entry.second.has_input) return;
        ++active;
    }
    if (active == 0) {
        m_late_timer->cancel();
        return;
    }
    Step();
}

void LockstepHost::Step() {
    uint32_t stepped = m_tick;
    ++m_tick;
    for (auto& entry : m_robots) entry.second.has_input = false;
    // Arm before sending: a send can close a robot, whose leave may step again at once.
    ArmLateTimer();
    m_server->Broadcast([this, stepped](uint32_t robot_id) -> std::optional<WorldTick> {
        if (m_robots.count(robot_id) == 0) return std::nullopt;
        WorldTick tick = TickFor(robot_id);
        tick.tick = stepped;
        return tick;
    });
}

WorldTick LockstepHost::TickFor(uint32_t robot_id) const {
    WorldTick tick;
    tick.pose = m_robots.at(robot_id).pose;
    tick.ball = BALL;
    for (const auto& entry : m_robots) {
        if (entry.first == robot_id) continue;
        OtherRobot other;
        other.robot_id = entry.first;
        other.team = entry.second.team;
        other.pose = entry.second.pose;
        other.joints = entry.second.joints;
        tick.others.push_back(std::move(other));
    }
    return tick;
}

void LockstepHost::ArmLateTimer() {
    m_late_timer->expires_after(m_options.late_bound);
    uint32_t armed_for = m_tick;
    m_late_timer->async_wait([this, armed_for](const boost::system::error_code& ec) {
        if (!ec && armed_for == m_tick) OnLate();
    });
}

void LockstepHost::OnLate() {
    std::vector<uint32_t> late;
    for (const auto& entry : m_robots) {
        if (!entry.second.frozen && !entry.second.has_input) late.push_back(entry.first);
    }
    for (uint32_t id : late) {
        ++m_dropped_late;
        m_server->Log("world: dropping " + m_server->Describe(id) + ": no input for tick " +
                      std::to_string(m_tick) + " within " +
                      std::to_string(m_options.late_bound.count()) + " ms");
        // Drop leads to OnLeave, which steps once the last late robot is gone.
        m_server->Drop(id, "late: no input for tick " + std::to_string(m_tick) + " within " +
                               std::to_string(m_options.late_bound.count()) + " ms");
        // A robot the server no longer knew would otherwise be waited for forever.
        auto it = m_robots.find(id);
        if (it != m_robots.end() && !it->second.frozen && !it->second.has_input) {
            OnLeave(id, "late");
        }
    }
}

}  // namespace world
