// aibo-camera: renders one image of a scenario on a field, as the ERS-210's
// camera sees it from a given pose (the render through a CMOS profile, the
// head still), and writes it as a PNG; --plain writes the render alone,
// --panel the paper's Fig. 5 panel (render | CMOS image | colour classes of
// layer C under a colour table).
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "camera/cdt.h"
#include "cli/command_line.h"
#include "camera/cdt_file.h"
#include "camera/cmos.h"
#include "camera/multires.h"
#include "camera/panel.h"
#include "camera/png.h"
#include "camera/pose.h"
#include "camera/renderer.h"
#include "camera/robot.h"
#include "camera/scene.h"

namespace {

constexpr double DEG = 3.14159265358979323846 / 180.0;

bool ParseNumbers(const std::string& text, std::size_t count, std::vector<double>& out) {
    std::istringstream in(text);
    std::string part;
    out.clear();
    while (std::getline(in, part, ',')) {
        char* end = nullptr;
        const double v = std::strtod(part.c_str(), &end);
        if (part.empty() || *end != '\0') return false;
        out.push_back(v);
    }
    return out.size() == count;
}

}  // namespace

int main(int argc, char** argv) {
    std::string scene_path, scenario_path, out_path, camera_text;
    std::string profile_name = "full";
    std::string cdt_path = std::string(AIBO_CAMERA_DATA_DIR) + "/field_colours.cdt";
    bool plain = false, panel = false;
    int robot_view = -1;
    cli::CommandLine command_line(
        "aibo-camera",
        "usage: aibo-camera --scene FILE.scene [--scenario FILE.scenario] VIEW -o OUT.png\n"
        "VIEW is --camera or --robot.\n",
        2);
    auto into = [](std::string& out) {
        return [&out](const std::string& text) -> std::string {
            out = text;
            return "";
        };
    };
    command_line.Section("input and output:");
    command_line.Value("--scene", "FILE.scene", "the field", into(scene_path));
    command_line.Value("--scenario", "FILE.scenario", "the ball and the robots (default: none)",
                       into(scenario_path));
    command_line.Value("-o", "OUT.png", "the PNG to write", into(out_path));
    command_line.Section("VIEW is one of");
    command_line.Value("--camera", "X,Y,Z,YAW,PITCH,ROLL",
                       "a free camera (mm, degrees; yaw from field +x,\n"
                       "positive pitch looks up)",
                       into(camera_text));
    command_line.Value("--pose", "X,Y,Z,YAW,PITCH,ROLL", "the same as --camera",
                       into(camera_text));
    command_line.Value("--robot", "N",
                       "the head camera of the scenario's robot N (from 0),\n"
                       "its own head not drawn",
                       [&](const std::string& text) -> std::string {
                           robot_view = std::atoi(text.c_str());
                           return "";
                       });
    command_line.Section("options:");
    command_line.Value("--profile", "ideal|paper|full|FILE",
                       "the CMOS model the image goes through (default full)",
                       into(profile_name));
    command_line.Flag("--plain", "write the render alone, without the CMOS model",
                      [&] { plain = true; });
    command_line.Flag("--panel",
                      "write Fig. 5's panel: render | CMOS image | colour\n"
                      "classes of layer C (3 x 352 by 288)",
                      [&] { panel = true; });
    command_line.Value("--cdt", "FILE",
                       "the panel's colour table (default\n"
                       "data/camera/field_colours.cdt)",
                       into(cdt_path));
    if (std::optional<int> status = command_line.Parse(argc, argv)) return *status;
    if (plain && panel) {
        std::fprintf(stderr, "aibo-camera: --plain and --panel exclude each other\n");
        return 2;
    }
    if (scene_path.empty() || out_path.empty() || (camera_text.empty() == (robot_view < 0))) {
        std::fputs(command_line.Help().c_str(), stderr);
        return 2;
    }
    try {
        const camera::FieldScene scene = camera::LoadScene(scene_path);
        camera::WorldState state;
        if (!scenario_path.empty()) state = camera::LoadScenario(scenario_path);
        camera::CameraPose pose;
        if (robot_view >= 0) {
            if (robot_view >= static_cast<int>(state.robots.size())) {
                std::fprintf(stderr, "aibo-camera: the scenario has no robot %d\n", robot_view);
                return 2;
            }
            pose = camera::RobotCameraPose(state.robots[robot_view]);
        } else {
            std::vector<double> v;
            if (!ParseNumbers(camera_text, 6, v)) {
                std::fprintf(stderr, "aibo-camera: --camera takes X,Y,Z,YAW,PITCH,ROLL\n");
                return 2;
            }
            pose = camera::MakeCameraPose(v[0], v[1], v[2], v[3] * DEG, v[4] * DEG, v[5] * DEG);
        }
        // The profile and the table first: a bad file is reported before
        // any rendering.
        const camera::CmosProfile profile =
            profile_name == "ideal" || profile_name == "paper" || profile_name == "full"
                ? camera::Preset(profile_name)
                : camera::LoadProfile(profile_name);
        camera::CdtColours colours;
        if (panel) colours = camera::LoadCdtTable(cdt_path);
        camera::Renderer renderer(scene);
        camera::RgbImage render;
        renderer.Render(pose, state, render, robot_view);
        camera::RgbImage image = render;
        if (!plain) {
            // One frame of a still head: line exposure is one band, the
            // render above.
            const camera::CmosModel model(profile);
            camera::CmosBuffers buffers;
            camera::YCrCbImage sensor;
            model.Process(render, camera::CameraSettings{}, camera::FrameMotion{}, sensor, buffers);
            image = camera::YCrCbToRgb(sensor);
            if (panel) {
                std::vector<std::uint8_t> h(
                    camera::MultiresLayerBytes(camera::LAYER_H_WIDTH, camera::LAYER_H_HEIGHT));
                std::vector<std::uint8_t> m(
                    camera::MultiresLayerBytes(camera::LAYER_M_WIDTH, camera::LAYER_M_HEIGHT));
                std::vector<std::uint8_t> l(
                    camera::MultiresLayerBytes(camera::LAYER_L_WIDTH, camera::LAYER_L_HEIGHT));
                std::vector<std::uint8_t> c(static_cast<std::size_t>(camera::LAYER_M_WIDTH) *
                                            camera::LAYER_M_HEIGHT);
                std::uint32_t counts[camera::CDT_CHANNELS];
                camera::MultiresFilter(sensor, h.data(), m.data(), l.data());
                camera::CdtEngine(colours.table)
                    .Detect(m.data(), camera::LAYER_M_WIDTH, camera::LAYER_M_HEIGHT,
                            camera::MULTIRES_BANDS, c.data(), counts);
                image = camera::Fig5Panel(render, sensor, c.data(), colours);
                for (int k = 0; k < camera::CDT_CHANNELS; ++k) {
                    if (colours.name[k].empty()) continue;
                    std::printf("channel %d %s: %u pixels of layer C\n", k, colours.name[k].c_str(),
                                counts[k]);
                }
            }
        }
        camera::WritePng(out_path, image);
        std::printf("%s: %d x %d (%s), %d objects drawn, %d culled (%s)\n", out_path.c_str(),
                    image.width, image.height,
                    plain   ? "render"
                    : panel ? "panel"
                            : profile.name.c_str(),
                    renderer.LastStats().objects_drawn, renderer.LastStats().objects_culled,
                    renderer.DriverName());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "aibo-camera: %s\n", e.what());
        return 1;
    }
    return 0;
}
