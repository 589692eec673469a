// The .scene and .scenario parsers: one record per line, '#' comments, errors
// naming file and line.
#include "camera/scene.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace camera {

namespace {

constexpr double DEG = 3.14159265358979323846 / 180.0;
// A scenario's positions lie within 100 m of the centre spot (the world's largest field), and
// no joint of the ERS-210 turns more than half a turn; beyond, the renderer's arithmetic fails.
constexpr double MAX_MM = 100000.0;
constexpr double MAX_JOINT_DEG = 180.0;

// One line split into words, with the place it came from for errors.
struct Line {
    std::string file;
    int number = 0;
    std::vector<std::string> words;

    [[noreturn]] void Fail(const std::string& what) const {
        throw ParseError(file + ":" + std::to_string(number) + ": " + what);
    }
    void Expect(std::size_t count, const char* usage) const {
        if (words.size() != count) Fail("expected '" + std::string(usage) + "'");
    }
    double Number(std::size_t i) const { return ParseNumber(words[i]); }
    // A number that must lie in [lo, hi], the range named in the error.
    double Ranged(const std::string& word, double lo, double hi, const char* what) const {
        const double v = ParseNumber(word);
        if (v < lo || v > hi) {
            std::ostringstream range;
            range << what << " " << word << " is outside " << lo << " .. " << hi;
            Fail(range.str());
        }
        return v;
    }
    double ParseNumber(const std::string& word) const {
        std::size_t used = 0;
        double v = 0.0;
        try {
            v = std::stod(word, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != word.size() || !std::isfinite(v)) Fail("'" + word + "' is not a number");
        return v;
    }
};

std::vector<Line> SplitLines(const std::string& text, const std::string& file) {
    std::vector<Line> lines;
    std::istringstream in(text);
    std::string raw;
    int number = 0;
    while (std::getline(in, raw)) {
        ++number;
        const std::size_t hash = raw.find('#');
        if (hash != std::string::npos) raw.resize(hash);
        std::istringstream words(raw);
        Line line{file, number, {}};
        for (std::string w; words >> w;) line.words.push_back(w);
        if (!line.words.empty()) lines.push_back(std::move(line));
    }
    return lines;
}

std::uint8_t Channel(const Line& line, std::size_t i) {
    const double v = line.Number(i);
    if (v < 0.0 || v > 255.0 || v != std::floor(v)) line.Fail("colour channel must be 0..255");
    return static_cast<std::uint8_t>(v);
}

int MaterialOf(const FieldScene& scene, const Line& line, std::size_t i) {
    const int m = scene.FindMaterial(line.words[i]);
    if (m < 0) line.Fail("unknown material '" + line.words[i] + "' (declare it first)");
    return m;
}

}  // namespace

int FieldScene::FindMaterial(const std::string& name) const {
    for (std::size_t i = 0; i < materials.size(); ++i) {
        if (materials[i].name == name) return static_cast<int>(i);
    }
    return -1;
}

std::string ReadTextFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ParseError(path + ": cannot read");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

FieldScene ParseScene(const std::string& text, const std::string& file) {
    FieldScene scene;
    for (const Line& line : SplitLines(text, file)) {
        const std::string& kind = line.words[0];
        if (kind == "material") {
            line.Expect(5, "material NAME R G B");
            if (scene.FindMaterial(line.words[1]) >= 0) {
                line.Fail("material '" + line.words[1] + "' declared twice");
            }
            scene.materials.push_back(
                {line.words[1], {Channel(line, 2), Channel(line, 3), Channel(line, 4)}});
        } else if (kind == "background") {
            line.Expect(4, "background R G B");
            scene.background = {Channel(line, 1), Channel(line, 2), Channel(line, 3)};
        } else if (kind == "light") {
            line.Expect(5, "light DX DY DZ AMBIENT");
            const double dx = line.Number(1), dy = line.Number(2), dz = line.Number(3);
            const double n = std::sqrt(dx * dx + dy * dy + dz * dz);
            if (n == 0.0) line.Fail("light direction must not be zero");
            scene.light[0] = dx / n;
            scene.light[1] = dy / n;
            scene.light[2] = dz / n;
            scene.ambient = line.Number(4);
            if (scene.ambient < 0.0 || scene.ambient > 1.0) line.Fail("ambient must be 0..1");
        } else if (kind == "ball_radius") {
            line.Expect(2, "ball_radius MM");
            scene.ball_radius = line.Number(1);
            if (scene.ball_radius <= 0.0) line.Fail("ball radius must be positive");
        } else if (kind == "box") {
            line.Expect(8, "box MATERIAL X0 Y0 Z0 X1 Y1 Z1");
            Box b;
            b.material = MaterialOf(scene, line, 1);
            for (int i = 0; i < 3; ++i) {
                const double a = line.Number(2 + i), c = line.Number(5 + i);
                b.lo[i] = std::min(a, c);
                b.hi[i] = std::max(a, c);
                if (a == c) line.Fail("box is flat");
            }
            scene.boxes.push_back(b);
        } else if (kind == "cylinder") {
            line.Expect(7, "cylinder MATERIAL X Y Z0 Z1 RADIUS");
            Cylinder c;
            c.material = MaterialOf(scene, line, 1);
            c.x = line.Number(2);
            c.y = line.Number(3);
            c.z0 = line.Number(4);
            c.z1 = line.Number(5);
            c.radius = line.Number(6);
            if (c.z1 <= c.z0 || c.radius <= 0.0) line.Fail("cylinder needs Z1 > Z0 and RADIUS > 0");
            scene.cylinders.push_back(c);
        } else if (kind == "ring") {
            line.Expect(7, "ring MATERIAL X Y Z INNER OUTER");
            Ring r;
            r.material = MaterialOf(scene, line, 1);
            r.x = line.Number(2);
            r.y = line.Number(3);
            r.z = line.Number(4);
            r.inner = line.Number(5);
            r.outer = line.Number(6);
            if (r.inner < 0.0 || r.outer <= r.inner) line.Fail("ring needs 0 <= INNER < OUTER");
            scene.rings.push_back(r);
        } else {
            line.Fail("unknown record '" + kind + "'");
        }
    }
    for (const char* needed : {BALL_ORANGE, BALL_PINK, ROBOT_RED, ROBOT_BLUE}) {
        if (scene.FindMaterial(needed) < 0) {
            throw ParseError(file + ": material '" + needed + "' missing (the renderer needs it)");
        }
    }
    return scene;
}

FieldScene LoadScene(const std::string& path) { return ParseScene(ReadTextFile(path), path); }

WorldState ParseScenario(const std::string& text, const std::string& file) {
    WorldState state;
    for (const Line& line : SplitLines(text, file)) {
        const std::string& kind = line.words[0];
        if (kind == "ball") {
            if (line.words.size() != 4 && line.words.size() != 5) {
                line.Fail("expected 'ball orange|pink X Y [Z]'");
            }
            if (state.has_ball) line.Fail("a second ball");
            if (line.words[1] == "orange") {
                state.ball.colour = BallColour::ORANGE;
            } else if (line.words[1] == "pink") {
                state.ball.colour = BallColour::PINK;
            } else {
                line.Fail("ball colour must be orange or pink");
            }
            state.ball.position[0] = line.Ranged(line.words[2], -MAX_MM, MAX_MM, "ball x (mm)");
            state.ball.position[1] = line.Ranged(line.words[3], -MAX_MM, MAX_MM, "ball y (mm)");
            // Without a height the ball lies on the floor: its centre one
            // league ball radius up.
            state.ball.position[2] = line.words.size() == 5
                                         ? line.Ranged(line.words[4], -MAX_MM, MAX_MM, "ball z (mm)")
                                         : 42.0;
            state.has_ball = true;
        } else if (kind == "robot") {
            if (line.words.size() < 5) line.Fail("expected 'robot red|blue X Y HEADING [KEY=V..]'");
            RobotState robot;
            if (line.words[1] == "red") {
                robot.team = Team::RED;
            } else if (line.words[1] == "blue") {
                robot.team = Team::BLUE;
            } else {
                line.Fail("team must be red or blue");
            }
            robot.x = line.Ranged(line.words[2], -MAX_MM, MAX_MM, "robot x (mm)");
            robot.y = line.Ranged(line.words[3], -MAX_MM, MAX_MM, "robot y (mm)");
            robot.heading = line.Ranged(line.words[4], -360.0, 360.0, "heading (degrees)") * DEG;
            for (std::size_t i = 5; i < line.words.size(); ++i) {
                const std::string& word = line.words[i];
                const std::size_t eq = word.find('=');
                if (eq == std::string::npos) line.Fail("'" + word + "' is not KEY=VALUE");
                const std::string key = word.substr(0, eq);
                const std::string value = word.substr(eq + 1);
                if (key == "tilt" || key == "pan" || key == "roll") {
                    const double a = line.Ranged(value, -MAX_JOINT_DEG, MAX_JOINT_DEG,
                                                 (key + " (degrees)").c_str()) *
                                     DEG;
                    (key == "tilt"  ? robot.joints.tilt
                     : key == "pan" ? robot.joints.pan
                                    : robot.joints.roll) = a;
                } else if (key == "lf" || key == "lh" || key == "rf" || key == "rh") {
                    const int leg = key == "lf" ? 0 : key == "lh" ? 1 : key == "rf" ? 2 : 3;
                    std::istringstream parts(value);
                    std::string part;
                    int n = 0;
                    while (std::getline(parts, part, ',')) {
                        if (n == 3) line.Fail("a leg takes three angles J1,J2,J3");
                        robot.joints.legs[leg][n++] =
                            line.Ranged(part, -MAX_JOINT_DEG, MAX_JOINT_DEG,
                                        (key + " (degrees)").c_str()) *
                            DEG;
                    }
                    if (n != 3) line.Fail("a leg takes three angles J1,J2,J3");
                } else {
                    line.Fail("unknown key '" + key + "' (tilt pan roll lf lh rf rh)");
                }
            }
            state.robots.push_back(robot);
        } else {
            line.Fail("unknown record '" + kind + "'");
        }
    }
    return state;
}

WorldState LoadScenario(const std::string& path) { return ParseScenario(ReadTextFile(path), path); }

}  // namespace camera
