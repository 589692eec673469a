// aibo-camera: renders one image of a scenario on a field, as the ERS-210's
// camera sees it from a given pose (the render through a CMOS profile, the
// head still), and writes it as a PNG; --plain writes the render alone,
// --panel the paper's Fig. 5 panel (render | CMOS image | colour classes of
// layer C under a colour table).
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "camera/cdt.h"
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

const char* const USAGE =
    "usage: aibo-camera --scene FILE.scene [--scenario FILE.scenario] VIEW -o OUT.png\n"
    "VIEW is one of\n"
    "  --camera X,Y,Z,YAW,PITCH,ROLL  a free camera (mm, degrees; yaw from field +x,\n"
    "                                 positive pitch looks up); --pose is the same\n"
    "  --robot N                      the head camera of the scenario's robot N (from 0),\n"
    "                                 its own head not drawn\n"
    "options:\n"
    "  --profile ideal|paper|full|FILE  the CMOS model the image goes through (default full)\n"
    "  --plain                        write the render alone, without the CMOS model\n"
    "  --panel                        write Fig. 5's panel: render | CMOS image | colour\n"
    "                                 classes of layer C (3 x 352 by 288)\n"
    "  --cdt FILE                     the panel's colour table (default\n"
    "                                 data/camera/field_colours.cdt)\n";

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
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "aibo-camera: %s needs a value\n%s", arg.c_str(), USAGE);
                std::exit(2);
            }
            return argv[++i];
        };
        if (arg == "--scene") {
            scene_path = value();
        } else if (arg == "--scenario") {
            scenario_path = value();
        } else if (arg == "--camera" || arg == "--pose") {
            camera_text = value();
        } else if (arg == "--robot") {
            robot_view = std::atoi(value().c_str());
        } else if (arg == "--profile") {
            profile_name = value();
        } else if (arg == "--plain") {
            plain = true;
        } else if (arg == "--panel") {
            panel = true;
        } else if (arg == "--cdt") {
            cdt_path = value();
        } else if (arg == "-o") {
            out_path = value();
        } else if (arg == "-h" || arg == "--help") {
            std::fputs(USAGE, stdout);
            return 0;
        } else {
            std::fprintf(stderr, "aibo-camera: unknown argument '%s'\n%s", arg.c_str(), USAGE);
            return 2;
        }
    }
    if (plain && panel) {
        std::fprintf(stderr, "aibo-camera: --plain and --panel exclude each other\n");
        return 2;
    }
    if (scene_path.empty() || out_path.empty() || (camera_text.empty() == (robot_view < 0))) {
        std::fputs(USAGE, stderr);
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
