// Tests the camera's colours against a real ERS-210's colour calibration:
// the fact table derived from Tekkotsu's 210genrl.tm (its source named, its
// reader and writer), the share of every object's interior layer-H pixels in
// its class over the five views under Tekkotsu's ERS-2xx settings, the pink
// ball in Sony's BallTrackingHead table through the whole camera, the camera
// settings' ratios, and white surfaces off Cr = Cb = 128.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>

#include "camera/cmos.h"
#include "camera/colour_check.h"
#include "camera/pose.h"
#include "camera/scene.h"

namespace camera {
namespace {

const std::string ROOT = std::string(AIBO_SOURCE_DIR) + "/";
constexpr double DEG = 3.14159265358979323846 / 180.0;

class ColourCheck : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        s_map = new ClassMap(LoadClassFacts(ROOT + "data/camera/tekkotsu_210genrl.facts"));
        s_scene = new FieldScene(LoadScene(ROOT + "data/scenes/field_2004.scene"));
        s_profile = new CmosProfile(LoadProfile(ROOT + "data/camera/ers210_default.profile"));
    }
    static void TearDownTestSuite() {
        delete s_map;
        delete s_scene;
        delete s_profile;
    }
    // Tekkotsu's ERS-2xx settings (tekkotsu.xml): fluorescent, gain mid, shutter mid.
    static CameraSettings Tekkotsu() {
        CameraSettings s;
        s.white_balance = WhiteBalance::FLUORESCENT;
        s.gain = Gain::MID;
        s.shutter = Shutter::MID;
        return s;
    }
    static std::vector<ObjectColour> Measure(const CameraSettings& settings,
                                             const std::vector<ColourView>& views) {
        return MeasureObjectColours(*s_scene, *s_profile, settings, *s_map, views);
    }
    static ClassMap* s_map;
    static FieldScene* s_scene;
    static CmosProfile* s_profile;
};
ClassMap* ColourCheck::s_map = nullptr;
FieldScene* ColourCheck::s_scene = nullptr;
CmosProfile* ColourCheck::s_profile = nullptr;

TEST_F(ColourCheck, FactTableNamesItsSourceAndHoldsTheFieldClasses) {
    EXPECT_NE(s_map->source.find("210genrl.tm"), std::string::npos) << s_map->source;
    for (const char* name : {"unsaturated", "green", "yellow", "orange", "pink", "blue"}) {
        const int c = s_map->FindClass(name);
        ASSERT_GT(c, 0) << name;
        EXPECT_GT(std::count(s_map->cells.begin(), s_map->cells.end(), c), 1000) << name;
    }
    // The writer and the reader agree cell for cell.
    const ClassMap again = ParseClassFacts(WriteClassFacts(*s_map), "again");
    EXPECT_EQ(again.cells, s_map->cells);
    EXPECT_EQ(again.names, s_map->names);
}

TEST_F(ColourCheck, BadFactTablesNameFileAndLine) {
    auto error = [](const std::string& text) {
        try {
            ParseClassFacts(text, "t.facts");
        } catch (const ParseError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(error("class 2 green\ncells 3 0 0 0 1\n"), "t.facts:2: class 3 not declared");
    EXPECT_EQ(error("class 2 green\ncells 2 16 0 0 1\n"),
              "t.facts:2: cell out of the 16 x 64 x 64 map");
    EXPECT_EQ(error("colour 2 green\n"), "t.facts:1: unknown record 'colour'");
}

// A TMAP file as Tekkotsu writes it: header, then one class byte per cell in
// the file's order, Y, then Cr (the YUV8 swap: V before U), then Cb.
TEST_F(ColourCheck, ReadsATekkotsuMapInItsFileOrder) {
    const std::string dir = std::string(AIBO_BINARY_DIR) + "/";
    std::string bytes = "TMAP\nYUV8\n16 64 64\n";
    std::string cells(CLASS_CELLS, '\0');
    cells[(3 * 64 + 50) * 64 + 10] = 4;  // Y bin 3, Cr cell 50, Cb cell 10: orange
    bytes += cells;
    {
        std::FILE* f = std::fopen((dir + "colour_check.tm").c_str(), "wb");
        ASSERT_NE(f, nullptr);
        std::fwrite(bytes.data(), 1, bytes.size(), f);
        std::fclose(f);
        f = std::fopen((dir + "colour_check.col").c_str(), "w");
        std::fputs("0 (128 128 128) \"unclassified\" 8 1.00\n4 (235 127 52) \"orange\" 8 0.75\n",
                   f);
        std::fclose(f);
    }
    const ClassMap map = ReadTekkotsuMap(dir + "colour_check.tm", dir + "colour_check.col");
    EXPECT_EQ(map.FindClass("orange"), 4);
    EXPECT_EQ(map.Classify(3 * 16 + 5, 50 * 4 + 1, 10 * 4 + 3), 4);
    EXPECT_EQ(map.Classify(3 * 16, 10 * 4, 50 * 4), 0);  // Cr and Cb not swapped
    EXPECT_EQ(WriteClassFacts(map), "class 4 orange\ncells 4 3 50 10 10\n");
    bytes.resize(bytes.size() - 1);
    std::FILE* f = std::fopen((dir + "colour_check_short.tm").c_str(), "wb");
    std::fwrite(bytes.data(), 1, bytes.size(), f);
    std::fclose(f);
    EXPECT_THROW(ReadTekkotsuMap(dir + "colour_check_short.tm", dir + "colour_check.col"),
                 ParseError);
}

// The calibration tool's fit brings a material drawn in a display colour
// (the carpet in Tekkotsu's green display colour, 0 % green in the map) into its class.
TEST_F(ColourCheck, FitBringsAMaterialIntoItsClass) {
    FieldScene scene = *s_scene;
    scene.materials[scene.FindMaterial("carpet")].colour = {108, 191, 73};
    const std::vector<ColourView> views = {ColourCheckViews()[0]};
    auto carpet_share = [&](const FieldScene& sc) {
        for (const ObjectColour& o :
             MeasureObjectColours(sc, *s_profile, Tekkotsu(), *s_map, views)) {
            if (o.object == FieldObject::CARPET) return o.Share();
        }
        return -1.0;
    };
    ASSERT_LT(carpet_share(scene), 0.1);
    const std::vector<MaterialFit> fits =
        FitMaterials(scene, *s_profile, Tekkotsu(), *s_map, views, 1);
    EXPECT_GE(carpet_share(scene), 0.9);
    bool reported = false;
    for (const MaterialFit& f : fits) {
        if (f.material != "carpet") continue;
        reported = true;
        EXPECT_GE(f.share, 0.9);
        EXPECT_TRUE(f.note.empty()) << f.note;
    }
    EXPECT_TRUE(reported);
}

TEST_F(ColourCheck, EveryObjectTakesItsClassUnderTekkotsusSettings) {
    const std::vector<ColourView> views = ColourCheckViews();
    ASSERT_EQ(views.size(), 5u);
    const std::vector<ObjectColour> seen = Measure(Tekkotsu(), views);
    std::map<FieldObject, int> views_of;
    for (const ObjectColour& o : seen) {
        ++views_of[o.object];
        std::printf(
            "%-28s %-16s %5d px  Y/Cr/Cb %3.0f/%3.0f/%3.0f  sd %.1f/%.1f/%.1f  %s %.1f %%\n",
            o.view.c_str(), FieldObjectName(o.object), o.pixels, o.mean[0], o.mean[1], o.mean[2],
            o.sd[0], o.sd[1], o.sd[2], FieldObjectClass(o.object), 100.0 * o.Share());
        if (o.object == FieldObject::WHITE) continue;  // checked below
        EXPECT_GE(o.Share(), 0.9) << o.view << ": " << FieldObjectName(o.object);
    }
    // Every object of the issue is seen: the ball near and far, carpet in every view.
    for (FieldObject o :
         {FieldObject::YELLOW_GOAL, FieldObject::SKYBLUE_GOAL, FieldObject::BEACON_PINK,
          FieldObject::BEACON_YELLOW, FieldObject::BEACON_SKYBLUE, FieldObject::BLUE_ROBOT,
          FieldObject::RED_ROBOT}) {
        EXPECT_GE(views_of[o], 1) << FieldObjectName(o);
    }
    EXPECT_EQ(views_of[FieldObject::BALL], 2);
    EXPECT_EQ(views_of[FieldObject::CARPET], 5);
}

TEST_F(ColourCheck, WhiteIsOffGreyAndEveryMaterialHasChromaSpread) {
    const std::vector<ObjectColour> seen = Measure(Tekkotsu(), ColourCheckViews());
    int white_views = 0;
    for (const ObjectColour& o : seen) {
        EXPECT_GT(o.sd[1], 0.5) << FieldObjectName(o.object);
        EXPECT_GT(o.sd[2], 0.5) << FieldObjectName(o.object);
        if (o.object != FieldObject::WHITE) continue;
        ++white_views;
        int grey = 0;
        for (int i = 0; i < o.pixels; ++i) {
            grey += o.samples[3 * i + 1] == 128 && o.samples[3 * i + 2] == 128;
        }
        EXPECT_LT(grey, o.pixels / 20) << o.view;
        // Nor does its mean: the fitted white is off grey, where the map's unsaturated is.
        EXPECT_GT(std::max(std::abs(o.mean[1] - 128.0), std::abs(o.mean[2] - 128.0)), 1.0)
            << o.view;
        EXPECT_GE(o.Share(), 0.9) << o.view;
    }
    EXPECT_GE(white_views, 2);
}

// Sony's BallTrackingHead table (sample_robots/BallTrack's BALL.CDT, Sony's
// figures) holds the pink ball's interior pixels through the whole camera.
TEST_F(ColourCheck, PinkBallStaysInSonysBallTrackingHeadTable) {
    std::istringstream table(
        ReadTextFile(ROOT + "sample_robots/BallTrack/MS/OPEN-R/MW/DATA/P/BALL.CDT"));
    struct Range {
        int y0, y1, cr0, cr1, cb0, cb1;
    };
    std::vector<Range> ranges;
    std::string line;
    while (std::getline(table, line)) {
        Range r;
        if (line[0] != '#' && std::sscanf(line.c_str(), "%d %d %d %d %d %d", &r.y0, &r.y1, &r.cr0,
                                          &r.cr1, &r.cb0, &r.cb1) == 6) {
            ranges.push_back(r);
        }
    }
    ASSERT_EQ(ranges.size(), 2u);
    WorldState state;
    state.has_ball = true;
    state.ball.colour = BallColour::PINK;
    state.ball.position[0] = 300;
    state.ball.position[2] = 42;
    const std::vector<ColourView> views = {
        {"pink ball 300 mm", MakeCameraPose(0, 0, 150, 0, -20 * DEG, 0), state}};
    int pixels = 0, in = 0;
    for (const ObjectColour& o : Measure(Tekkotsu(), views)) {
        if (o.object != FieldObject::BALL) continue;
        for (int i = 0; i < o.pixels; ++i) {
            const std::uint8_t* p = &o.samples[3 * i];
            ++pixels;
            for (const Range& r : ranges) {
                if (p[0] >= r.y0 && p[0] <= r.y1 && p[1] >= r.cr0 && p[1] <= r.cr1 &&
                    p[2] >= r.cb0 && p[2] <= r.cb1) {
                    ++in;
                    break;
                }
            }
        }
    }
    ASSERT_GT(pixels, 100);
    EXPECT_GE(in, 0.95 * pixels);
}

// The boot defaults are Tekkotsu's settings (so its image is the shipped
// one); the other settings scale the image by the Model Information's ratios:
// exposure with shutter time (1/50, 1/100, 1/200 s), +6 dB for high gain.
TEST_F(ColourCheck, CameraSettingsScaleTheImageByTheirRatios) {
    const CameraSettings boot{};
    EXPECT_EQ(boot.shutter, Tekkotsu().shutter);
    EXPECT_EQ(boot.gain, Tekkotsu().gain);
    EXPECT_EQ(boot.white_balance, Tekkotsu().white_balance);
    const std::vector<ColourView> views = {ColourCheckViews()[0]};
    auto carpet_y = [&](const CameraSettings& s) {
        for (const ObjectColour& o : Measure(s, views)) {
            if (o.object == FieldObject::CARPET) return o.mean[0];
        }
        return 0.0;
    };
    const double mid = carpet_y(boot);
    ASSERT_GT(mid, 20.0);
    CameraSettings slow = boot, fast = boot, high = boot, low = boot;
    slow.shutter = Shutter::SLOW;
    fast.shutter = Shutter::FAST;
    high.gain = Gain::HIGH;
    low.gain = Gain::LOW;
    EXPECT_NEAR(carpet_y(slow) / mid, ShutterSeconds(Shutter::SLOW) / ShutterSeconds(Shutter::MID),
                0.05);
    EXPECT_NEAR(carpet_y(fast) / mid, ShutterSeconds(Shutter::FAST) / ShutterSeconds(Shutter::MID),
                0.05);
    EXPECT_NEAR(carpet_y(high) / mid, GainFactor(Gain::HIGH) / GainFactor(Gain::MID), 0.05);
    EXPECT_NEAR(carpet_y(low) / mid, 1.0, 0.01);
    // Indoor (2800 K) against 4300 K light: the image turns blue, outdoor (7000 K) red.
    CameraSettings indoor = boot, outdoor = boot;
    indoor.white_balance = WhiteBalance::INDOOR;
    outdoor.white_balance = WhiteBalance::OUTDOOR;
    auto carpet_chroma = [&](const CameraSettings& s, int ch) {
        for (const ObjectColour& o : Measure(s, views)) {
            if (o.object == FieldObject::CARPET) return o.mean[ch];
        }
        return 0.0;
    };
    EXPECT_GT(carpet_chroma(indoor, 2), carpet_chroma(boot, 2) + 3);
    EXPECT_LT(carpet_chroma(outdoor, 2), carpet_chroma(boot, 2) - 3);
}

}  // namespace
}  // namespace camera
