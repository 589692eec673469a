// The camera pipeline behind OVirtualRobotComm.FbkImageSensor on the
// embedded field: the scene rendered from the camera pose with OSMesa, the
// CMOS model (line exposure, distortion, vignetting, blur, noise, the
// settings ControlPrimitive chose), the multiresolution filter and the colour
// detection engine, written as an OFbkImageVectorData.
//
// It renders once per image, in as many row bands as the head's motion since
// the last image needs (the CMOS model plans them): each band sees the
// camera where it was when those rows were exposed, on a straight path from
// the last image's pose to this one's.
#pragma once

#include <camera/cmos.h>
#include <camera/image.h>
#include <camera/renderer.h>
#include <camera/scene.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "body/image_sensor.h"
#include "world/field.h"

namespace openr {
namespace image {

struct CameraSourceOptions {
    std::string scene_path;        // the field (data/scenes/field_2004.scene)
    // A field to draw in place of the one the scene names (a world's, from its Welcome).
    std::optional<world::FieldSpec> field;
    std::string profile = "full";  // a preset name or a profile file
    // Where to write what the robot sees (render, CMOS image, layers,
    // colour classes side by side), every dump_every-th image; empty: never.
    std::string dump_dir;
    int dump_every = 25;
};

// A scripted change of the ball's place at a virtual time, as a scenario
// moves it for a robot to follow.
struct BallMove {
    aperios::Micros at;
    double x_mm, y_mm;
};

// The embedded field, for a robot running with no world server: the
// scenario's ball and robots, the ball moved at scripted times, and this
// robot (the scenario's first, or one added at the centre) placed where its
// legs have carried it from its start pose.
class EmbeddedField {
public:
    explicit EmbeddedField(::camera::WorldState scenario, std::vector<BallMove> moves = {});
    // The world at virtual time `at`, this robot posed by its measured joints.
    void StateAt(aperios::Micros at, ::camera::WorldState& out) const;
    // This robot now: its start pose moved by the body's displacement, its
    // joints as measured.
    ::camera::RobotState Self() const;
    // The camera pose of Self().
    ::camera::CameraPose CameraNow() const;
    // The world server's view replaces the scenario: the ball (none if !has_ball) and the
    // other robots as `world` gives them (its robots are the others only; this robot stays
    // robot 0, posed by its own body). Called once per motion frame by the world link.
    void SetWorld(const ::camera::WorldState& world);

private:
    mutable std::mutex m_mutex;
    ::camera::WorldState m_scenario;
    std::vector<BallMove> m_moves;
};

// The measured joints of this robot's head and legs as the renderer poses a robot.
::camera::JointAngles MeasuredJointAngles();

// Reads "T,X,Y" (seconds, mm, mm) for --ball-at; false if malformed.
// The limits of a ball move: its time (s) and coordinates (mm).
constexpr double MAX_BALL_MOVE_S = 86400.0;
constexpr double MAX_BALL_MOVE_MM = 100000.0;
bool ParseBallMove(const std::string& text, BallMove* move);

class CameraImageSource : public body::ImageSource {
public:
    // The camera pose in the field frame now; and the state of the field
    // (ball, robots) at a virtual time.
    using PoseNow = std::function<::camera::CameraPose()>;
    using WorldAt = std::function<void(aperios::Micros, ::camera::WorldState&)>;

    // Loads the scene and the profile; throws std::runtime_error (the
    // scene's or the profile's file:line message) if either is bad.
    CameraImageSource(const CameraSourceOptions& options, PoseNow pose, WorldAt world);
    ~CameraImageSource() override;

    std::size_t VectorSize() const override;
    void Capture(aperios::Micros now, longword frame, OFbkImageVectorData* vector) override;

    const ::camera::FieldScene& Scene() const { return m_scene; }

    // Asks for the paper's Fig. 5 panel (plain render, CMOS image, colour classes side by
    // side, 3 x 352 x 288) of the next image captured; any thread may call it.
    void RequestPanel();
    // That panel as PNG bytes once an image was captured after the request, once; nothing
    // before. A robot whose programs never observe the image sensor captures no image, so
    // its request stays unanswered.
    std::optional<std::string> TakePanel();

private:
    void Dump(longword frame, const OFbkImageVectorData* vector);
    // The three Fig. 5 images into the top 288 rows of `panel` (at least 3 x 352 wide).
    void DrawFig5(const OFbkImageVectorData* vector, ::camera::RgbImage& panel);

    CameraSourceOptions m_options;
    PoseNow m_pose_now;
    WorldAt m_world_at;
    ::camera::FieldScene m_scene;
    // Made at the first image: a run whose programs never look pays nothing.
    std::unique_ptr<::camera::Renderer> m_renderer;
    std::unique_ptr<::camera::CmosModel> m_model;
    ::camera::CmosBuffers m_buffers;
    ::camera::RgbImage m_exposed;
    ::camera::YCrCbImage m_sensor;
    ::camera::WorldState m_world;
    ::camera::CameraPose m_last_pose;
    aperios::Micros m_last_at = -1;
    word m_field_counter = 0;
    std::uint64_t m_images = 0;
    std::mutex m_panel_mutex;
    bool m_panel_wanted = false;
    std::optional<std::string> m_panel_png;
};

}  // namespace image
}  // namespace openr
