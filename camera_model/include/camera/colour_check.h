// How a real ERS-210's colour calibration classifies the emulated camera's
// image: a colour class map (a Tekkotsu threshold map, or the fact table we
// derive from one), the views and objects it is checked on, and the
// measurement the test, the calibration tool and the README's table share.
//
// A class map is indexed [Y >> 4][Cr >> 2][Cb >> 2] (16 x 64 x 64 cells),
// as Tekkotsu's CMVision indexes a "TMAP YUV8 16 64 64" file once its YUV8
// swap is undone (Vision/cmv_threshold.h: the file's middle index is the
// channel it calls V, which its RawCameraGenerator says is Cr).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "camera/cmos.h"
#include "camera/image.h"
#include "camera/scene.h"

namespace camera {

constexpr int CLASS_Y_BINS = 16;
constexpr int CLASS_C_BINS = 64;
constexpr int CLASS_CELLS = CLASS_Y_BINS * CLASS_C_BINS * CLASS_C_BINS;

struct ClassMap {
    std::vector<std::string> names;  // by class index; 0 unclassified
    std::vector<std::uint8_t> cells = std::vector<std::uint8_t>(CLASS_CELLS, 0);
    std::string source;  // where the figures came from

    static std::size_t Cell(int y, int cr, int cb) {
        return (static_cast<std::size_t>(y >> 4) * CLASS_C_BINS + (cr >> 2)) * CLASS_C_BINS +
               (cb >> 2);
    }
    int Classify(int y, int cr, int cb) const { return cells[Cell(y, cr, cb)]; }
    // The index of a class by name, or -1.
    int FindClass(const std::string& name) const;
};

// Reads a Tekkotsu threshold map (header "TMAP\nYUV8\n16 64 64\n", then one
// class byte per cell, Y slowest, then Cr, then Cb) and its class names from
// a Tekkotsu .col file ("N (R G B) \"name\" ..."). Throws ParseError.
ClassMap ReadTekkotsuMap(const std::string& tm_path, const std::string& col_path);

// The fact table: a text form of a map's class regions, per class and Y bin
// the runs of Cb cells at each Cr cell. Records:
//   source TEXT...                     where the map came from
//   class INDEX NAME
//   cells INDEX Y_BIN CR_BIN CB_FIRST CB_LAST
// Classes not named in `keep` (all when empty) are left out.
std::string WriteClassFacts(const ClassMap& map, const std::vector<std::string>& keep = {});
ClassMap ParseClassFacts(const std::string& text, const std::string& file);
ClassMap LoadClassFacts(const std::string& path);

// The objects whose interior pixels the check measures, each drawn in one
// material and expected in one class of the map.
enum class FieldObject {
    CARPET,
    WHITE,  // walls, lines, beacon posts
    BALL,
    YELLOW_GOAL,
    SKYBLUE_GOAL,
    BEACON_PINK,
    BEACON_YELLOW,
    BEACON_SKYBLUE,
    RED_ROBOT,
    BLUE_ROBOT,
};
constexpr int FIELD_OBJECT_COUNT = 10;
const char* FieldObjectName(FieldObject object);
const char* FieldObjectMaterial(FieldObject object);
// The class a real robot's calibration gives the object (default.col's names).
const char* FieldObjectClass(FieldObject object);

// One view of the check: a camera pose and the world it sees.
struct ColourView {
    std::string name;
    CameraPose pose;
    WorldState state;
};

// The five views of issue 10 on the 2004 field: the orange ball 290 mm and
// 1920 mm ahead, the yellow goal with a beacon, the sky-blue goal with a
// beacon, and a blue and a red robot on the carpet.
std::vector<ColourView> ColourCheckViews();

// What one object looks like in one view: its interior pixels in layer H
// (176 x 144; pixels whose 7 x 7 neighbourhood is all the object, so the
// blur's mixing at edges is left out) and how the map classes them.
struct ObjectColour {
    std::string view;
    FieldObject object = FieldObject::CARPET;
    int pixels = 0;
    int in_class = 0;            // pixels of the object's class
    std::vector<int> by_class;   // pixels per class of the map
    double mean[3] = {0, 0, 0};  // Y, Cr, Cb
    double sd[3] = {0, 0, 0};
    double p05[3] = {0, 0, 0}, p95[3] = {0, 0, 0};
    std::vector<std::uint8_t> samples;  // the pixels, Y Cr Cb interleaved
    double Share() const { return pixels > 0 ? static_cast<double>(in_class) / pixels : 0.0; }
};

// Renders each view, runs it through the CMOS model (profile, settings,
// frame `frame_index`) and the multiresolution filter, and measures every
// object with at least `min_pixels` interior pixels.
std::vector<ObjectColour> MeasureObjectColours(const FieldScene& scene, const CmosProfile& profile,
                                               const CameraSettings& settings, const ClassMap& map,
                                               const std::vector<ColourView>& views,
                                               std::uint64_t frame_index = 0, int min_pixels = 5);

// The result of fitting a scene's materials to a map.
struct MaterialFit {
    std::string material;
    Rgb before, after;
    double share = 0.0;  // the worst share over the material's objects after the fit
    std::string note;    // what could not be fitted, or empty
};

// Fits the colour of each material drawn in the views so that its objects'
// pixels fall in their class: for each material a grid search over its
// colour (kept inside RGB), scoring each candidate by the smallest share over
// its objects of their measured pixels moved by the change, then a render to
// check; `rounds` times. Changes `scene`'s materials.
std::vector<MaterialFit> FitMaterials(FieldScene& scene, const CmosProfile& profile,
                                      const CameraSettings& settings, const ClassMap& map,
                                      const std::vector<ColourView>& views, int rounds = 3);

}  // namespace camera
