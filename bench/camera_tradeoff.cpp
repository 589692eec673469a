// Speed against accuracy of the whole camera frame with the real renderer:
// for the head still and panning at 0.3 deg/ms, each preset (ideal, paper,
// full) with its own band count and with 1, 2, 4, 8, 16, 42, 144 and 288
// bands (and full without its chroma noise, at its own plan and one band, for
// what that noise costs), the median CPU time of a frame (OSMesa render of the shipped field
// band by band, the CMOS model, the multiresolution filter and the colour
// detection engine) against the error to the reference: the full model
// rendered one band per row (the most exact line exposure), same noise seed.
// Errors: the mean absolute difference of Y, and the distance in pixels
// between the pink ball's centroids (the pixels whose Y, Cr, Cb lie in the
// field table's pink box, data/camera/field_colours.cdt) in the two images.
// Writes CSV to the path given (default stdout). Run under `taskset -c 0`;
// tools/camera_tradeoff.sh draws the chart.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <optional>
#include <string>
#include <vector>

#include "camera/cdt.h"
#include "csv_out.h"
#include "camera/cdt_file.h"
#include "camera/cmos.h"
#include "camera/multires.h"
#include "camera/renderer.h"
#include "camera/robot.h"
#include "camera/scene.h"

namespace {

using namespace camera;

constexpr double DEG = 3.14159265358979323846 / 180.0;
constexpr int RUNS = 15;

// This thread's CPU time: on a shared machine wall time counts the others.
double ThreadMs() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

struct Setup {
    FieldScene scene;
    WorldState world;
    CdtColours colours;
    int ball_channel = 0;
};

struct Frame {
    YCrCbImage sensor;
    double ball_x = -1.0, ball_y = -1.0;  // centroid; -1 when no ball pixel
    int ball_pixels = 0;
};

void FindBall(const Setup& s, Frame& f) {
    double sx = 0.0, sy = 0.0;
    int n = 0;
    for (int y = 0; y < f.sensor.Height(); ++y) {
        for (int x = 0; x < f.sensor.Width(); ++x) {
            const std::uint32_t e = s.colours.table.entry[s.ball_channel][f.sensor.y.At(x, y) / 8];
            if (CdtMatches(e, f.sensor.cr.At(x, y), f.sensor.cb.At(x, y))) {
                sx += x + 0.5;
                sy += y + 0.5;
                ++n;
            }
        }
    }
    f.ball_pixels = n;
    if (n > 0) {
        f.ball_x = sx / n;
        f.ball_y = sy / n;
    }
}

// Renders and processes RUNS frames (bands = 0: the preset's own plan) and
// returns the median CPU ms; `out` is the first frame (identical inputs in
// every run but a 1e-9 rad nudge of the pan on odd runs, which keeps the
// renderer from reusing the last frame so that every run draws).
double Measure(const Setup& s, Renderer& renderer, const CmosModel& model, double rate, int bands,
               Frame& out) {
    const RobotState base = s.world.robots[0];
    const double period = model.Profile().frame_period_ms;
    FrameMotion motion;
    motion.pan_deg_per_ms = rate;
    motion.frame_index = 3;
    double nudge = 0.0;
    RowRenderer render = [&](double t_ms, int r0, int r1, RgbImage& image) {
        RobotState robot = base;
        robot.joints.pan += rate * (t_ms - period / 2) * DEG + nudge;
        renderer.RenderRows(RobotCameraPose(robot), s.world, r0, r1, image, 0);
    };
    CmosBuffers buffers;
    RgbImage exposed(SENSOR_WIDTH, SENSOR_HEIGHT);
    YCrCbImage sensor;
    std::vector<std::uint8_t> h(MultiresLayerBytes(LAYER_H_WIDTH, LAYER_H_HEIGHT));
    std::vector<std::uint8_t> m(MultiresLayerBytes(LAYER_M_WIDTH, LAYER_M_HEIGHT));
    std::vector<std::uint8_t> l(MultiresLayerBytes(LAYER_L_WIDTH, LAYER_L_HEIGHT));
    std::vector<std::uint8_t> c(static_cast<std::size_t>(LAYER_M_WIDTH) * LAYER_M_HEIGHT);
    std::uint32_t counts[CDT_CHANNELS];
    static const CdtEngine engine(s.colours.table);
    std::vector<double> times;
    for (int run = 0; run < RUNS; ++run) {
        nudge = (run & 1) ? 1e-9 : 0.0;
        const double t0 = ThreadMs();
        if (bands > 0) {
            model.ExposeLinesInBands(render, motion, bands, exposed);
        } else {
            model.ExposeLines(render, motion, exposed);
        }
        model.Process(exposed, CameraSettings{}, motion, sensor, buffers);
        MultiresFilter(sensor, h.data(), m.data(), l.data());
        engine.Detect(m.data(), LAYER_M_WIDTH, LAYER_M_HEIGHT, MULTIRES_BANDS, c.data(), counts);
        times.push_back(ThreadMs() - t0);
        if (run == 0) out.sensor = sensor;
    }
    FindBall(s, out);
    std::sort(times.begin(), times.end());
    return times[times.size() / 2];
}

double MeanAbsY(const YCrCbImage& a, const YCrCbImage& b) {
    double sum = 0.0;
    for (std::size_t i = 0; i < a.y.data.size(); ++i) sum += std::abs(a.y.data[i] - b.y.data[i]);
    return sum / static_cast<double>(a.y.data.size());
}

}  // namespace

int main(int argc, char** argv) {
    int status = 0;
    std::optional<FILE*> opened = CsvOut("camera_tradeoff", "Measures speed against accuracy of the camera pipeline", argc, argv, &status);
    if (!opened) return status;
    FILE* csv = *opened;
    try {
        const std::string root = AIBO_SOURCE_DIR;
        Setup s;
        s.scene = LoadScene(root + "/data/scenes/field_2004.scene");
        s.world = LoadScenario(root + "/data/scenarios/pink_ball.scenario");
        s.colours = LoadCdtTable(root + "/data/camera/field_colours.cdt");
        s.ball_channel = s.colours.Find("pink");
        Renderer renderer(s.scene);
        std::fprintf(csv,
                     "pan_deg_per_ms,preset,bands,ms_per_frame,mean_abs_y_error,"
                     "ball_centroid_error_px,ball_px\n");
        {
            // Warm-up: the first frames of a run come out slower.
            CmosModel full(Preset("full"));
            Frame f;
            Measure(s, renderer, full, 0.3, 42, f);
        }
        for (double rate : {0.0, 0.3}) {
            CmosModel full(Preset("full"));
            Frame reference;
            Measure(s, renderer, full, rate, SENSOR_HEIGHT, reference);
            // full_no_chroma: the full model without its chroma noise, at its own plan
            // and one band, so the chart shows what the chroma noise costs a frame.
            CmosProfile no_chroma = Preset("full");
            no_chroma.chroma_noise = false;
            for (const char* preset : {"ideal", "paper", "full", "full_no_chroma"}) {
                const bool plain = std::string(preset) != "full_no_chroma";
                CmosModel model(plain ? Preset(preset) : no_chroma);
                FrameMotion motion;
                motion.pan_deg_per_ms = rate;
                const int own = static_cast<int>(model.PlanBands(motion).bands.size());
                std::vector<int> counts = {0, 1, 2, 4, 8, 16, 42, 144, 288};
                if (!plain) counts = {0, 1};
                for (int bands : counts) {
                    Frame f;
                    const double ms = Measure(s, renderer, model, rate, bands, f);
                    const double centroid =
                        f.ball_pixels > 0 && reference.ball_pixels > 0
                            ? std::hypot(f.ball_x - reference.ball_x, f.ball_y - reference.ball_y)
                            : -1.0;
                    std::fprintf(csv, "%.2f,%s%s,%d,%.4f,%.4f,%.4f,%d\n", rate, preset,
                                 bands == 0 ? "_auto" : "", bands == 0 ? own : bands, ms,
                                 MeanAbsY(f.sensor, reference.sensor), centroid, f.ball_pixels);
                }
            }
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "camera_tradeoff: %s\n", e.what());
        return 1;
    }
    if (csv != stdout) std::fclose(csv);
    return 0;
}
