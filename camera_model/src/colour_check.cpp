// Class maps, the colour check's views and the measurement of objects'
// interior pixels; the material fit the calibration tool runs.
#include "camera/colour_check.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>

#include "camera/colour.h"
#include "camera/multires.h"
#include "camera/pose.h"
#include "camera/renderer.h"

namespace camera {

namespace {

constexpr double PI = 3.14159265358979323846;
constexpr double DEG = PI / 180.0;
constexpr int LAYER_W = SENSOR_WIDTH / 2, LAYER_H = SENSOR_HEIGHT / 2;
// An interior pixel's neighbourhood in layer H: 2 pixels each way, 4 sensor
// pixels, two sigmas of the lens blur; an object too small to keep
// SMALL_OBJECT pixels so (the ball 1920 mm away is 7 pixels across) takes
// 1 pixel each way.
constexpr int INTERIOR_RADIUS = 2;
constexpr int SMALL_OBJECT = 20;
constexpr std::uint8_t NO_LABEL = 255;

std::string ReadBinary(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ParseError(path + ": cannot read");
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

int ClassMap::FindClass(const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (names[i] == name) return static_cast<int>(i);
    }
    return -1;
}

ClassMap ReadTekkotsuMap(const std::string& tm_path, const std::string& col_path) {
    const std::string data = ReadBinary(tm_path);
    const std::string header = "TMAP\nYUV8\n16 64 64\n";
    if (data.compare(0, header.size(), header) != 0) {
        throw ParseError(tm_path + ": not a TMAP YUV8 16 64 64 threshold map");
    }
    if (data.size() < header.size() + CLASS_CELLS) {
        throw ParseError(tm_path + ": " + std::to_string(data.size() - header.size()) +
                         " class bytes, 65536 expected");
    }
    ClassMap map;
    // YUV8 stores V (Cr) before U (Cb): the file is already [Y][Cr][Cb].
    std::copy_n(data.begin() + static_cast<std::ptrdiff_t>(header.size()), CLASS_CELLS,
                map.cells.begin());
    std::istringstream col(ReadBinary(col_path));
    std::string line;
    int number = 0;
    while (std::getline(col, line)) {
        ++number;
        if (line.empty() || line[0] == '#') continue;
        int index = -1;
        const std::size_t q0 = line.find('"'), q1 = line.find('"', q0 + 1);
        if (std::sscanf(line.c_str(), "%d", &index) != 1 || index < 0 || index > 254 ||
            q0 == std::string::npos || q1 == std::string::npos) {
            throw ParseError(col_path + ":" + std::to_string(number) +
                             ": expected N (R G B) \"name\"");
        }
        if (map.names.size() <= static_cast<std::size_t>(index)) map.names.resize(index + 1);
        map.names[index] = line.substr(q0 + 1, q1 - q0 - 1);
    }
    return map;
}

std::string WriteClassFacts(const ClassMap& map, const std::vector<std::string>& keep) {
    std::ostringstream out;
    if (!map.source.empty()) out << "source " << map.source << "\n";
    for (std::size_t c = 1; c < map.names.size(); ++c) {
        if (map.names[c].empty()) continue;  // a gap in the .col file's numbering
        if (!keep.empty() && std::find(keep.begin(), keep.end(), map.names[c]) == keep.end()) {
            continue;
        }
        out << "class " << c << " " << map.names[c] << "\n";
        for (int y = 0; y < CLASS_Y_BINS; ++y) {
            for (int cr = 0; cr < CLASS_C_BINS; ++cr) {
                for (int cb = 0; cb < CLASS_C_BINS; ++cb) {
                    if (map.cells[ClassMap::Cell(y << 4, cr << 2, cb << 2)] != c) continue;
                    int last = cb;
                    while (last + 1 < CLASS_C_BINS &&
                           map.cells[ClassMap::Cell(y << 4, cr << 2, (last + 1) << 2)] == c) {
                        ++last;
                    }
                    out << "cells " << c << " " << y << " " << cr << " " << cb << " " << last
                        << "\n";
                    cb = last;
                }
            }
        }
    }
    return out.str();
}

ClassMap ParseClassFacts(const std::string& text, const std::string& file) {
    ClassMap map;
    std::istringstream in(text);
    std::string line;
    int number = 0;
    auto fail = [&](const std::string& what) {
        throw ParseError(file + ":" + std::to_string(number) + ": " + what);
    };
    while (std::getline(in, line)) {
        ++number;
        std::istringstream words(line);
        std::string kind;
        if (!(words >> kind) || kind[0] == '#') continue;
        if (kind == "source") {
            std::getline(words >> std::ws, map.source);
        } else if (kind == "class") {
            int index = -1;
            std::string name;
            if (!(words >> index >> name) || index < 1 || index > 254) {
                fail("expected class INDEX NAME");
            }
            if (map.names.size() <= static_cast<std::size_t>(index)) map.names.resize(index + 1);
            map.names[index] = name;
        } else if (kind == "cells") {
            int c, y, cr, first, last;
            if (!(words >> c >> y >> cr >> first >> last)) {
                fail("expected cells CLASS Y_BIN CR_BIN CB_FIRST CB_LAST");
            }
            if (c < 1 || static_cast<std::size_t>(c) >= map.names.size() || map.names[c].empty()) {
                fail("class " + std::to_string(c) + " not declared");
            }
            if (y < 0 || y >= CLASS_Y_BINS || cr < 0 || cr >= CLASS_C_BINS || first < 0 ||
                last < first || last >= CLASS_C_BINS) {
                fail("cell out of the 16 x 64 x 64 map");
            }
            for (int cb = first; cb <= last; ++cb) {
                map.cells[ClassMap::Cell(y << 4, cr << 2, cb << 2)] = static_cast<std::uint8_t>(c);
            }
        } else {
            fail("unknown record '" + kind + "'");
        }
    }
    if (map.names.empty()) map.names.resize(1);
    map.names[0] = "unclassified";
    return map;
}

ClassMap LoadClassFacts(const std::string& path) {
    return ParseClassFacts(ReadTextFile(path), path);
}

const char* FieldObjectName(FieldObject object) {
    static const char* const NAMES[FIELD_OBJECT_COUNT] = {
        "carpet",        "white",       "ball",          "yellow goal",
        "sky-blue goal", "beacon pink", "beacon yellow", "beacon sky blue",
        "red robot",     "blue robot"};
    return NAMES[static_cast<int>(object)];
}

const char* FieldObjectMaterial(FieldObject object) {
    static const char* const MATERIALS[FIELD_OBJECT_COUNT] = {
        "carpet", "white",  BALL_ORANGE, "yellow",  "skyblue",
        "pink",   "yellow", "skyblue",   ROBOT_RED, ROBOT_BLUE};
    return MATERIALS[static_cast<int>(object)];
}

const char* FieldObjectClass(FieldObject object) {
    static const char* const CLASSES[FIELD_OBJECT_COUNT] = {
        "green", "unsaturated", "orange", "yellow", "blue",
        "pink",  "yellow",      "blue",   "pink",   "blue"};
    return CLASSES[static_cast<int>(object)];
}

std::vector<ColourView> ColourCheckViews() {
    auto robot = [](Team team, double x, double y, double heading) {
        RobotState r;
        r.team = team;
        r.x = x;
        r.y = y;
        r.heading = heading;
        return r;
    };
    auto ball = [](double x, double y) {
        WorldState s;
        s.has_ball = true;
        s.ball.colour = BallColour::ORANGE;
        s.ball.position[0] = x;
        s.ball.position[1] = y;
        s.ball.position[2] = 42;
        return s;
    };
    std::vector<ColourView> views;
    // The head at 150 mm, as the standing ERS-210 holds it.
    WorldState near = ball(290, 0);
    near.robots = {robot(Team::BLUE, 750, 260, PI), robot(Team::RED, 750, -260, PI)};
    views.push_back({"ball 290 mm, two robots", MakeCameraPose(0, 0, 150, 0, -20 * DEG, 0), near});
    views.push_back(
        {"ball 1920 mm, yellow goal", MakeCameraPose(0, 0, 150, 0, -3 * DEG, 0), ball(1920, 0)});
    views.push_back(
        {"yellow beacon", MakeCameraPose(1350, 900, 150, 90 * DEG, 10 * DEG, 0), WorldState()});
    views.push_back(
        {"sky-blue goal", MakeCameraPose(-1000, 0, 150, PI, -3 * DEG, 0), WorldState()});
    views.push_back({"sky-blue beacon", MakeCameraPose(-1350, -900, 150, -90 * DEG, 10 * DEG, 0),
                     WorldState()});
    return views;
}

namespace {

// The label scene: every object drawn flat (ambient 1) in a colour whose red
// channel names it, so a render says which object each pixel shows.
FieldScene LabelScene(const FieldScene& scene) {
    FieldScene labels = scene;
    labels.ambient = 1.0;
    labels.background = {NO_LABEL, 0, 0};
    labels.materials.clear();
    for (int k = 0; k < FIELD_OBJECT_COUNT; ++k) {
        labels.materials.push_back(
            {"label" + std::to_string(k), {static_cast<std::uint8_t>(k), 0, 0}});
    }
    labels.materials.push_back({"other", {NO_LABEL, 0, 0}});
    const int other = FIELD_OBJECT_COUNT;
    auto label = [](FieldObject o) { return static_cast<int>(o); };
    labels.materials[label(FieldObject::BALL)].name = BALL_ORANGE;
    labels.materials.push_back(
        {BALL_PINK, {static_cast<std::uint8_t>(label(FieldObject::BALL)), 0, 0}});
    labels.materials[label(FieldObject::RED_ROBOT)].name = ROBOT_RED;
    labels.materials[label(FieldObject::BLUE_ROBOT)].name = ROBOT_BLUE;
    auto name_of = [&](int material) { return scene.materials[material].name; };
    for (Box& b : labels.boxes) {
        const std::string n = name_of(b.material);
        b.material = n == "carpet"    ? label(FieldObject::CARPET)
                     : n == "white"   ? label(FieldObject::WHITE)
                     : n == "yellow"  ? label(FieldObject::YELLOW_GOAL)
                     : n == "skyblue" ? label(FieldObject::SKYBLUE_GOAL)
                                      : other;
    }
    for (Cylinder& c : labels.cylinders) {
        const std::string n = name_of(c.material);
        const bool band = c.z0 > 0.0;  // goal posts stand on the carpet, bands on a post
        c.material =
            n == "white"     ? label(FieldObject::WHITE)
            : n == "pink"    ? label(FieldObject::BEACON_PINK)
            : n == "yellow"  ? label(band ? FieldObject::BEACON_YELLOW : FieldObject::YELLOW_GOAL)
            : n == "skyblue" ? label(band ? FieldObject::BEACON_SKYBLUE : FieldObject::SKYBLUE_GOAL)
                             : other;
    }
    for (Ring& r : labels.rings) {
        r.material = name_of(r.material) == "white" ? label(FieldObject::WHITE) : other;
    }
    return labels;
}

// The label profile: only the lens distortion, nearest pixel, so labels stay labels.
CmosProfile LabelProfile(const CmosProfile& profile) {
    CmosProfile p = profile;
    p.distortion_bilinear = false;
    p.vignetting = p.blur = p.noise = p.fixed_pattern = p.chroma_noise = false;
    p.motion_blur = p.exposure = false;
    p.line_exposure = false;
    return p;
}

double Percentile(std::vector<std::uint8_t> v, double q) {
    if (v.empty()) return 0.0;
    const std::size_t k = static_cast<std::size_t>(q * (v.size() - 1) + 0.5);
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return v[k];
}

}  // namespace

std::vector<ObjectColour> MeasureObjectColours(const FieldScene& scene, const CmosProfile& profile,
                                               const CameraSettings& settings, const ClassMap& map,
                                               const std::vector<ColourView>& views,
                                               std::uint64_t frame_index, int min_pixels) {
    const FieldScene labels_scene = LabelScene(scene);
    Renderer renderer(scene), labeller(labels_scene);
    const CmosModel model(profile), label_model(LabelProfile(profile));
    CmosBuffers buffers;
    std::vector<ObjectColour> result;
    std::vector<std::uint8_t> layer_h(MultiresLayerBytes(LAYER_W, LAYER_H)),
        layer_m(MultiresLayerBytes(LAYER_W / 2, LAYER_H / 2)),
        layer_l(MultiresLayerBytes(LAYER_W / 4, LAYER_H / 4));
    for (const ColourView& view : views) {
        RgbImage rgb, label_rgb, label_sensor;
        renderer.Render(view.pose, view.state, rgb);
        labeller.Render(view.pose, view.state, label_rgb);
        label_model.Distort(label_rgb, label_sensor);
        FrameMotion motion;
        motion.frame_index = frame_index;
        YCrCbImage sensor;
        model.Process(rgb, settings, motion, sensor, buffers);
        MultiresFilter(sensor, layer_h.data(), layer_m.data(), layer_l.data());
        // A layer-H pixel's label: its four sensor pixels' when they agree.
        std::vector<std::uint8_t> label(static_cast<std::size_t>(LAYER_W) * LAYER_H, NO_LABEL);
        for (int y = 0; y < LAYER_H; ++y) {
            for (int x = 0; x < LAYER_W; ++x) {
                const std::uint8_t a = label_sensor.Row(2 * y)[6 * x],
                                   b = label_sensor.Row(2 * y)[6 * x + 3],
                                   c = label_sensor.Row(2 * y + 1)[6 * x],
                                   d = label_sensor.Row(2 * y + 1)[6 * x + 3];
                if (a == b && a == c && a == d)
                    label[static_cast<std::size_t>(y) * LAYER_W + x] = a;
            }
        }
        std::vector<ObjectColour> objects(FIELD_OBJECT_COUNT), small(FIELD_OBJECT_COUNT);
        for (int r = INTERIOR_RADIUS; r >= 1; --r) {
            std::vector<ObjectColour>& into = r == INTERIOR_RADIUS ? objects : small;
            for (int y = r; y < LAYER_H - r; ++y) {
                for (int x = r; x < LAYER_W - r; ++x) {
                    const std::uint8_t l = label[static_cast<std::size_t>(y) * LAYER_W + x];
                    if (l >= FIELD_OBJECT_COUNT) continue;
                    bool interior = true;
                    for (int dy = -r; dy <= r && interior; ++dy) {
                        for (int dx = -r; dx <= r; ++dx) {
                            if (label[static_cast<std::size_t>(y + dy) * LAYER_W + x + dx] != l) {
                                interior = false;
                                break;
                            }
                        }
                    }
                    if (!interior) continue;
                    const std::uint8_t* row =
                        layer_h.data() + static_cast<std::size_t>(y) * LAYER_W * MULTIRES_BANDS;
                    ObjectColour& o = into[l];
                    o.samples.push_back(row[MULTIRES_Y * LAYER_W + x]);
                    o.samples.push_back(row[MULTIRES_CR * LAYER_W + x]);
                    o.samples.push_back(row[MULTIRES_CB * LAYER_W + x]);
                }
            }
        }
        for (int k = 0; k < FIELD_OBJECT_COUNT; ++k) {
            if (objects[k].samples.size() < 3 * SMALL_OBJECT) objects[k] = std::move(small[k]);
            ObjectColour& o = objects[k];
            o.pixels = static_cast<int>(o.samples.size() / 3);
            if (o.pixels < min_pixels) continue;
            o.view = view.name;
            o.object = static_cast<FieldObject>(k);
            const int want = map.FindClass(FieldObjectClass(o.object));
            o.by_class.assign(std::max<std::size_t>(map.names.size(), 1), 0);
            double sum[3] = {0, 0, 0}, sum2[3] = {0, 0, 0};
            std::vector<std::uint8_t> channel[3];
            for (int i = 0; i < o.pixels; ++i) {
                const std::uint8_t* p = &o.samples[static_cast<std::size_t>(i) * 3];
                const int c = map.Classify(p[0], p[1], p[2]);
                if (static_cast<std::size_t>(c) < o.by_class.size()) ++o.by_class[c];
                o.in_class += c == want;
                for (int ch = 0; ch < 3; ++ch) {
                    sum[ch] += p[ch];
                    sum2[ch] += static_cast<double>(p[ch]) * p[ch];
                    channel[ch].push_back(p[ch]);
                }
            }
            for (int ch = 0; ch < 3; ++ch) {
                o.mean[ch] = sum[ch] / o.pixels;
                o.sd[ch] = std::sqrt(std::max(0.0, sum2[ch] / o.pixels - o.mean[ch] * o.mean[ch]));
                o.p05[ch] = Percentile(channel[ch], 0.05);
                o.p95[ch] = Percentile(channel[ch], 0.95);
            }
            result.push_back(std::move(o));
        }
    }
    return result;
}

namespace {

// A material's colour as Y and signed chroma (BT.601, unclamped).
std::array<double, 3> ToYcc(const Rgb& c) {
    const double y = LumaOf(c.r, c.g, c.b);
    return {y, 0.713 * (c.r - y), 0.564 * (c.b - y)};
}

bool FromYcc(const std::array<double, 3>& v, Rgb& out) {
    const double r = v[0] + v[1] / 0.713, b = v[0] + v[2] / 0.564;
    const double g = (v[0] - 0.299 * r - 0.114 * b) / 0.587;
    for (double c : {r, g, b}) {
        if (c < 0.0 || c > 255.0) return false;
    }
    out = {static_cast<std::uint8_t>(std::lround(r)), static_cast<std::uint8_t>(std::lround(g)),
           static_cast<std::uint8_t>(std::lround(b))};
    return true;
}

}  // namespace

std::vector<MaterialFit> FitMaterials(FieldScene& scene, const CmosProfile& profile,
                                      const CameraSettings& settings, const ClassMap& map,
                                      const std::vector<ColourView>& views, int rounds) {
    std::vector<std::string> names;
    for (int k = 0; k < FIELD_OBJECT_COUNT; ++k) {
        const std::string m = FieldObjectMaterial(static_cast<FieldObject>(k));
        if (std::find(names.begin(), names.end(), m) == names.end()) names.push_back(m);
    }
    std::vector<MaterialFit> fits;
    for (const std::string& n : names) {
        const int m = scene.FindMaterial(n);
        if (m < 0) continue;
        fits.push_back({n, scene.materials[m].colour, scene.materials[m].colour, 0.0, ""});
    }
    // Candidates on a grid of Y, Cr, Cb steps; a candidate's score is the
    // smallest share over the material's objects, plus the mean of the
    // scores two and four steps away along each axis, so that the fit keeps a
    // margin (8 and 16 levels) to the class's edge where the map allows one.
    constexpr int STEP = 4, N = 256 / STEP, MARGIN = 2;
    for (int round = 0; round < rounds; ++round) {
        const std::vector<ObjectColour> seen =
            MeasureObjectColours(scene, profile, settings, map, views);
        for (MaterialFit& fit : fits) {
            const int m = scene.FindMaterial(fit.material);
            const Rgb current = scene.materials[m].colour;
            const std::array<double, 3> now = ToYcc(current);
            struct Object {
                int want;
                double scale;
                std::vector<std::uint8_t> pixels;
            };
            std::vector<Object> objects;
            for (const ObjectColour& o : seen) {
                if (FieldObjectMaterial(o.object) != fit.material) continue;
                Object ob;
                ob.want = map.FindClass(FieldObjectClass(o.object));
                ob.scale = now[0] > 1.0 ? o.mean[0] / now[0] : 1.0;
                // At most 96 pixels per object, evenly taken.
                const int take = std::min(o.pixels, 96);
                for (int i = 0; i < take; ++i) {
                    const std::size_t at = static_cast<std::size_t>(i) * o.pixels / take * 3;
                    ob.pixels.insert(ob.pixels.end(),
                                     o.samples.begin() + static_cast<std::ptrdiff_t>(at),
                                     o.samples.begin() + static_cast<std::ptrdiff_t>(at + 3));
                }
                objects.push_back(std::move(ob));
            }
            if (objects.empty()) {
                fit.note = "not seen in the views";
                continue;
            }
            std::vector<float> score(static_cast<std::size_t>(N) * N * N, -1.0f);
            for (int iy = 0; iy < N; ++iy) {
                for (int icr = 0; icr < N; ++icr) {
                    for (int icb = 0; icb < N; ++icb) {
                        const std::array<double, 3> c = {iy * STEP + 2.0, icr * STEP + 2.0 - 128.0,
                                                         icb * STEP + 2.0 - 128.0};
                        Rgb rgb;
                        if (!FromYcc(c, rgb)) continue;
                        double worst = 1.0;
                        for (const Object& ob : objects) {
                            const double d[3] = {ob.scale * (c[0] - now[0]),
                                                 ob.scale * (c[1] - now[1]),
                                                 ob.scale * (c[2] - now[2])};
                            int in = 0;
                            const int count = static_cast<int>(ob.pixels.size() / 3);
                            for (int i = 0; i < count; ++i) {
                                const std::uint8_t* p = &ob.pixels[static_cast<std::size_t>(i) * 3];
                                int v[3];
                                for (int ch = 0; ch < 3; ++ch) {
                                    v[ch] = std::clamp(static_cast<int>(std::lround(p[ch] + d[ch])),
                                                       0, 255);
                                }
                                in += map.Classify(v[0], v[1], v[2]) == ob.want;
                            }
                            worst = std::min(worst, static_cast<double>(in) / count);
                        }
                        score[(static_cast<std::size_t>(iy) * N + icr) * N + icb] =
                            static_cast<float>(worst);
                    }
                }
            }
            auto at = [&](int iy, int icr, int icb) -> double {
                if (iy < 0 || icr < 0 || icb < 0 || iy >= N || icr >= N || icb >= N) return 0.0;
                return std::max(0.0f, score[(static_cast<std::size_t>(iy) * N + icr) * N + icb]);
            };
            double best = -1.0;
            std::array<double, 3> chosen = now;
            for (int iy = 0; iy < N; ++iy) {
                for (int icr = 0; icr < N; ++icr) {
                    for (int icb = 0; icb < N; ++icb) {
                        const double s = at(iy, icr, icb);
                        if (s <= 0.0 ||
                            score[(static_cast<std::size_t>(iy) * N + icr) * N + icb] < 0) {
                            continue;
                        }
                        double around = 0.0;
                        for (int k = MARGIN; k <= 2 * MARGIN; k += MARGIN) {
                            around += at(iy - k, icr, icb) + at(iy + k, icr, icb) +
                                      at(iy, icr - k, icb) + at(iy, icr + k, icb) +
                                      at(iy, icr, icb - k) + at(iy, icr, icb + k);
                        }
                        around /= 12.0;
                        const std::array<double, 3> c = {iy * STEP + 2.0, icr * STEP + 2.0 - 128.0,
                                                         icb * STEP + 2.0 - 128.0};
                        // Ties go to the colour nearest the current one.
                        const double dist = std::hypot(c[0] - now[0], c[1] - now[1], c[2] - now[2]);
                        const double total = s + around - 1e-5 * dist;
                        if (total > best) {
                            best = total;
                            chosen = c;
                        }
                    }
                }
            }
            Rgb rgb = current;
            if (best > 0.0 && FromYcc(chosen, rgb)) scene.materials[m].colour = rgb;
        }
    }
    const std::vector<ObjectColour> seen =
        MeasureObjectColours(scene, profile, settings, map, views);
    for (MaterialFit& fit : fits) {
        fit.after = scene.materials[scene.FindMaterial(fit.material)].colour;
        double worst = 1.0;
        bool any = false;
        for (const ObjectColour& o : seen) {
            if (FieldObjectMaterial(o.object) != fit.material) continue;
            any = true;
            worst = std::min(worst, o.Share());
        }
        fit.share = any ? worst : 0.0;
        if (any && worst < 0.9 && fit.note.empty()) {
            fit.note = "below 90 % in its class after the fit";
        }
    }
    return fits;
}

}  // namespace camera
