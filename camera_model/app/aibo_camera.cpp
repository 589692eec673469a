// aibo-camera: renders one image of a scenario on a field, as the ERS-210's
// camera sees it from a given pose, and writes it as a PNG.
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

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
    "                                 its own head not drawn\n";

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
        camera::Renderer renderer(scene);
        camera::RgbImage image;
        renderer.Render(pose, state, image, robot_view);
        camera::WritePng(out_path, image);
        std::printf("%s: %d x %d, %d objects drawn, %d culled (%s)\n", out_path.c_str(),
                    image.width, image.height, renderer.LastStats().objects_drawn,
                    renderer.LastStats().objects_culled, renderer.DriverName());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "aibo-camera: %s\n", e.what());
        return 1;
    }
    return 0;
}
