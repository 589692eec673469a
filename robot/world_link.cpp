// aibo-robot's link to the world server; the protocol's rules are in world/protocol.h and
// the world's reading of a RobotTick in world/world_host.h.
#include "world_link.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <unistd.h>

#include "body/body_state.h"
#include "world/world_host.h"

namespace aibo_robot {

namespace {

int32_t Microrad(double rad) { return static_cast<int32_t>(std::lround(rad * 1e6)); }

void AddJoints(const camera::JointAngles& j, std::vector<world::JointAngle>& out) {
    out.push_back({world::JOINT_HEAD_TILT, Microrad(j.tilt)});
    out.push_back({world::JOINT_HEAD_PAN, Microrad(j.pan)});
    out.push_back({world::JOINT_HEAD_ROLL, Microrad(j.roll)});
    for (int leg = 0; leg < 4; ++leg) {
        for (int k = 0; k < 3; ++k) {
            out.push_back({world::JointIdOfLeg(leg, k), Microrad(j.legs[leg][k])});
        }
    }
}

camera::JointAngles JointsOf(const std::vector<world::JointAngle>& joints) {
    camera::JointAngles j = camera::StandingJoints();
    for (const world::JointAngle& joint : joints) {
        const double rad = joint.microrad * 1e-6;
        if (joint.id == world::JOINT_HEAD_TILT) {
            j.tilt = rad;
        } else if (joint.id == world::JOINT_HEAD_PAN) {
            j.pan = rad;
        } else if (joint.id == world::JOINT_HEAD_ROLL) {
            j.roll = rad;
        } else if (joint.id >= 3 && joint.id < world::JOINT_COUNT) {
            j.legs[(joint.id - 3) / 3][(joint.id - 3) % 3] = rad;
        }
    }
    return j;
}

}  // namespace

bool ParseWorldAddress(const std::string& text, WorldLinkOptions* options) {
    std::string host = options->host;
    std::string port = text;
    if (const size_t colon = text.rfind(':'); colon != std::string::npos) {
        host = text.substr(0, colon);
        port = text.substr(colon + 1);
        if (host.empty()) host = "127.0.0.1";
    }
    if (port.empty() || port.size() > 5 ||
        port.find_first_not_of("0123456789") != std::string::npos) {
        return false;
    }
    const unsigned long number = std::strtoul(port.c_str(), nullptr, 10);
    if (number == 0 || number > 65535) return false;
    options->host = host;
    options->port = static_cast<uint16_t>(number);
    return true;
}

std::optional<world::Welcome> WorldLink::Connect(const WorldLinkOptions& options,
                                                 std::string* error) {
    m_options = options;
    world::Hello hello;
    hello.robot_name = options.name;
    hello.team = options.team;
    // A world started beside its robots (a team's script) may not listen yet: a refused
    // connection is tried again for a few seconds, said once.
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    std::optional<world::Welcome> welcome;
    for (bool said = false;;) {
        welcome = m_client.Connect(options.host, options.port, hello, std::chrono::milliseconds(10000));
        if (welcome || !m_client.NobodyListened() || std::chrono::steady_clock::now() > give_up) {
            break;
        }
        if (!said) {
            std::fprintf(stderr, "aibo-robot: the world at %s:%u does not answer yet (%s); trying again for 5 s\n",
                         options.host.c_str(), static_cast<unsigned>(options.port),
                         m_client.Error().c_str());
            said = true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    if (!welcome) {
        *error = m_client.Error();
        return std::nullopt;
    }
    m_tick = welcome->first_tick;
    m_quantum = welcome->quantum;
    if (welcome->tick_us > 0) m_tick_s = welcome->tick_us * 1e-6;
    return welcome;
}

void WorldLink::SetStack(openr::net::IpStack* stack) {
    m_stack = stack;
    m_stack->SetRadio([this](const openr::net::RadioDatagram& d) {
        // A program that sends more in one frame than any link carries is cut off here; the
        // world's link model drops what its bandwidth does not carry anyway.
        const size_t MAX_PER_FRAME = 256;
        if (m_radio_out.size() < MAX_PER_FRAME) m_radio_out.push_back(d);
    });
}

void WorldLink::OnFrame() {
    const openr::body::BodyPose pose = openr::body::ProcessBody().Pose();
    const openr::body::Step2D step = openr::body::ProcessBody().LastStep();
    world::RobotTick out;
    out.tick = m_tick;
    out.dx = step.dx_mm;
    out.dy = step.dy_mm;
    out.dtheta = step.dtheta_rad;
    out.attitude =
        world::Attitude{pose.stance.height_mm, pose.stance.pitch_rad, pose.stance.roll_rad};
    AddJoints(openr::image::MeasuredJointAngles(), out.joints);
    // The paws over the field as this robot's own move left them; the world turns them into
    // its body frame of the same pose.
    const double c = std::cos(pose.heading_rad);
    const double s = std::sin(pose.heading_rad);
    const openr::body::Vec3& up = pose.stance.up;
    openr::body::Vec3 paws[4];
    for (int leg = 0; leg < 4; ++leg) {
        const openr::body::Vec3& p = pose.paws[leg];
        paws[leg].x = pose.x_mm + c * p.x - s * p.y;
        paws[leg].y = pose.y_mm + s * p.x + c * p.y;
        paws[leg].z = pose.stance.height_mm + p.x * up.x + p.y * up.y + p.z * up.z;
        world::WireContact contact;
        contact.x = paws[leg].x;
        contact.y = paws[leg].y;
        contact.z = std::max(0.0, paws[leg].z);
        if (m_has_last_paws) {
            contact.vx = (paws[leg].x - m_last_paws[leg].x) / m_tick_s;
            contact.vy = (paws[leg].y - m_last_paws[leg].y) / m_tick_s;
        }
        out.contacts.push_back(contact);
    }
    std::optional<world::WorldTick> answer;
    bool sent = true;
    if (m_stack && (m_ticks == 0 || m_stack->Mappings().size() != m_ports_told)) {
        // The world learns this robot's address before its program sends anything, and its
        // port map (for the monitor's links) whenever that grows: "tcp 80 20080" a line.
        std::string ports;
        for (const openr::net::PortMapping& m : m_stack->Mappings()) {
            std::string line = m.protocol + " " + std::to_string(m.robot_port) + " " +
                               std::to_string(m.host_port) + "\n";
            if (ports.size() + line.size() > world::MAX_RADIO_PAYLOAD) break;
            ports += line;
        }
        m_ports_told = m_stack->Mappings().size();
        m_radio_out.insert(m_radio_out.begin(),
                           openr::net::RadioDatagram{m_stack->Config().address, 0, 0, 0, ports});
    }
    for (const openr::net::RadioDatagram& d : m_radio_out) {
        world::RadioPacket packet{m_tick,     d.src_address, d.src_port, d.dst_address,
                                  d.dst_port, d.payload,     d.protocol};
        if (!m_client.Send(packet)) sent = false;
    }
    m_radio_out.clear();
    // Once a virtual second (125 ticks of 8 ms), the second's last tick.
    constexpr uint32_t CPU_REPORT_TICKS = 125;
    if (m_cpu_report && (m_tick + 1) % CPU_REPORT_TICKS == 0) {
        world::CpuReport report = m_cpu_report();
        report.tick = m_tick;
        if (!m_client.Send(world::Message{std::move(report)})) sent = false;
    }
    if (!world::EndsQuantum(m_tick, m_quantum)) {
        // Inside a quantum: the world answers at its end. The paws' velocities go on from
        // where this robot's own move put them.
        if (!sent || !m_client.Send(out)) Gone();
        if (m_stack) m_stack->RadioTick();
        for (int leg = 0; leg < 4; ++leg) m_last_paws[leg] = paws[leg];
        m_has_last_paws = true;
        ++m_tick;
        ++m_ticks;
        return;
    }
    if (sent && m_client.Send(out)) {
        answer = m_client.ReceiveTick(m_options.timeout);
        // In real time the world may have stepped more than once: the newest answer counts.
        while (answer) {
            std::optional<world::WorldTick> more =
                m_client.ReceiveTick(std::chrono::milliseconds(0));
            if (!more) break;
            answer = more;
        }
    }
    if (!answer) Gone();
    Apply(*answer);
    AnswerCamera(answer->tick);
    if (m_stack) {
        for (world::RadioPacket& p : m_client.TakeRadio()) {
            m_stack->RadioIn(openr::net::RadioDatagram{p.src_address, p.src_port, p.dst_address,
                                                      p.dst_port, std::move(p.payload),
                                                      p.protocol});
        }
        // TCP between robots: its timers run on the robot's frames.
        m_stack->RadioTick();
    }
    // The world's answer moved the body to the world's pose; the paws follow it.
    const openr::body::BodyPose placed = openr::body::ProcessBody().Pose();
    const double pc = std::cos(placed.heading_rad);
    const double ps = std::sin(placed.heading_rad);
    for (int leg = 0; leg < 4; ++leg) {
        const openr::body::Vec3& p = placed.paws[leg];
        m_last_paws[leg].x = placed.x_mm + pc * p.x - ps * p.y;
        m_last_paws[leg].y = placed.y_mm + ps * p.x + pc * p.y;
        m_last_paws[leg].z = paws[leg].z;
    }
    m_has_last_paws = true;
    m_tick = answer->tick + 1;
    ++m_ticks;
}

void WorldLink::Gone() {
    std::fprintf(stderr, "aibo-robot: the world at %s:%u is gone after %llu ticks (%s); stopping\n",
                 m_options.host.c_str(), static_cast<unsigned>(m_options.port),
                 static_cast<unsigned long long>(m_ticks), m_client.Error().c_str());
    std::fflush(stdout);
    std::fflush(stderr);
    // Objects' global destructors never run on the robot; the run just ends.
    _exit(0);
}

namespace {

// More than the world's fastest move in a tick (FieldSpec::max_robot_speed, 40 mm and 0.1 rad
// in 8 ms): the body was carried, not walked back.
constexpr double CARRIED_MM = 60.0;
constexpr double CARRIED_RAD = 0.3;

}  // namespace

void WorldLink::Apply(const world::WorldTick& tick) {
    // The world either took this frame's move, cut it, or refused it (the body goes back by
    // at most the move), or a referee's hand (a placing, the monitor's drag) carried the body
    // elsewhere: a hand that carries a robot sets it down on its paws, fallen or not.
    const openr::body::BodyPose legs = openr::body::ProcessBody().Pose();
    const double carried = std::hypot(tick.pose.x - legs.x_mm, tick.pose.y - legs.y_mm);
    const double turned = std::fabs(
        std::remainder(tick.pose.heading - legs.heading_rad, 2.0 * 3.14159265358979323846));
    if (m_ticks > 1 && (carried > CARRIED_MM || turned > CARRIED_RAD))
        openr::body::ProcessBody().SetUpright();
    openr::body::ProcessBody().SetFieldPose(tick.pose.x, tick.pose.y, tick.pose.heading);
    if (!m_field) return;
    camera::WorldState view;
    view.has_ball = true;
    view.ball.position[0] = tick.ball.x;
    view.ball.position[1] = tick.ball.y;
    view.ball.position[2] = tick.ball.z;
    for (const world::OtherRobot& other : tick.others) {
        camera::RobotState robot;
        robot.team = other.team == world::Team::Red ? camera::Team::RED : camera::Team::BLUE;
        robot.x = other.pose.x;
        robot.y = other.pose.y;
        robot.heading = other.pose.heading;
        robot.joints = JointsOf(other.joints);
        view.robots.push_back(robot);
    }
    m_field->SetWorld(view);
}

void WorldLink::AnswerCamera(uint32_t tick) {
    if (m_camera == nullptr) return;
    if (std::optional<world::CameraRequest> request = m_client.TakeCameraRequest()) {
        m_camera_request = request->request_id;
        m_camera->RequestPanel();
    }
    if (!m_camera_request) return;
    std::optional<std::string> png = m_camera->TakePanel();
    if (!png) return;
    // A failed send shows up as the world gone at the next tick.
    m_client.Send(world::CameraImage{*m_camera_request, tick, std::move(*png)});
    m_camera_request.reset();
}

void WorldLink::Leave(const std::string& reason) {
    if (!m_client.IsConnected()) return;
    if (m_cpu_report) {
        world::CpuReport report = m_cpu_report();
        report.tick = m_tick > 0 ? m_tick - 1 : 0;
        report.last = true;
        m_client.Send(world::Message{std::move(report)});
    }
    m_client.Leave(reason);
}

}  // namespace aibo_robot
