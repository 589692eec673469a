// The embedded field's camera: render, CMOS model, filters, one image vector.
#include "camera/camera_source.h"

#include <camera/cdt.h>
#include <camera/colour.h>
#include <camera/multires.h>
#include <camera/png.h>
#include <camera/robot.h>

#include <OPENR/OFbkImage.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "body/body_state.h"
#include "body/camera_pose.h"
#include "body/ers210_primitives.h"
#include "body/joints.h"
#include "camera/camera_settings.h"
#include "camera/cdt_state.h"
#include "camera/fbk_image_vector.h"

namespace openr {
namespace image {

namespace {

constexpr double DEG = 180.0 / 3.14159265358979323846;

::camera::CmosProfile ProfileFor(const std::string& profile) {
    if (profile == "ideal" || profile == "paper" || profile == "full") {
        return ::camera::Preset(profile);
    }
    return ::camera::LoadProfile(profile);
}

// The robot's choice of settings (OPrimitiveControl_CameraParam values) as
// the CMOS model names them.
::camera::CameraSettings ModelSettings(const CameraParams& p) {
    ::camera::CameraSettings s;
    s.white_balance = p.white_balance == ocamparamWB_INDOOR_MODE ? ::camera::WhiteBalance::INDOOR
                      : p.white_balance == ocamparamWB_OUTDOOR_MODE
                          ? ::camera::WhiteBalance::OUTDOOR
                          : ::camera::WhiteBalance::FLUORESCENT;
    s.gain = p.gain == ocamparamGAIN_LOW    ? ::camera::Gain::LOW
             : p.gain == ocamparamGAIN_HIGH ? ::camera::Gain::HIGH
                                            : ::camera::Gain::MID;
    s.shutter = p.shutter == ocamparamSHUTTER_SLOW  ? ::camera::Shutter::SLOW
                : p.shutter == ocamparamSHUTTER_MID ? ::camera::Shutter::MID
                                                    : ::camera::Shutter::FAST;
    return s;
}

// The optical axis (the camera's z, the matrix's third column) as yaw and
// pitch in degrees.
void AxisAngles(const ::camera::CameraPose& pose, double* yaw, double* pitch) {
    const double* m = pose.rotation;
    *yaw = std::atan2(m[5], m[2]) * DEG;
    *pitch = std::asin(std::fmax(-1.0, std::fmin(1.0, m[8]))) * DEG;
}

// The pose a fraction s of the way from a to b: positions and matrices
// blended, the matrix made a rotation again (z kept, x made normal to it).
::camera::CameraPose Blend(const ::camera::CameraPose& a, const ::camera::CameraPose& b, double s) {
    ::camera::CameraPose p;
    for (int i = 0; i < 3; ++i) p.position[i] = a.position[i] + s * (b.position[i] - a.position[i]);
    double m[9];
    for (int i = 0; i < 9; ++i) m[i] = a.rotation[i] + s * (b.rotation[i] - a.rotation[i]);
    double z[3] = {m[2], m[5], m[8]}, x[3] = {m[0], m[3], m[6]};
    double nz = std::sqrt(z[0] * z[0] + z[1] * z[1] + z[2] * z[2]);
    for (double& v : z) v /= nz;
    double d = x[0] * z[0] + x[1] * z[1] + x[2] * z[2];
    for (int i = 0; i < 3; ++i) x[i] -= d * z[i];
    double nx = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    for (double& v : x) v /= nx;
    double y[3] = {z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2], z[0] * x[1] - z[1] * x[0]};
    for (int r = 0; r < 3; ++r) {
        p.rotation[3 * r + 0] = x[r];
        p.rotation[3 * r + 1] = y[r];
        p.rotation[3 * r + 2] = z[r];
    }
    return p;
}

// Layer pixels to RGB, each scaled up to a tile of tile_w x tile_h.
void PutYCrCb(const OFbkImage& y, const OFbkImage& cr, const OFbkImage& cb, int x0, int y0,
              int scale, ::camera::RgbImage& out) {
    for (int v = 0; v < y.Height(); ++v) {
        for (int u = 0; u < y.Width(); ++u) {
            double Y = y.Pixel(u, v), R = Y + 1.4025 * (cr.Pixel(u, v) - 128.0);
            double B = Y + 1.7730 * (cb.Pixel(u, v) - 128.0);
            double G = (Y - 0.299 * R - 0.114 * B) / 0.587;
            for (int dy = 0; dy < scale; ++dy) {
                std::uint8_t* row = out.Row(y0 + v * scale + dy);
                for (int dx = 0; dx < scale; ++dx) {
                    std::uint8_t* px = row + 3 * (x0 + u * scale + dx);
                    px[0] = ::camera::ClampToByte(R);
                    px[1] = ::camera::ClampToByte(G);
                    px[2] = ::camera::ClampToByte(B);
                }
            }
        }
    }
}

// The 15 joints a camera::JointAngles holds, in its order: head tilt, pan,
// roll, then each leg's J1, J2, J3 (left fore, left hind, right fore, right
// hind). Looked up in the primitive table once: the camera reads them for
// every band of every image.
const std::array<OPrimitiveID, 15>& PoseJointIDs() {
    static const std::array<OPrimitiveID, 15> ids = [] {
        static const char* const LEGS[4] = {"r2", "r3", "r4", "r5"};
        std::vector<std::string> locators = {"PRM:/r1/c1-Joint2:j1", "PRM:/r1/c1/c2-Joint2:j2",
                                             "PRM:/r1/c1/c2/c3-Joint2:j3"};
        for (const char* leg : LEGS) {
            std::string base = std::string("PRM:/") + leg + "/c1";
            locators.push_back(base + "-Joint2:j1");
            locators.push_back(base + "/c2-Joint2:j2");
            locators.push_back(base + "/c2/c3-Joint2:j3");
        }
        const body::PrimitiveTable table = body::Ers210Primitives();
        std::array<OPrimitiveID, 15> found{};
        for (std::size_t i = 0; i < found.size(); ++i) {
            int index = body::FindPrimitive(table, locators[i].c_str());
            found[i] = index < 0 ? oprimitiveID_UNDEF
                                 : body::PrimitiveIDOfIndex(static_cast<std::size_t>(index));
        }
        return found;
    }();
    return ids;
}

// A joint's measured angle, radians; 0 for one the table lacks.
double Measured(OPrimitiveID id) {
    OJointValue v;
    if (id == oprimitiveID_UNDEF || body::ProcessJoints().Value(id, &v) != oSUCCESS) return 0.0;
    return v.value / 1e6;
}

::camera::JointAngles MeasuredJoints() {
    const std::array<OPrimitiveID, 15>& ids = PoseJointIDs();
    ::camera::JointAngles j;
    j.tilt = Measured(ids[0]);
    j.pan = Measured(ids[1]);
    j.roll = Measured(ids[2]);
    for (int leg = 0; leg < 4; ++leg) {
        for (int k = 0; k < 3; ++k) j.legs[leg][k] = Measured(ids[3 + 3 * leg + k]);
    }
    return j;
}

}  // namespace

::camera::JointAngles MeasuredJointAngles() { return MeasuredJoints(); }

bool ParseBallMove(const std::string& text, BallMove* move) {
    double t, x, y;
    char tail;
    if (std::sscanf(text.c_str(), "%lf,%lf,%lf%c", &t, &x, &y, &tail) != 3) return false;
    // Finite, within a day of virtual time and 100 m of the centre spot: NaN once reached the
    // renderer, and a time past the int64 of microseconds wrapped round.
    if (!(t >= 0.0 && t <= MAX_BALL_MOVE_S) || !(std::fabs(x) <= MAX_BALL_MOVE_MM) ||
        !(std::fabs(y) <= MAX_BALL_MOVE_MM)) {
        return false;
    }
    move->at = static_cast<aperios::Micros>(t * 1e6);
    move->x_mm = x;
    move->y_mm = y;
    return true;
}

EmbeddedField::EmbeddedField(::camera::WorldState scenario, std::vector<BallMove> moves)
    : m_scenario(std::move(scenario)), m_moves(std::move(moves)) {
    if (m_scenario.robots.empty()) m_scenario.robots.push_back(::camera::RobotState());
}

void EmbeddedField::SetWorld(const ::camera::WorldState& world) {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_scenario.has_ball = world.has_ball;
    m_scenario.ball = world.ball;
    m_scenario.robots.resize(1);
    m_scenario.robots.insert(m_scenario.robots.end(), world.robots.begin(), world.robots.end());
}

::camera::RobotState EmbeddedField::Self() const {
    ::camera::RobotState self;
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        self = m_scenario.robots[0];
    }
    // The body's pose is on the field already (it began at the start pose).
    body::BodyPose pose = body::ProcessBody().Pose();
    self.x = pose.x_mm;
    self.y = pose.y_mm;
    self.heading = pose.heading_rad;
    self.joints = MeasuredJoints();
    return self;
}

// The body model's camera (its stance's height, pitch and roll, the neck's
// measured joints), stored column by column there and row by row here.
::camera::CameraPose EmbeddedField::CameraNow() const {
    body::CameraPose c = body::CameraOf(body::ProcessBody().Pose());
    ::camera::CameraPose pose;
    for (int i = 0; i < 3; ++i) pose.position[i] = c.position[i];
    for (int r = 0; r < 3; ++r) {
        for (int k = 0; k < 3; ++k) pose.rotation[3 * r + k] = c.rotation[3 * k + r];
    }
    return pose;
}

void EmbeddedField::StateAt(aperios::Micros at, ::camera::WorldState& out) const {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        out = m_scenario;
    }
    out.robots[0] = Self();
    for (const BallMove& m : m_moves) {
        if (m.at > at) continue;
        out.has_ball = true;
        out.ball.position[0] = m.x_mm;
        out.ball.position[1] = m.y_mm;
    }
}

CameraImageSource::CameraImageSource(const CameraSourceOptions& options, PoseNow pose,
                                     WorldAt world)
    : m_options(options), m_pose_now(std::move(pose)), m_world_at(std::move(world)),
      m_scene(::camera::LoadScene(options.scene_path)),
      m_model(new ::camera::CmosModel(ProfileFor(options.profile))),
      m_exposed(::camera::SENSOR_WIDTH, ::camera::SENSOR_HEIGHT),
      m_sensor(::camera::SENSOR_WIDTH, ::camera::SENSOR_HEIGHT) {
    if (options.field) ::camera::SetField(m_scene, *options.field, options.scene_path);
}

CameraImageSource::~CameraImageSource() = default;

std::size_t CameraImageSource::VectorSize() const { return FbkImageVectorBytes(); }

void CameraImageSource::Capture(aperios::Micros now, longword frame, OFbkImageVectorData* vector) {
    if (!m_renderer) m_renderer = std::make_unique<::camera::Renderer>(m_scene);
    const ::camera::CameraPose pose = m_pose_now();
    const ::camera::CameraPose last = m_last_at < 0 ? pose : m_last_pose;
    const double period_ms = m_model->Profile().frame_period_ms;
    ::camera::FrameMotion motion;
    motion.frame_index = m_images;
    if (m_last_at >= 0 && now > m_last_at) {
        double yaw0, pitch0, yaw1, pitch1;
        AxisAngles(last, &yaw0, &pitch0);
        AxisAngles(pose, &yaw1, &pitch1);
        double dyaw = std::remainder(yaw1 - yaw0, 360.0);
        double dt_ms = static_cast<double>(now - m_last_at) / 1000.0;
        motion.pan_deg_per_ms = dyaw / dt_ms;
        motion.tilt_deg_per_ms = (pitch1 - pitch0) / dt_ms;
    }
    const aperios::Micros frame_start = now - static_cast<aperios::Micros>(period_ms * 1000.0);
    ::camera::RowRenderer render = [&](double t_ms, int row_begin, int row_end,
                                       ::camera::RgbImage& out) {
        double s = period_ms > 0.0 ? t_ms / period_ms : 1.0;
        s = s < 0.0 ? 0.0 : s > 1.0 ? 1.0 : s;
        m_world_at(frame_start + static_cast<aperios::Micros>(t_ms * 1000.0), m_world);
        m_renderer->RenderRows(Blend(last, pose, s), m_world, row_begin, row_end, out, 0);
    };
    m_model->Frame(render, ModelSettings(ProcessCameraSettings().Get()), motion, m_sensor,
                   m_buffers);
    FbkFrame info;
    info.primitive_id = FbkImageSensorID();
    info.frame_number = frame;
    info.field_counter = ++m_field_counter;
    WriteFbkImageVector(m_sensor, *ProcessCdt().Engine(), info, 0, vector);
    m_last_pose = pose;
    m_last_at = now;
    if (!m_options.dump_dir.empty() && m_options.dump_every > 0 &&
        m_images % static_cast<std::uint64_t>(m_options.dump_every) == 0) {
        Dump(frame, vector);
    }
    bool wanted = false;
    {
        std::lock_guard<std::mutex> lock(m_panel_mutex);
        wanted = m_panel_wanted;
    }
    if (wanted) {
        ::camera::RgbImage panel(3 * ::camera::SENSOR_WIDTH, ::camera::SENSOR_HEIGHT);
        DrawFig5(vector, panel);
        std::string png = ::camera::EncodePng(panel);
        std::lock_guard<std::mutex> lock(m_panel_mutex);
        m_panel_wanted = false;
        m_panel_png = std::move(png);
    }
    ++m_images;
}

void CameraImageSource::RequestPanel() {
    std::lock_guard<std::mutex> lock(m_panel_mutex);
    m_panel_wanted = true;
}

std::optional<std::string> CameraImageSource::TakePanel() {
    std::lock_guard<std::mutex> lock(m_panel_mutex);
    std::optional<std::string> png = std::move(m_panel_png);
    m_panel_png.reset();
    return png;
}

// Fig. 5 of the paper, and the layers: the plain render, the CMOS image (the
// 352 x 288 Y rebuilt from layer H's bands, with H's colour), the colour
// classes of layer C; layers H, M and L.
void CameraImageSource::Dump(longword frame, const OFbkImageVectorData* vector) {
    const int W = ::camera::SENSOR_WIDTH, H = ::camera::SENSOR_HEIGHT;
    ::camera::RgbImage panel(3 * W, 2 * H);
    DrawFig5(vector, panel);
    auto* v = const_cast<OFbkImageVectorData*>(vector);
    const OFbkImageLayer layers[3] = {ofbkimageLAYER_H, ofbkimageLAYER_M, ofbkimageLAYER_L};
    for (int i = 0; i < 3; ++i) {
        OFbkImageInfo* info = v->GetInfo(layers[i]);
        byte* data = v->GetData(layers[i]);
        OFbkImage y(info, data, ofbkimageBAND_Y), cr(info, data, ofbkimageBAND_Cr),
            cb(info, data, ofbkimageBAND_Cb);
        PutYCrCb(y, cr, cb, i * W, H, W / y.Width(), panel);
    }
    char path[512];
    std::snprintf(path, sizeof(path), "%s/frame_%06u.png", m_options.dump_dir.c_str(),
                  static_cast<unsigned>(frame));
    ::camera::WritePng(path, panel);
}

void CameraImageSource::DrawFig5(const OFbkImageVectorData* vector, ::camera::RgbImage& panel) {
    const int W = ::camera::SENSOR_WIDTH, H = ::camera::SENSOR_HEIGHT;
    ::camera::CameraPose pose = m_last_pose;
    ::camera::RgbImage plain(W, H);
    m_renderer->Render(pose, m_world, plain, 0);
    for (int y = 0; y < H; ++y) {
        std::copy(plain.Row(y), plain.Row(y) + 3 * W, panel.Row(y));
    }
    // The CMOS image at sensor resolution, straight from the model's output.
    for (int y = 0; y < H; ++y) {
        std::uint8_t* row = panel.Row(y) + 3 * W;
        for (int x = 0; x < W; ++x) {
            double Y = m_sensor.y.At(x, y), R = Y + 1.4025 * (m_sensor.cr.At(x, y) - 128.0);
            double B = Y + 1.7730 * (m_sensor.cb.At(x, y) - 128.0);
            double G = (Y - 0.299 * R - 0.114 * B) / 0.587;
            row[3 * x] = ::camera::ClampToByte(R);
            row[3 * x + 1] = ::camera::ClampToByte(G);
            row[3 * x + 2] = ::camera::ClampToByte(B);
        }
    }
    auto* v = const_cast<OFbkImageVectorData*>(vector);
    // Colour classes: each channel's pixels in the colour Tekkotsu shows the
    // class in (channel order: the program's own), the rest black.
    static const std::uint8_t CLASS_RGB[8][3] = {{235, 99, 163},  {235, 127, 52}, {188, 166, 13},
                                                 {120, 158, 208}, {108, 191, 73}, {255, 255, 255},
                                                 {200, 40, 40},   {40, 40, 200}};
    OFbkImage cdt(v->GetInfo(ofbkimageLAYER_C), v->GetData(ofbkimageLAYER_C), ofbkimageBAND_CDT);
    const int cs = W / cdt.Width();
    for (int y = 0; y < cdt.Height() - 1; ++y) {
        for (int x = 0; x < cdt.Width(); ++x) {
            byte bits = cdt.Pixel(x, y);
            const std::uint8_t* c = nullptr;
            for (int k = 0; k < 8 && c == nullptr; ++k) {
                if (bits & (1 << k)) c = CLASS_RGB[k];
            }
            for (int dy = 0; dy < cs; ++dy) {
                std::uint8_t* row = panel.Row(y * cs + dy) + 3 * (2 * W + x * cs);
                for (int dx = 0; dx < cs; ++dx) {
                    row[3 * dx] = c ? c[0] : 0;
                    row[3 * dx + 1] = c ? c[1] : 0;
                    row[3 * dx + 2] = c ? c[2] : 0;
                }
            }
        }
    }
}

}  // namespace image
}  // namespace openr
