// The world host: the server's robots on the world library's field. The rules of joining,
// ticking and pausing are in world_host.h.
#include "world/world_host.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "world/input_check.h"
#include "world/monitor.h"

#include <nlohmann/json.hpp>

namespace world {

namespace {

const char* TeamName(Team team) { return team == Team::Red ? "red" : "blue"; }

// A number with `digits` decimals, as the summary gives it (a distance to 0.1 mm).
double Decimals(double value, int digits) {
    const double scale = std::pow(10.0, digits);
    return std::round(value * scale) / scale;
}

std::string Fixed(double value, int digits) {
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), "%.*f", digits, value);
    return buffer;
}

}  // namespace

Pose KickOffPose(Team team, size_t n) {
    // Slots for the red team (defending -x); blue's are mirrored through the centre spot. The
    // slots are 400 mm apart or more, wider than a body, so no two robots start touching.
    static constexpr double SLOTS[][2] = {{-1000.0, 0.0},   {-1000.0, -600.0}, {-1000.0, 600.0},
                                          {-1700.0, 0.0},   {-1400.0, -900.0}, {-1400.0, 900.0},
                                          {-600.0, -300.0}, {-600.0, 300.0}};
    constexpr size_t SLOT_COUNT = sizeof(SLOTS) / sizeof(SLOTS[0]);
    Pose pose;
    const size_t slot = n % SLOT_COUNT;
    // Past the eighth robot of a team the slots repeat, shifted towards the side line.
    const double shift = 150.0 * static_cast<double>(n / SLOT_COUNT);
    pose.x = SLOTS[slot][0];
    pose.y = SLOTS[slot][1] + (SLOTS[slot][1] >= 0.0 ? shift : -shift);
    pose.heading = 0.0;
    if (team == Team::Blue) {
        pose.x = -pose.x;
        pose.y = -pose.y;
        pose.heading = M_PI;
    }
    return pose;
}

SimulationHost::SimulationHost(SimulationOptions options)
    : m_options(std::move(options)), m_geometry(BuildGeometry(m_options.field)),
      m_rng(m_options.seed), m_radio_rng(m_options.seed ^ 0x7261646f696f5f31ULL),
      m_lockstep(std::chrono::duration_cast<Micros>(m_options.late_bound), 0,
                 m_options.realtime ? 1 : std::clamp<uint32_t>(m_options.quantum, 1, MAX_QUANTUM)),
      m_epoch(std::chrono::steady_clock::now()) {}

SimulationHost::~SimulationHost() = default;

Micros SimulationHost::Now() const {
    return std::chrono::duration_cast<Micros>(std::chrono::steady_clock::now() - m_epoch);
}

void SimulationHost::Log(const std::string& line) const {
    if (m_server) {
        m_server->Log(line);
    } else {
        std::fprintf(stderr, "%s\n", line.c_str());
    }
}

void SimulationHost::Attach(Server& server) {
    m_server = &server;
    m_timer = std::make_unique<boost::asio::steady_timer>(server.Context());
    if (m_options.realtime) {
        RestartRealtimeClock();
    } else {
        ArmLateCheck();
    }
}

WorldHost::JoinResult SimulationHost::OnJoin(const Hello& hello, const std::string& peer) {
    JoinResult result;
    if (std::optional<std::string> bad = CheckRobotName(hello.robot_name)) {
        result.reject_reason = *bad;
        return result;
    }
    for (const Robot& other : m_state.robots) {
        if (other.name == hello.robot_name) {
            result.reject_reason = "the name \"" + hello.robot_name + "\" is robot " +
                                   std::to_string(other.id) + "'s";
            return result;
        }
    }
    if (m_state.robots.size() >= m_options.max_robots) {
        result.reject_reason =
            "the field is full (" + std::to_string(m_options.max_robots) + " robots)";
        return result;
    }
    const auto slot = std::find(m_options.slots.begin(), m_options.slots.end(), hello.robot_name);
    const int slot_id = static_cast<int>(slot - m_options.slots.begin()) + 1;
    const bool slotted = slot != m_options.slots.end() && m_records.count(slot_id) == 0;
    // Robots of no slot (or back after leaving) count on from past the slots.
    m_next_id = std::max(m_next_id, static_cast<int>(m_options.slots.size()) + 1);
    const int id = slotted ? slot_id : m_next_id;
    Pose pose;
    if (auto it = m_options.placements.find(hello.robot_name); it != m_options.placements.end()) {
        pose = it->second;
    } else if (std::optional<Pose> free = FreeKickOffPose(hello.team)) {
        pose = *free;
    } else {
        result.reject_reason = std::string("no free kick-off slot for team ") +
                               TeamName(hello.team);
        return result;
    }
    if (!slotted) ++m_next_id;
    Robot robot;
    robot.id = id;
    robot.name = hello.robot_name;
    robot.team = hello.team;
    robot.x = pose.x;
    robot.y = pose.y;
    robot.heading = pose.heading;
    // In the order of the ids: the step, its draws and the records go that way.
    m_state.robots.insert(std::upper_bound(m_state.robots.begin(), m_state.robots.end(), robot,
                                           [](const Robot& a, const Robot& b) { return a.id < b.id; }),
                          robot);
    RobotRecord record;
    record.id = id;
    record.name = hello.robot_name;
    record.team = hello.team;
    m_records[id] = record;
    m_members[id] = Member{};
    m_members[id].believed = pose;
    m_cameras[id] = Camera{};
    ++m_joined;
    if (m_realtime) {
        m_realtime->AddRobot(id);
    } else {
        m_lockstep.AddRobot(id, Now());
    }
    Welcome welcome;
    welcome.robot_id = static_cast<uint32_t>(id);
    welcome.tick_us = static_cast<uint32_t>(std::lround(m_options.field.tick_s * 1e6));
    welcome.first_tick = static_cast<uint32_t>(m_realtime ? m_state.tick : m_lockstep.Tick());
    welcome.quantum = m_realtime ? 1 : m_lockstep.Quantum();
    welcome.start = pose;
    welcome.seed = m_options.seed;
    welcome.field = DumpFieldSpec(m_options.field);
    result.welcome = welcome;
    Log("world: robot " + std::to_string(id) + " " + hello.robot_name + " (" +
        TeamName(hello.team) + ") from " + peer + " joins at " + Fixed(pose.x, 0) + ", " +
        Fixed(pose.y + 0.0, 0) + " mm, " + Fixed(pose.heading * 180.0 / M_PI, 0) + " deg");
    return result;
}

std::optional<Pose> SimulationHost::FreeKickOffPose(Team team) const {
    // The first slot nobody stands on, so that slots of robots that left are used again and a
    // long-running world never places a robot past the side line.
    for (size_t n = 0; n < MAX_KICK_OFF_SLOTS; ++n) {
        const Pose pose = KickOffPose(team, n);
        if (RobotPlacementError(m_options.field, m_geometry, pose.x, pose.y, pose.heading)) {
            continue;
        }
        const bool taken = std::any_of(
            m_state.robots.begin(), m_state.robots.end(), [&pose](const Robot& robot) {
                return !robot.off_field &&
                       std::hypot(robot.x - pose.x, robot.y - pose.y) < ERS210_BODY_LENGTH;
            });
        if (!taken) return pose;
    }
    return std::nullopt;
}

RobotInput SimulationHost::ToInput(const Pose& believed, const RobotTick& tick,
                                   Pose* proposed) const {
    RobotInput input;
    input.dx = tick.dx;
    input.dy = tick.dy;
    input.dtheta = tick.dtheta;
    // The pose this input proposes: where the robot computed its contacts from.
    const double c0 = std::cos(believed.heading);
    const double s0 = std::sin(believed.heading);
    const double px = believed.x + c0 * tick.dx - s0 * tick.dy;
    const double py = believed.y + s0 * tick.dx + c0 * tick.dy;
    const double ph = believed.heading + tick.dtheta;
    *proposed = Pose{px, py, ph};
    const double dt = m_options.field.tick_s;
    const double body_vx = (px - believed.x) / dt;
    const double body_vy = (py - believed.y) / dt;
    const double c = std::cos(ph);
    const double s = std::sin(ph);
    for (const WireContact& w : tick.contacts) {
        // A point above the ball's top cannot touch it.
        if (w.z > 2.0 * m_options.field.ball_radius) continue;
        ContactPoint point;
        const double rx = w.x - px;
        const double ry = w.y - py;
        point.x = c * rx + s * ry;
        point.y = -s * rx + c * ry;
        const double vx = w.vx - body_vx;
        const double vy = w.vy - body_vy;
        point.vx = c * vx + s * vy;
        point.vy = -s * vx + c * vy;
        input.contacts.push_back(point);
    }
    return input;
}

void SimulationHost::OnInput(uint32_t robot_id, const RobotTick& tick) {
    const int id = static_cast<int>(robot_id);
    const Robot* robot = FindRobot(m_state, id);
    if (robot == nullptr || robot->frozen || robot->off_field) return;
    if (std::optional<std::string> bad = CheckRobotTick(tick, robot->x, robot->y)) {
        // Nothing of it reaches the world: its joints would go into every other robot's
        // WorldTick. The server's log line names the peer and the robot.
        m_server->Drop(robot_id, *bad);
        return;
    }
    Member& member = m_members[id];
    if (m_realtime) {
        // The world does not wait, but a robot still counts up from its Welcome: a tick before
        // its last, or past any the world has stepped, is not the world's count.
        if (tick.tick < member.last_tick || tick.tick > m_state.tick) {
            m_server->Drop(robot_id, "RobotTick: tick " + std::to_string(tick.tick) +
                                         " after tick " + std::to_string(member.last_tick) +
                                         ", the world at tick " + std::to_string(m_state.tick));
            return;
        }
        member.last_tick = tick.tick;
    }
    if (m_realtime) {
        member.joints = tick.joints;
        // The world answers every tick: the robot believes in the world's pose.
        Pose proposed;
        m_realtime->Submit(id, ToInput(Pose{robot->x, robot->y, robot->heading}, tick, &proposed));
        return;
    }
    Pose proposed;
    const RobotInput input = ToInput(member.believed, tick, &proposed);
    const SubmitStatus status = m_lockstep.Submit(id, tick.tick, input);
    if (status != SubmitStatus::Accepted) {
        // In lock-step a robot can only answer the open tick; anything else means it lost
        // count, and its inputs would be applied to the wrong moment.
        m_server->Drop(robot_id, "tick " + std::to_string(tick.tick) + ": " + ToString(status) +
                                     " (tick " + std::to_string(m_lockstep.Tick()) + " is open, " +
                                     std::to_string(m_lockstep.QuantumEnd()) +
                                     " the last of its quantum)");
        return;
    }
    member.believed = proposed;
    member.pending_joints.push_back(tick.joints);
    MaybeStepLockstep();
}

void SimulationHost::OnLeave(uint32_t robot_id, const std::string& reason) {
    const int id = static_cast<int>(robot_id);
    m_cameras.erase(id);
    if (!m_realtime && m_lockstep.Quantum() > 1 && m_lockstep.Pending(id) > 0) {
        m_leaving[id] = reason;
    } else {
        LeaveNow(id, reason);
    }
    // The others may have been waiting only for this one.
    if (!m_realtime) MaybeStepLockstep();
}

void SimulationHost::LeaveNow(int id, const std::string& reason) {
    m_leaving.erase(id);
    Robot* robot = FindRobot(m_state, id);
    if (robot == nullptr) return;
    if (m_realtime) {
        m_realtime->RemoveRobot(id);
    } else {
        m_lockstep.RemoveRobot(id);
    }
    RobotRecord& record = m_records[id];
    record.left = true;
    record.leave_reason = reason;
    record.ball_touches = robot->ball_touches;
    record.distance_walked = robot->distance_walked;
    if (m_options.freeze_on_leave) {
        robot->frozen = true;
        Log("world: robot " + std::to_string(id) + " " + robot->name + " left (" + reason +
            "); frozen where it stands");
    } else {
        Log("world: robot " + std::to_string(id) + " " + robot->name + " left (" + reason +
            "); taken off the field");
        m_state.robots.erase(std::remove_if(m_state.robots.begin(), m_state.robots.end(),
                                            [id](const Robot& r) { return r.id == id; }),
                             m_state.robots.end());
        m_members.erase(id);
    }
}

void SimulationHost::OnRadio(uint32_t robot_id, const RadioPacket& packet) {
    const int id = static_cast<int>(robot_id);
    const Robot* robot = FindRobot(m_state, id);
    if (robot == nullptr || robot->frozen) return;
    // A robot sends a tick's packets before that tick's RobotTick: in lock-step they belong
    // to the tick its next RobotTick carries, which must lie in the open quantum.
    const uint64_t tick = m_realtime ? m_state.tick : m_lockstep.NextTick(id);
    if (!m_realtime && (packet.tick != tick || tick > m_lockstep.QuantumEnd())) {
        m_server->Drop(robot_id, "RadioPacket for tick " + std::to_string(packet.tick) + " (tick " +
                                     std::to_string(m_lockstep.Tick()) +
                                     " is open, the robot's next is " + std::to_string(tick) +
                                     ", the quantum's last " +
                                     std::to_string(m_lockstep.QuantumEnd()) + ")");
        return;
    }
    std::vector<RadioPacket>& sent = m_radio[id].pending[tick];
    // More than a frame of 802.11b could carry in one tick is no program's doing.
    const size_t MAX_PACKETS_PER_TICK = 512;
    if (sent.size() >= MAX_PACKETS_PER_TICK) {
        m_server->Drop(robot_id, "more than " + std::to_string(MAX_PACKETS_PER_TICK) +
                                     " RadioPackets in one tick");
        return;
    }
    sent.push_back(packet);
}

void SimulationHost::OnCpuReport(uint32_t robot_id, const CpuReport& report) {
    const int id = static_cast<int>(robot_id);
    if (m_records.find(id) == m_records.end()) return;
    m_cpu[id] = report;
}

void SimulationHost::StepRadio(uint64_t tick) {
    const FieldSpec& f = m_options.field;
    const double tick_bits = f.radio_bandwidth_kbps * 1000.0 * f.tick_s;
    // A robot may save up to 50 ms of its bandwidth, and always one full frame.
    const double burst_bits = std::max(tick_bits * 0.05 / f.tick_s, 1500.0 * 8.0);
    std::vector<std::pair<std::string, int>> senders;
    std::map<int, std::vector<RadioPacket>> this_tick;
    for (auto& [id, radio] : m_radio) {
        radio.budget_bits = std::min(radio.budget_bits + tick_bits, burst_bits);
        if (auto it = radio.pending.find(tick); it != radio.pending.end()) {
            this_tick[id] = std::move(it->second);
            radio.pending.erase(it);
        }
        if (this_tick.count(id) == 0 && radio.queue.empty()) continue;
        const Robot* robot = FindRobot(m_state, id);
        senders.emplace_back(robot ? robot->name : std::string(), id);
    }
    std::sort(senders.begin(), senders.end());
    // UDP, IP and 802.11 headers on top of the payload.
    auto bits_of = [](const RadioPacket& packet) {
        return (static_cast<double>(packet.payload.size()) + 28.0 + 34.0) * 8.0;
    };
    // A packet on the air: each robot in reach gets it, or loses it, after its delay.
    auto transmit = [&](int id, const RadioPacket& packet) {
        for (const Robot& other : m_state.robots) {
            if (other.id == id || other.frozen) continue;
            // Every robot hears the radio; its IP layer takes what is addressed to it, to its
            // /24 subnet's broadcast (the league gave each team a subnet of its own) or to
            // everyone.
            auto known = m_radio.find(other.id);
            const uint32_t to = known != m_radio.end() ? known->second.address : 0;
            const bool everyone = packet.dst_address == RADIO_BROADCAST;
            const bool subnet = (packet.dst_address & 0xffu) == 0xffu && to != 0 &&
                                (to & 0xffffff00u) == (packet.dst_address & 0xffffff00u);
            const bool addressed = to != 0 && to == packet.dst_address;
            if (!everyone && !subnet && !addressed) continue;
            if (m_radio_rng.Uniform01() < f.radio_loss) {
                ++m_radio[other.id].lost;
                continue;
            }
            const double delay_ms =
                std::max(0.0, f.radio_latency_ms +
                                  m_radio_rng.Uniform(-f.radio_jitter_ms, f.radio_jitter_ms));
            const uint64_t arrives = tick + static_cast<uint64_t>(delay_ms / (f.tick_s * 1000.0));
            InFlight flight{arrives, other.id, packet};
            flight.packet.tick = static_cast<uint32_t>(arrives);
            m_in_flight.push_back(std::move(flight));
        }
    };
    for (const auto& [name, id] : senders) {
        Radio& radio = m_radio[id];
        // What waited for bandwidth goes first, oldest first, as far as this tick's budget goes.
        while (!radio.queue.empty() && bits_of(radio.queue.front()) <= radio.budget_bits) {
            radio.budget_bits -= bits_of(radio.queue.front());
            transmit(id, radio.queue.front());
            radio.queue.pop_front();
        }
        for (RadioPacket& packet : this_tick[id]) {
            radio.address = packet.src_address;
            if (packet.dst_address == 0) {
                // The robot's announcement: its address, and its port map.
                radio.ports.clear();
                std::istringstream lines(packet.payload);
                MonitorRobotInfo::Port port;
                while (lines >> port.protocol >> port.robot_port >> port.host_port) {
                    if ((port.protocol == "tcp" || port.protocol == "udp") && port.robot_port > 0 &&
                        port.robot_port < 65536 && port.host_port > 0 && port.host_port < 65536) {
                        radio.ports.push_back(port);
                    }
                }
                continue;
            }
            ++radio.sent;
            // On the air at once if nothing waits and the budget allows; else into the
            // card's queue; lost when that is full.
            if (radio.queue.empty() && bits_of(packet) <= radio.budget_bits) {
                radio.budget_bits -= bits_of(packet);
                transmit(id, packet);
            } else if (radio.queue.size() < static_cast<size_t>(f.radio_queue)) {
                radio.queue.push_back(std::move(packet));
            } else {
                ++radio.lost;
            }
        }
    }
    // Handed over in the order they were sent; the rest stay in flight.
    std::vector<InFlight> later;
    for (InFlight& flight : m_in_flight) {
        if (flight.arrives > tick) {
            later.push_back(std::move(flight));
            continue;
        }
        const Robot* to = FindRobot(m_state, flight.to);
        if (to == nullptr || to->frozen) continue;
        if (m_server && m_server->Send(static_cast<uint32_t>(flight.to), flight.packet)) {
            ++m_radio[flight.to].received;
        }
    }
    m_in_flight.swap(later);
}

void SimulationHost::OnCameraImage(uint32_t robot_id, const CameraImage& image) {
    auto it = m_cameras.find(static_cast<int>(robot_id));
    if (it == m_cameras.end()) return;
    Camera& camera = it->second;
    // An answer to an older request (or to none) is stale or unasked: it is not kept.
    if (!camera.outstanding || image.request_id != camera.request_id) return;
    camera.outstanding = false;
    // An empty image means the robot's program does not run the camera: keep what was there.
    if (!image.png.empty()) camera.png = image.png;
}

std::optional<std::string> SimulationHost::CameraPng(int robot_id) {
    auto it = m_cameras.find(robot_id);
    if (it == m_cameras.end()) return std::nullopt;
    Camera& camera = it->second;
    if (!camera.outstanding && m_server != nullptr) {
        camera.request_id = m_next_camera_request++;
        if (m_server->Send(static_cast<uint32_t>(robot_id), CameraRequest{camera.request_id})) {
            camera.outstanding = true;
        }
    }
    if (camera.png.empty()) return std::nullopt;
    return camera.png;
}

void SimulationHost::OnStop() {
    m_stopped = true;
    if (m_timer) m_timer->cancel();
}

void SimulationHost::MaybeStepLockstep() {
    // More than one tick may be ready at once: after a pause, or when a robot leaves, the
    // others may have sent inputs for the rest of their quantum.
    while (!m_stopped && (!m_paused || m_step_once) && Gathered() && !Ended() &&
           m_lockstep.Ready()) {
        m_step_once = false;
        StepWith(m_lockstep.Advance(Now()));
        for (auto it = m_leaving.begin(); it != m_leaving.end();) {
            const auto [id, reason] = *it++;
            if (m_lockstep.Pending(id) == 0) LeaveNow(id, reason);
        }
    }
}

void SimulationHost::StepWith(const InputsById& inputs) {
    if (!m_realtime) {
        for (const auto& [id, input] : inputs) {
            auto it = m_members.find(id);
            if (it == m_members.end() || it->second.pending_joints.empty()) continue;
            it->second.joints = std::move(it->second.pending_joints.front());
            it->second.pending_joints.pop_front();
        }
    }
    const StepEvents events =
        Step(m_options.field, m_geometry, m_state, InputsInOrder(m_state, inputs), m_rng);
    for (const Robot& robot : m_state.robots) {
        RobotRecord& record = m_records[robot.id];
        record.ball_touches = robot.ball_touches;
        record.distance_walked = robot.distance_walked;
    }
    if (events.goal) {
        std::string by;
        if (const Robot* scorer = FindRobot(m_state, m_state.last_touch_id)) {
            if (scorer->team == events.scorer) ++m_records[scorer->id].goals;
            by = ", last touched by " + scorer->name;
        }
        Log("world: goal for " + std::string(TeamName(events.scorer)) + " at tick " +
            std::to_string(m_state.tick - 1) + by + "; red " + std::to_string(m_state.score[0]) +
            " : blue " + std::to_string(m_state.score[1]));
    }
    const uint64_t stepped = m_state.tick - 1;
    StepRadio(stepped);
    // Inside a quantum the robots run on without an answer.
    const bool answer = m_realtime || EndsQuantum(stepped, m_lockstep.Quantum());
    if (answer) {
        for (const Robot& robot : m_state.robots) {
            if (auto it = m_members.find(robot.id); it != m_members.end()) {
                it->second.believed = Pose{robot.x, robot.y, robot.heading};
            }
        }
    }
    if (m_server && answer) {
        m_server->Broadcast([this, stepped](uint32_t robot_id) -> std::optional<WorldTick> {
            const Robot* robot = FindRobot(m_state, static_cast<int>(robot_id));
            if (robot == nullptr || robot->frozen) return std::nullopt;
            return TickFor(robot_id, stepped);
        });
    }
    if (m_options.on_step) m_options.on_step(m_state);
}

WorldTick SimulationHost::TickFor(uint32_t robot_id, uint64_t tick) const {
    WorldTick out;
    out.tick = static_cast<uint32_t>(tick);
    const double r = m_options.field.ball_radius;
    out.ball = WireBall{m_state.ball.x, m_state.ball.y, r, r};
    for (const Robot& robot : m_state.robots) {
        if (robot.id == static_cast<int>(robot_id)) {
            out.pose = Pose{robot.x, robot.y, robot.heading};
            continue;
        }
        if (robot.off_field) continue;
        OtherRobot other;
        other.robot_id = static_cast<uint32_t>(robot.id);
        other.team = robot.team;
        other.pose = Pose{robot.x, robot.y, robot.heading};
        if (auto it = m_members.find(robot.id); it != m_members.end()) {
            other.joints = it->second.joints;
        }
        out.others.push_back(std::move(other));
    }
    return out;
}

void SimulationHost::ArmLateCheck() {
    if (m_stopped || !m_timer) return;
    // Polled rather than armed per tick: a tick lasts microseconds when robots are quick, and
    // rearming a timer for each would cost more than the step.
    const auto every = std::max(std::chrono::milliseconds(1), m_options.late_bound / 4);
    m_timer->expires_after(every);
    m_timer->async_wait([this](const boost::system::error_code& ec) {
        if (ec || m_stopped) return;
        CheckLate();
        ArmLateCheck();
    });
}

void SimulationHost::CheckLate() {
    // Paused or gathering, the robots wait for the world, not the other way round.
    if (m_paused || !Gathered()) return;
    for (int id : m_lockstep.Late(Now())) {
        ++m_dropped_late;
        m_records[id].dropped_late = true;
        const std::string why = "late: no input for tick " + std::to_string(m_lockstep.Tick()) +
                                " within " + std::to_string(m_options.late_bound.count()) + " ms";
        Log("world: dropping " + m_server->Describe(static_cast<uint32_t>(id)) + ": " + why);
        m_server->Drop(static_cast<uint32_t>(id), why);
        // A robot the server no longer knew would otherwise be waited for forever.
        if (const Robot* robot = FindRobot(m_state, id); robot != nullptr && !robot->frozen) {
            OnLeave(static_cast<uint32_t>(id), why);
        }
    }
}

void SimulationHost::RestartRealtimeClock() {
    const double period_us = m_options.field.tick_s * 1e6 / m_speed;
    m_realtime = std::make_unique<RealTimeClock>(
        Now(), Micros(std::max<int64_t>(1, std::llround(period_us))));
    for (const Robot& robot : m_state.robots) {
        if (!robot.frozen && !robot.off_field) m_realtime->AddRobot(robot.id);
    }
    ArmRealtime();
}

void SimulationHost::ArmRealtime() {
    if (m_stopped || !m_timer || !m_realtime) return;
    m_timer->expires_at(m_epoch + m_realtime->NextDue());
    m_timer->async_wait([this](const boost::system::error_code& ec) {
        if (ec || m_stopped) return;
        OnRealtimeTimer();
    });
}

void SimulationHost::OnRealtimeTimer() {
    if (!Gathered()) {
        // The wall clock starts when the last robot the match waits for is in.
        RestartRealtimeClock();
        return;
    }
    const int due = m_realtime->TicksDue(Now());
    for (int i = 0; i < due && !m_paused && !m_stopped && !Ended(); ++i) {
        StepWith(m_realtime->Advance());
    }
    ArmRealtime();
}

std::vector<MonitorRobotInfo> SimulationHost::RobotInfo() const {
    std::vector<MonitorRobotInfo> out;
    for (const Robot& robot : m_state.robots) {
        MonitorRobotInfo info;
        info.id = robot.id;
        info.name = robot.name;
        if (auto r = m_radio.find(robot.id); r != m_radio.end()) {
            info.radio_sent = r->second.sent;
            info.radio_received = r->second.received;
            info.radio_lost = r->second.lost;
            info.ports = r->second.ports;
        }
        if (auto c = m_cpu.find(robot.id); c != m_cpu.end()) info.cpu = c->second;
        if (auto it = m_members.find(robot.id); it != m_members.end()) {
            for (const JointAngle& joint : it->second.joints) {
                if (joint.id == JOINT_HEAD_PAN) info.head_pan_rad = joint.microrad * 1e-6;
            }
        }
        out.push_back(info);
    }
    return out;
}

void SimulationHost::SetPaused(bool paused) {
    if (paused == m_paused) return;
    m_paused = paused;
    Log(paused ? "world: paused" : "world: resumed");
    if (paused) return;
    if (m_realtime) {
        // The wall clock went on while paused; the world does not catch up on it.
        if (m_timer) m_timer->cancel();
        RestartRealtimeClock();
    } else {
        MaybeStepLockstep();
    }
}

void SimulationHost::StepOnce() {
    if (!m_paused) return;
    if (m_realtime) {
        StepWith(m_realtime->Advance());
        return;
    }
    // The step happens as soon as every robot's input for the open tick is in.
    m_step_once = true;
    MaybeStepLockstep();
}

void SimulationHost::SetSpeed(double factor) {
    if (!std::isfinite(factor) || factor <= 0.0) return;
    m_speed = std::clamp(factor, 0.01, 100.0);
    if (m_realtime && !m_paused) {
        if (m_timer) m_timer->cancel();
        RestartRealtimeClock();
    }
}

bool SimulationHost::PlaceRobot(int id, double x_mm, double y_mm, double heading_rad) {
    Robot* robot = FindRobot(m_state, id);
    if (robot == nullptr) {
        m_place_refusal = "no robot " + std::to_string(id);
        return false;
    }
    if (std::optional<std::string> bad = RobotPlacementError(
            m_options.field, m_geometry, x_mm, y_mm, heading_rad, robot->length, robot->width)) {
        m_place_refusal = "robot " + std::to_string(id) + " cannot stand there: " + *bad;
        return false;
    }
    robot->x = x_mm;
    robot->y = y_mm;
    robot->heading = std::remainder(heading_rad, 2.0 * M_PI);
    robot->blocked = false;
    robot->walk_marked = false;  // the next move walks on from here
    return true;
}

bool SimulationHost::PlaceBall(double x_mm, double y_mm) {
    if (std::optional<std::string> bad =
            BallPlacementError(m_options.field, m_geometry, x_mm, y_mm)) {
        m_place_refusal = "the ball cannot lie there: " + *bad;
        return false;
    }
    m_state.ball = world::Ball{x_mm, y_mm, 0.0, 0.0};
    return true;
}

std::vector<RobotRecord> SimulationHost::Records() const {
    std::vector<RobotRecord> out;
    for (const auto& [id, record] : m_records) {
        out.push_back(record);
        if (auto radio = m_radio.find(id); radio != m_radio.end()) {
            out.back().radio_sent = radio->second.sent;
            out.back().radio_received = radio->second.received;
            out.back().radio_lost = radio->second.lost;
        }
        if (auto c = m_cpu.find(id); c != m_cpu.end()) out.back().cpu = c->second;
    }
    return out;
}

std::string SimulationHost::SummaryText() const {
    std::ostringstream out;
    for (const auto& [id, r] : m_records) {
        out << "robot " << id << " " << r.name << " (" << TeamName(r.team) << "): goals " << r.goals
            << ", ball touches " << r.ball_touches << ", walked " << Fixed(r.distance_walked, 0)
            << " mm";
        if (r.left) out << ", left: " << r.leave_reason;
        out << "\n";
    }
    out << "score red " << m_state.score[0] << " : blue " << m_state.score[1] << " after "
        << m_state.tick << " ticks (" << Fixed(m_state.tick * m_options.field.tick_s, 3) << " s)\n";
    return out.str();
}

std::string SimulationHost::SummaryJson() const {
    nlohmann::ordered_json summary;
    summary["ticks"] = m_state.tick;
    summary["seconds"] = Decimals(m_state.tick * m_options.field.tick_s, 3);
    summary["score"] = {{"red", m_state.score[0]}, {"blue", m_state.score[1]}};
    summary["dropped_late"] = m_dropped_late;
    nlohmann::ordered_json robots = nlohmann::ordered_json::array();
    for (const auto& [id, r] : m_records) {
        const Robot* robot = FindRobot(m_state, id);
        nlohmann::ordered_json one;
        one["id"] = id;
        one["name"] = r.name;
        one["team"] = TeamName(r.team);
        one["goals"] = r.goals;
        one["ball_touches"] = r.ball_touches;
        one["distance_mm"] = Decimals(r.distance_walked, 1);
        if (auto radio = m_radio.find(id); radio != m_radio.end()) {
            one["radio"] = {{"sent", radio->second.sent},
                            {"received", radio->second.received},
                            {"lost", radio->second.lost}};
        }
        if (auto c = m_cpu.find(id); c != m_cpu.end()) one["cpu"] = CpuReportJson(c->second);
        if (robot) {
            one["x"] = Decimals(robot->x, 1);
            one["y"] = Decimals(robot->y, 1);
            one["heading"] = Decimals(robot->heading, 4);
            one["frozen"] = robot->frozen;
        }
        one["left"] = r.left;
        one["dropped_late"] = r.dropped_late;
        if (r.left) one["leave_reason"] = r.leave_reason;
        robots.push_back(std::move(one));
    }
    summary["robots"] = std::move(robots);
    // Names are the robots' own bytes: one that is not UTF-8 is written with replacements.
    return summary.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace world
