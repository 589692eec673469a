// The world behind aibo-world: a WorldHost that runs the world library (Step over a
// WorldState on a FieldSpec) for the robots the server connects, and the MonitorBackend the
// web monitor drives.
//
// Joining. The protocol's Hello carries no start pose, so the host places each robot: at a
// pose the host was told for its name (SimulationOptions::placements, aibo-world --place),
// else at the first of its team's kick-off slots (KickOffPose) that nobody stands on, so that
// the slot of a robot that left is used again. The Welcome tells the robot where it stands.
// A name that could break a log line (CheckRobotName) or that a robot on the field already
// has is refused, and so is every RobotTick no ERS-210 could send (CheckRobotTick,
// input_check.h): that robot is dropped, the others go on.
//
// Ticking. In lock-step (the default) tick t is stepped once every robot on the field and
// not frozen has sent its RobotTick for t; a robot whose input is late_bound late is dropped
// with a log line naming it and the world goes on without it. In real time the world steps
// every tick period of the wall clock (divided by the speed), with the last input of a robot
// that sent nothing new. After each step every robot gets its WorldTick: its true pose (a
// wall or a robot may have stopped it), the ball, and the other robots with their joints.
//
// The sync quantum (SimulationOptions::quantum, lock-step only; protocol.h). With a quantum of
// Q ticks the robots send their inputs for a whole quantum without waiting and the world
// answers only after the quantum's last tick. The world still steps every tick, with every
// robot's input for it, in id order, so collisions, kicks and goals are resolved tick by tick
// from the same inputs whatever order they arrive in: a match repeats for any quantum. What
// the quantum costs is what the robots do not know between two answers: a robot moves its
// body by its own legs (a wall or a robot may have stopped it in the world), and its camera
// draws the ball and the other robots where the last answer put them.
//
// Inputs. A RobotTick's displacement is in the body frame at the start of the tick and goes
// to Step as it is. Its contact points are in the field frame as the robot saw them after its
// own move, with velocities over the field; the host turns them into the body frame of the
// pose the input proposes, with velocities relative to the body, as Step wants them. That pose
// is the one the robot believes in: the pose of its last WorldTick moved by every input it
// sent since (at quantum 1, the world's own), so that a paw stays on the body even when the
// world stopped the body and the robot does not know it yet.
//
// Joint ids on the wire: 0 head tilt, 1 head pan, 2 head roll, then 3 + 3 * leg + k for the
// legs (left fore, left hind, right fore, right hind; k: rotator, abductor, knee), the order
// of the camera's JointAngles.
//
// Leaving. With a quantum above 1, a robot that leaves (or is dropped) with inputs sent for
// ticks not yet stepped leaves after the last of them is stepped, so that when it leaves
// follows from what it sent, not from when the other robots' inputs arrived (at the end of a
// match the robots stop inside a quantum); until then it stands on the field. At quantum 1 it
// leaves at once, as in the exact lock-step, its input for the open tick unused.
//
// CPU reports. A robot run with --cpu sends its objects' CPU report once a virtual second and
// at its end (protocol.h); the host keeps each robot's latest, shows it in the monitor beside
// the robot and writes it into the summary, also for a robot that has left.
//
// Pause holds the world: no tick is stepped (in lock-step the robots wait for their
// WorldTick), and late robots are not dropped while paused.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <deque>
#include <vector>

#include <boost/asio/steady_timer.hpp>

#include "world/clock.h"
#include "world/field.h"
#include "world/monitor_backend.h"
#include "world/protocol.h"
#include "world/rng.h"
#include "world/server.h"
#include "world/state.h"
#include "world/step.h"

namespace world {

// Joint ids on the wire (see above).
constexpr uint8_t JOINT_HEAD_TILT = 0;
constexpr uint8_t JOINT_HEAD_PAN = 1;
constexpr uint8_t JOINT_HEAD_ROLL = 2;
constexpr uint8_t JointIdOfLeg(int leg, int k) { return static_cast<uint8_t>(3 + 3 * leg + k); }
constexpr uint8_t JOINT_COUNT = 15;

// Where the n-th robot (0-based) of a team stands at kick-off: in its own half, facing the
// other goal, the first one a metre behind the centre spot, the next ones beside and behind.
Pose KickOffPose(Team team, size_t n);
// A robot joins at the first of a team's slots 0 .. MAX_KICK_OFF_SLOTS - 1 that lies on the
// field and that no robot stands on; with none free it is refused.
constexpr size_t MAX_KICK_OFF_SLOTS = 64;

struct SimulationOptions {
    FieldSpec field = DefaultField2004();
    // The world's random draws (kicks); also handed to each robot in its Welcome.
    uint64_t seed = 0;
    bool realtime = false;
    // Lock-step: a robot this late with its input is dropped.
    std::chrono::milliseconds late_bound{2000};
    // A robot that leaves stays on the field, frozen, instead of being taken off.
    bool freeze_on_leave = false;
    size_t max_robots = 32;
    // No tick is stepped before this many robots have joined (a match starts with its
    // teams on the field); 0 or 1: the first robot starts the world.
    size_t wait_for_robots = 0;
    // Lock-step: ticks between two exchanges with each robot (1 to MAX_QUANTUM; 1, the exact
    // lock-step, in real time).
    uint32_t quantum = 1;
    // Start poses by robot name; robots not named here take their kick-off slot.
    std::map<std::string, Pose> placements;
    // The robots of a match, in its file's order: the robot named k-th here is robot k + 1
    // whenever it joins, and the world steps its robots in the order of their ids, so that
    // the order in which the processes happened to join changes nothing (aibo-match passes
    // its robots). Robots not named here take the ids after these, in the order they join.
    std::vector<std::string> slots;
    // No tick is stepped once this many have been (0: no end): with a quantum the robots may
    // have sent inputs past the end.
    uint64_t stop_after_ticks = 0;
    // Called after every step, with the state just stepped (the app stops after N ticks).
    std::function<void(const WorldState&)> on_step;
};

// What the world remembers about a robot, on the field or gone, for the summary.
struct RobotRecord {
    int id = 0;
    std::string name;
    Team team = Team::Red;
    uint32_t goals = 0;  // goals its team scored with it the last to touch the ball
    uint32_t ball_touches = 0;
    double distance_walked = 0.0;  // mm
    bool left = false;             // it left (or was dropped) before the end
    std::string leave_reason;
    bool dropped_late = false;
    // Its datagrams on the radio: sent, delivered to it, lost (to it, or over its bandwidth).
    uint64_t radio_sent = 0, radio_received = 0, radio_lost = 0;
    // Its latest CPU report (a robot run with --cpu), the last of its run once it has left.
    std::optional<CpuReport> cpu;
};

class SimulationHost : public WorldHost, public MonitorBackend {
public:
    explicit SimulationHost(SimulationOptions options = {});
    ~SimulationHost() override;

    // WorldHost.
    void Attach(Server& server) override;
    JoinResult OnJoin(const Hello& hello, const std::string& peer) override;
    void OnInput(uint32_t robot_id, const RobotTick& tick) override;
    void OnLeave(uint32_t robot_id, const std::string& reason) override;
    void OnCameraImage(uint32_t robot_id, const CameraImage& image) override;
    void OnRadio(uint32_t robot_id, const RadioPacket& packet) override;
    void OnCpuReport(uint32_t robot_id, const CpuReport& report) override;
    void OnStop() override;

    // MonitorBackend.
    WorldState Snapshot() const override { return m_state; }
    std::vector<MonitorRobotInfo> RobotInfo() const override;
    bool Paused() const override { return m_paused; }
    double Speed() const override { return m_speed; }
    void SetPaused(bool paused) override;
    void StepOnce() override;
    void SetSpeed(double factor) override;
    bool PlaceRobot(int id, double x_mm, double y_mm, double heading_rad) override;
    bool PlaceBall(double x_mm, double y_mm) override;
    std::string PlaceRefusal() const override { return m_place_refusal; }

    // The latest camera PNG the robot sent (plain render, CMOS image and colour classes side
    // by side), or nothing before the first arrives or for a robot not connected. Each call
    // asks the robot for a fresher one unless a request to it is still unanswered, so a page
    // that polls sees the image follow the robot. One image per robot is kept.
    std::optional<std::string> CameraPng(int robot_id);

    // The world as it stands, and every robot that joined, in id order.
    const WorldState& State() const { return m_state; }
    std::vector<RobotRecord> Records() const;
    uint64_t DroppedLate() const { return m_dropped_late; }
    // The tick the world steps next.
    uint64_t CurrentTick() const { return m_state.tick; }
    // One line per robot and the score, as aibo-world prints them at the end.
    std::string SummaryText() const;
    // The same as a JSON object, for aibo-match.
    std::string SummaryJson() const;

private:
    struct Camera {
        std::string png;  // the latest non-empty answer
        bool outstanding = false;
        uint32_t request_id = 0;
    };
    struct Member {
        std::vector<JointAngle> joints;  // those of its last tick stepped
        // Lock-step: the joints of its inputs not yet stepped, in order; they become
        // `joints` when their tick is stepped, so that what the others draw, and what the
        // monitor shows, follows the ticks, not the arrival of inputs sent ahead.
        std::deque<std::vector<JointAngle>> pending_joints;
        uint32_t last_tick = 0;          // real time: the tick of its last RobotTick
        // Where the robot believes it stands before its next input: the pose of its last
        // WorldTick (or its start) moved by the inputs it sent since.
        Pose believed;
    };
    // One robot's side of the radio.
    struct Radio {
        uint32_t address = 0;               // the robot's own, from its packets
        // Sent for the ticks not yet stepped, by tick, each in order.
        std::map<uint64_t, std::vector<RadioPacket>> pending;
        std::deque<RadioPacket> queue;       // waiting for bandwidth, oldest first
        double budget_bits = 0.0;            // what its bandwidth still carries
        uint64_t sent = 0, received = 0, lost = 0;
        std::vector<MonitorRobotInfo::Port> ports;  // from its latest announcement
    };
    struct InFlight {
        uint64_t arrives = 0;  // the tick before whose WorldTick it is handed over
        int to = 0;
        RadioPacket packet;
    };
    // The radio's work at each step: this tick's packets through the link model (in the
    // order of the senders' names, so the draws do not follow the OS), then handing over
    // what arrives now, before the WorldTicks.
    void StepRadio(uint64_t tick);

    // The input for Step, from the pose the robot believes in; *proposed: that pose moved by it.
    RobotInput ToInput(const Pose& believed, const RobotTick& tick, Pose* proposed) const;
    // Steps one tick with these inputs and sends every robot its WorldTick.
    void StepWith(const InputsById& inputs);
    // Steps every tick whose inputs are all in (and not paused, not past the end).
    void MaybeStepLockstep();
    // Takes the robot off (or freezes it) now.
    void LeaveNow(int id, const std::string& reason);
    void ArmLateCheck();
    void CheckLate();
    void ArmRealtime();
    void OnRealtimeTimer();
    void RestartRealtimeClock();
    bool Gathered() const { return m_joined >= m_options.wait_for_robots; }
    bool Ended() const {
        return m_options.stop_after_ticks > 0 && m_state.tick >= m_options.stop_after_ticks;
    }
    WorldTick TickFor(uint32_t robot_id, uint64_t tick) const;
    Micros Now() const;
    std::optional<Pose> FreeKickOffPose(Team team) const;
    void Log(const std::string& line) const;

    SimulationOptions m_options;
    FieldGeometry m_geometry;
    Rng m_rng;
    Rng m_radio_rng;  // apart from m_rng: radio traffic does not change the ball's kicks
    WorldState m_state;
    Server* m_server = nullptr;
    std::unique_ptr<boost::asio::steady_timer> m_timer;
    LockStepClock m_lockstep;
    std::unique_ptr<RealTimeClock> m_realtime;
    std::map<int, Member> m_members;
    std::map<int, Camera> m_cameras;  // connected robots only
    std::map<int, Radio> m_radio;
    std::vector<InFlight> m_in_flight;
    std::map<int, std::string> m_leaving;  // gone, with inputs still to step: why
    uint32_t m_next_camera_request = 1;
    std::map<int, RobotRecord> m_records;
    std::map<int, CpuReport> m_cpu;  // each robot's latest, kept when it leaves
    std::string m_place_refusal;
    int m_next_id = 1;
    size_t m_joined = 0;
    bool m_paused = false;
    bool m_step_once = false;
    bool m_stopped = false;
    double m_speed = 1.0;
    uint64_t m_dropped_late = 0;
    std::chrono::steady_clock::time_point m_epoch;
};

}  // namespace world
