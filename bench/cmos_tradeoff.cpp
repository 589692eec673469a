// Speed against accuracy of the camera presets and of the line exposure's
// band count. For each point: the fastest of 61 frames, in milliseconds of
// this thread's CPU (the synthetic scene rendered band by band, then the
// model), and the mean absolute error of Y against the full model rendered
// one band per row with the same noise seed. Writes CSV to the path given
// (default: stdout). Run under `taskset -c 0`; tools/cmos_tradeoff.sh draws
// the chart.
#include <algorithm>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "camera/cmos.h"
#include "csv_out.h"
#include "camera_scene.h"

namespace {

using namespace camera;

// This thread's CPU time: on a shared machine wall time counts the others.
double ThreadMs() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

struct Result {
    double ms;
    double error;
};

Result Measure(const CmosModel& model, int bands, double rate, const YCrCbImage* reference,
               YCrCbImage& out) {
    camera_bench::SyntheticScene scene(SENSOR_WIDTH, SENSOR_HEIGHT, model.FocalPx());
    scene.rate_deg_per_ms = rate;
    FrameMotion motion;
    motion.frame_start_ms = -20.0;
    motion.pan_deg_per_ms = rate;
    motion.frame_index = 3;
    CmosBuffers buffers;
    RgbImage exposed(SENSOR_WIDTH, SENSOR_HEIGHT);
    std::vector<double> times;
    for (int run = 0; run < 61; ++run) {
        double t0 = ThreadMs();
        if (bands > 0) {
            model.ExposeLinesInBands(scene, motion, bands, exposed);
        } else {
            model.ExposeLines(scene, motion, exposed);
        }
        model.Process(exposed, CameraSettings{}, motion, out, buffers);
        times.push_back(ThreadMs() - t0);
    }
    std::sort(times.begin(), times.end());
    double error = 0.0;
    if (reference) {
        for (std::size_t i = 0; i < out.y.data.size(); ++i) {
            error += std::abs(out.y.data[i] - reference->y.data[i]);
        }
        error /= static_cast<double>(out.y.data.size());
    }
    // The fastest run: on a shared machine the others' load only adds.
    return {times.front(), error};
}

}  // namespace

int main(int argc, char** argv) {
    int status = 0;
    std::optional<FILE*> opened = CsvOut("cmos_tradeoff", "Measures speed against accuracy of the CMOS presets and band counts", argc, argv, &status);
    if (!opened) return status;
    FILE* csv = *opened;
    std::fprintf(csv, "pan_deg_per_ms,preset,bands,ms_per_frame,mean_abs_y_error\n");
    {
        // A warm-up: the first frames of a run come out slower (caches,
        // clock), and would bias the first rows.
        CmosModel full(Preset("full"));
        YCrCbImage out;
        for (int i = 0; i < 5; ++i) Measure(full, SENSOR_HEIGHT, 0.3, nullptr, out);
    }
    for (double rate : {0.0, 0.1, 0.3}) {
        CmosModel full(Preset("full"));
        YCrCbImage reference, out;
        Measure(full, SENSOR_HEIGHT, rate, nullptr, reference);
        for (const char* preset : {"ideal", "paper", "full"}) {
            CmosModel model(Preset(preset));
            FrameMotion motion;
            motion.pan_deg_per_ms = rate;
            int auto_bands = static_cast<int>(model.PlanBands(motion).bands.size());
            Result r = Measure(model, 0, rate, &reference, out);
            std::fprintf(csv, "%.2f,%s,%d,%.4f,%.4f\n", rate, preset, auto_bands, r.ms, r.error);
        }
        if (rate == 0.0) continue;
        for (int bands : {1, 2, 4, 8, 16, 32, 72, 144, 288}) {
            Result r = Measure(full, bands, rate, &reference, out);
            std::fprintf(csv, "%.2f,full_bands,%d,%.4f,%.4f\n", rate, bands, r.ms, r.error);
        }
    }
    if (csv != stdout) std::fclose(csv);
    return 0;
}
