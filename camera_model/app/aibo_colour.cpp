// aibo-colour: the camera's colours against a real robot's colour
// calibration. With --tmap it turns a Tekkotsu threshold map into the fact
// table we ship (the map itself stays out of the repository); otherwise it
// renders the colour check's views, prints per object how the fact table
// classes its interior layer-H pixels, and with --fit fits the scene's
// materials to the table and writes the scene file with them (-o).
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "camera/cmos.h"
#include "camera/colour_check.h"
#include "camera/scene.h"
#include "cli/command_line.h"

namespace {

const std::string DATA = std::string(AIBO_CAMERA_DATA_DIR) + "/../";

void PrintTable(const std::vector<camera::ObjectColour>& seen, const camera::ClassMap& map) {
    std::printf(
        "| view | object | pixels | Y/Cr/Cb mean | Y, Cr, Cb 5-95 %% | Cr, Cb sd | class "
        "| share | other classes |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    for (const camera::ObjectColour& o : seen) {
        std::string other;
        for (std::size_t c = 0; c < o.by_class.size(); ++c) {
            if (o.by_class[c] == 0 || map.names[c] == camera::FieldObjectClass(o.object)) continue;
            char part[64];
            std::snprintf(part, sizeof part, "%s%s %.0f %%", other.empty() ? "" : ", ",
                          map.names[c].empty() ? "?" : map.names[c].c_str(),
                          100.0 * o.by_class[c] / o.pixels);
            other += part;
        }
        std::printf(
            "| %s | %s | %d | %.0f/%.0f/%.0f | %.0f-%.0f, %.0f-%.0f, %.0f-%.0f | %.1f, %.1f "
            "| %s | %.0f %% | %s |\n",
            o.view.c_str(), camera::FieldObjectName(o.object), o.pixels, o.mean[0], o.mean[1],
            o.mean[2], o.p05[0], o.p95[0], o.p05[1], o.p95[1], o.p05[2], o.p95[2], o.sd[1], o.sd[2],
            camera::FieldObjectClass(o.object), 100.0 * o.Share(), other.c_str());
    }
}

// The scene file's text with each fitted material's line rewritten.
std::string RewriteMaterials(const std::string& text, const camera::FieldScene& scene) {
    std::istringstream in(text);
    std::ostringstream out;
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string kind, name;
        if (words >> kind >> name && kind == "material") {
            const int m = scene.FindMaterial(name);
            if (m >= 0) {
                const camera::Rgb c = scene.materials[m].colour;
                line = "material " + name + " " + std::to_string(c.r) + " " + std::to_string(c.g) +
                       " " + std::to_string(c.b);
            }
        }
        out << line << "\n";
    }
    return out.str();
}

}  // namespace

int main(int argc, char** argv) {
    std::string tmap_path, col_path, source;
    std::string facts_path = DATA + "camera/tekkotsu_210genrl.facts";
    std::string scene_path = DATA + "scenes/field_2004.scene";
    std::string profile_path = DATA + "camera/ers210_default.profile";
    std::string out_path;
    bool fit = false;
    camera::CameraSettings settings;
    cli::CommandLine command_line(
        "aibo-colour",
        "usage: aibo-colour --tmap FILE.tm --col FILE.col --source TEXT   (print a fact table)\n"
        "       aibo-colour [--facts F] [--scene S] [--profile P] [--fit -o OUT.scene]\n",
        2);
    auto into = [](std::string& out) {
        return [&out](const std::string& text) -> std::string {
            out = text;
            return "";
        };
    };
    command_line.Section("the fact table:");
    command_line.Value("--tmap", "FILE.tm", "a Tekkotsu threshold map (TMAP YUV8 16 64 64)",
                       into(tmap_path));
    command_line.Value("--col", "FILE.col", "its class names (Tekkotsu's default.col)",
                       into(col_path));
    command_line.Value("--source", "TEXT", "where the map came from, for the table's header",
                       into(source));
    command_line.Section("the check and the fit:");
    command_line.Value("--facts", "FILE",
                       "the fact table (default data/camera/tekkotsu_210genrl.facts)",
                       into(facts_path));
    command_line.Value("--scene", "FILE", "the scene (default data/scenes/field_2004.scene)",
                       into(scene_path));
    command_line.Value("--profile", "FILE", "the camera profile (default the shipped one)",
                       into(profile_path));
    command_line.Value("--white-balance", "indoor|fluorescent|outdoor", "default fluorescent",
                       [&](const std::string& t) -> std::string {
                           if (t == "indoor")
                               settings.white_balance = camera::WhiteBalance::INDOOR;
                           else if (t == "fluorescent")
                               settings.white_balance = camera::WhiteBalance::FLUORESCENT;
                           else if (t == "outdoor")
                               settings.white_balance = camera::WhiteBalance::OUTDOOR;
                           else
                               return "--white-balance needs indoor, fluorescent or outdoor";
                           return "";
                       });
    command_line.Value("--gain", "low|mid|high", "default mid",
                       [&](const std::string& t) -> std::string {
                           if (t == "low")
                               settings.gain = camera::Gain::LOW;
                           else if (t == "mid")
                               settings.gain = camera::Gain::MID;
                           else if (t == "high")
                               settings.gain = camera::Gain::HIGH;
                           else
                               return "--gain needs low, mid or high";
                           return "";
                       });
    command_line.Value("--shutter", "slow|mid|fast", "default mid",
                       [&](const std::string& t) -> std::string {
                           if (t == "slow")
                               settings.shutter = camera::Shutter::SLOW;
                           else if (t == "mid")
                               settings.shutter = camera::Shutter::MID;
                           else if (t == "fast")
                               settings.shutter = camera::Shutter::FAST;
                           else
                               return "--shutter needs slow, mid or fast";
                           return "";
                       });
    command_line.Flag("--fit", "fit the scene's materials to the fact table", [&] { fit = true; });
    command_line.Value("-o", "OUT.scene", "with --fit: the scene file to write", into(out_path));
    if (std::optional<int> status = command_line.Parse(argc, argv)) return *status;
    try {
        if (!tmap_path.empty()) {
            if (col_path.empty()) {
                std::fprintf(stderr, "aibo-colour: --tmap needs --col\n");
                return 2;
            }
            camera::ClassMap map = camera::ReadTekkotsuMap(tmap_path, col_path);
            map.source = source;
            std::fputs(
                "# A colour calibration of a real ERS-210 as a fact table: per class and\n"
                "# Y bin (Y >> 4), the runs of Cb cells (Cb >> 2) at each Cr cell\n"
                "# (Cr >> 2) the map gives that class (camera/colour_check.h). Written by\n"
                "# aibo-colour --tmap from the source named below; the map is not here.\n",
                stdout);
            std::fputs(camera::WriteClassFacts(
                           map, {"unsaturated", "green", "yellow", "orange", "pink", "blue"})
                           .c_str(),
                       stdout);
            return 0;
        }
        if (fit && out_path.empty()) {
            std::fprintf(stderr, "aibo-colour: --fit needs -o OUT.scene\n");
            return 2;
        }
        const camera::ClassMap map = camera::LoadClassFacts(facts_path);
        const camera::CmosProfile profile = camera::LoadProfile(profile_path);
        camera::FieldScene scene = camera::LoadScene(scene_path);
        const std::vector<camera::ColourView> views = camera::ColourCheckViews();
        if (fit) {
            const std::vector<camera::MaterialFit> fits =
                camera::FitMaterials(scene, profile, settings, map, views);
            for (const camera::MaterialFit& f : fits) {
                std::printf("%-12s %3d %3d %3d -> %3d %3d %3d  worst share %.0f %%%s%s\n",
                            f.material.c_str(), f.before.r, f.before.g, f.before.b, f.after.r,
                            f.after.g, f.after.b, 100.0 * f.share, f.note.empty() ? "" : ": ",
                            f.note.c_str());
            }
            // Read before writing: OUT may be the scene file itself.
            const std::string text = RewriteMaterials(camera::ReadTextFile(scene_path), scene);
            std::ofstream out(out_path);
            out << text;
            if (!out) {
                std::fprintf(stderr, "aibo-colour: cannot write %s\n", out_path.c_str());
                return 1;
            }
        }
        PrintTable(camera::MeasureObjectColours(scene, profile, settings, map, views), map);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "aibo-colour: %s\n", e.what());
        return 1;
    }
    return 0;
}
