// The robot's end of the world server: aibo-robot --world HOST:PORT. It joins the world with
// a Hello, takes its start pose from the Welcome, and then, once per 8 ms motion frame (the
// virtual robot's frame hook), sends the body's move, attitude, joints and paw contacts for
// the tick and waits for the world's answer; the answer puts the body where the world says it
// is and gives the camera the ball and the other robots to draw. Robot code learns nothing of
// the world but through the camera's images and the body's sensors. A CameraRequest from the
// world (the monitor's click on this robot) is answered, a frame or more later, with a
// CameraImage: the Fig. 5 panel of the next image the camera captures. A robot whose programs
// never observe the image sensor captures none and does not answer; the world then has no
// image to show for it.
//
// With a sync quantum (the Welcome's, protocol.h) the link waits only at the last tick of
// each quantum; at the others it sends the tick and lets the robot run on: the body moves by
// its own legs, the camera draws the ball and the other robots of the last answer, and the
// world's packets and camera requests wait in the socket until that answer.
//
// A robot run with --cpu tells the world its objects' CPU report (protocol.h's CpuReport) once
// a virtual second, before the RobotTick that ends the second, and a last time when it leaves;
// the monitor shows it beside the robot.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "body/ers210_geometry.h"
#include "camera/camera_source.h"
#include "net/ip_stack.h"
#include "world/client.h"

namespace aibo_robot {

struct WorldLinkOptions {
    std::string host = "127.0.0.1";
    uint16_t port = 5210;
    std::string name = "aibo";
    world::Team team = world::Team::Red;
    // A world that has not answered a tick in this long is taken for gone. Long, because a
    // paused world (the monitor) holds its robots in lock-step; a world that dies closes
    // the connection and is noticed at once.
    std::chrono::milliseconds timeout{600000};
};

// "HOST:PORT" (or ":PORT", or "PORT") into options; false if malformed.
bool ParseWorldAddress(const std::string& text, WorldLinkOptions* options);

class WorldLink {
public:
    // Connects and joins; nothing, with *error saying why, if the world refuses or is not there.
    std::optional<world::Welcome> Connect(const WorldLinkOptions& options, std::string* error);
    // The camera's field, which the world's answers update (may stay unset: no camera).
    void SetField(openr::image::EmbeddedField* field) { m_field = field; }
    // The camera that answers the world's CameraRequests (may stay unset: none answered).
    void SetCamera(openr::image::CameraImageSource* camera) { m_camera = camera; }
    // The robot's network stack: the UDP datagrams its programs send to other robots go to
    // the world before each tick's RobotTick, and the world's come back into it.
    void SetStack(openr::net::IpStack* stack);
    // What the robot's CPU report says now (--cpu); unset: the link sends none.
    void SetCpuReport(std::function<world::CpuReport()> report) {
        m_cpu_report = std::move(report);
    }
    // One motion frame: send this tick, wait for the world, apply its answer. A world that is
    // gone ends the process with a message on stderr and exit status 0.
    void OnFrame();
    // Says Bye, at the end of the run, after the last CPU report if there is one.
    void Leave(const std::string& reason);
    uint64_t Ticks() const { return m_ticks; }

private:
    void Apply(const world::WorldTick& tick);
    // Says the world is gone and ends the process (status 0).
    [[noreturn]] void Gone();
    void AnswerCamera(uint32_t tick);

    WorldLinkOptions m_options;
    world::Client m_client;
    uint32_t m_tick = 0;
    uint32_t m_quantum = 1;
    uint64_t m_ticks = 0;
    double m_tick_s = 0.008;
    openr::image::EmbeddedField* m_field = nullptr;
    openr::image::CameraImageSource* m_camera = nullptr;
    std::optional<uint32_t> m_camera_request;  // the request id the panel will answer
    openr::net::IpStack* m_stack = nullptr;
    std::function<world::CpuReport()> m_cpu_report;
    std::vector<openr::net::RadioDatagram> m_radio_out;  // sent during this frame
    size_t m_ports_told = 0;  // the stack's port mappings the world knows of
    // The paws over the field at the last frame, for their velocities.
    openr::body::Vec3 m_last_paws[4];
    bool m_has_last_paws = false;
};

}  // namespace aibo_robot
