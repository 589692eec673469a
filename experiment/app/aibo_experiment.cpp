// aibo-experiment: runs an experiment file (experiment/spec.h,
// docs/experiments.md): each configuration as its own aibo-robot process, N at
// a time, with progress; then summary.csv, charts and report.md in --out.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>

#include "cli/command_line.h"
#include "experiment/runner.h"

namespace {

std::string Clock(double s) {
    const int t = int(s + 0.5);
    char text[32];
    std::snprintf(text, sizeof text, "%d:%02d", t / 60, t % 60);
    return text;
}

}  // namespace

int main(int argc, char** argv) {
    std::string file, out_dir;
    int jobs = 1;
    bool quick = false, list_jobs = false, collect = false;
    const std::filesystem::path bin_dir = cli::OwnDir(argv[0]);
    experiment::Paths paths;
    paths.bin_dir = bin_dir;
    paths.sticks_dir = bin_dir.parent_path() / "sample_robots";
#ifdef AIBO_SOURCE_DIR
    std::string field = std::string(AIBO_SOURCE_DIR) + "/data/world/field_2004.world";
#else
    std::string field = "data/world/field_2004.world";
#endif
    cli::CommandLine command_line(
        "aibo-experiment",
        "usage: aibo-experiment FILE --out DIR [options]\n"
        "Runs an experiment file (data/experiments/*.experiment; docs/experiments.md): every\n"
        "configuration as its own aibo-robot process, N at a time, then writes DIR/summary.csv,\n"
        "the charts (PNG) and DIR/report.md.\n",
        2);
    command_line.Value("--out", "DIR", "where the runs, tables, charts and report go (required)",
                       [&](const std::string& v) -> std::string {
                           out_dir = v;
                           return "";
                       });
    command_line.MissingValue("--out", "a directory");
    command_line.Value("--jobs", "N", "run N configurations at a time (default 1)",
                       [&](const std::string& v) -> std::string {
                           char* end = nullptr;
                           const long n = std::strtol(v.c_str(), &end, 10);
                           if (*end != '\0' || n < 1 || n > 256) {
                               return "--jobs needs a whole number from 1 to 256, got '" + v + "'";
                           }
                           jobs = int(n);
                           return "";
                       });
    command_line.Flag("--quick",
                      "the file's quick.KEY values: a small subset, for tests and checks",
                      [&] { quick = true; });
    command_line.Flag("--list-jobs",
                      "prepare every run (a ball_distance calibration runs here first) and print\n"
                      "one shell command per run instead of running them: for GNU parallel\n"
                      "(--sshlogin) and the like; then --collect",
                      [&] { list_jobs = true; });
    command_line.Flag("--collect",
                      "run nothing: read the runs --list-jobs prepared and write the report",
                      [&] { collect = true; });
    command_line.Value("--field", "FILE",
                       "the field the places are checked against (default " + field + ")",
                       [&](const std::string& v) -> std::string {
                           field = v;
                           return "";
                       });
    command_line.MissingValue("--field", "a file");
    command_line.Positional([&](const std::string& arg) -> std::string {
        if (!file.empty()) return "one experiment file only (" + file + ", " + arg + ")";
        file = arg;
        return "";
    });
    command_line.Epilogue(
        "exit status: 0 every run ended cleanly, 1 some runs failed (the report lists them),\n"
        "2 bad input (nothing run)\n");
    if (std::optional<int> status = command_line.Parse(argc, argv)) return *status;
    if (file.empty() || out_dir.empty()) {
        std::cerr << command_line.Help();
        return 2;
    }
    paths.field_file = field;
#ifdef AIBO_SOURCE_DIR
    paths.scene_file = std::string(AIBO_SOURCE_DIR) + "/data/scenes/field_2004.scene";
#else
    paths.scene_file = "data/scenes/field_2004.scene";
#endif
    const bool tty = isatty(2);
    try {
        const experiment::Spec spec = experiment::LoadSpec(file, quick, paths.field_file);
        const std::filesystem::path out = std::filesystem::absolute(out_dir);
        std::filesystem::create_directories(out);
        const auto start = std::chrono::steady_clock::now();
        auto progress = [&](const experiment::Job& job, int done, int total, double elapsed) {
            const double left = done > 0 ? elapsed / done * (total - done) : 0.0;
            const bool ok = job.exit_status == 0 && !job.timed_out;
            char line[512];
            std::snprintf(line, sizeof line, "[%d/%d] %3d%%  %s elapsed, about %s left  %s: %s",
                          done, total, 100 * done / total, Clock(elapsed).c_str(),
                          Clock(left).c_str(), job.label.c_str(),
                          ok              ? "ok"
                          : job.timed_out ? "timed out"
                                          : ("exit " + std::to_string(job.exit_status) + ", see " +
                                             (job.dir / "stderr.txt").string())
                                                .c_str());
            if (tty && ok && done < total) {
                std::fprintf(stderr, "\r\033[K%s", line);
            } else {
                std::fprintf(stderr, "%s%s\n", tty ? "\r\033[K" : "", line);
            }
            std::fflush(stderr);
        };

        std::optional<experiment::Fit> fit;
        double fit_k = 6720.0, fit_c = 0.0;
        if (spec.kind == experiment::Kind::BALL_DISTANCE && !spec.calibrate_at_mm.empty()) {
            std::vector<experiment::Job> cal =
                experiment::MakeJobs(spec, paths, out, true, fit_k, fit_c);
            if (collect) {
                for (experiment::Job& j : cal) experiment::ReadStatus(j);
            } else {
                std::fprintf(stderr, "aibo-experiment: calibrating on the field (%zu runs, %s)\n",
                             cal.size(), spec.calibrate_profile.c_str());
                experiment::RunJobs(cal, jobs, spec.timeout_s, progress);
            }
            fit = experiment::FitCalibration(cal);
            fit_k = fit->k;
            fit_c = fit->c;
            std::fprintf(stderr, "aibo-experiment: distance = %.1f / size + %.1f mm\n", fit_k,
                         fit_c);
        }
        std::vector<experiment::Job> runs =
            experiment::MakeJobs(spec, paths, out, false, fit_k, fit_c);
        if (list_jobs) {
            std::ofstream list(out / "jobs.txt");
            for (const experiment::Job& j : runs) {
                std::cout << experiment::ShellCommand(j) << "\n";
                list << experiment::ShellCommand(j) << "\n";
            }
            std::fprintf(stderr,
                         "aibo-experiment: %zu runs prepared in %s (also in jobs.txt); "
                         "run them, then --collect\n",
                         runs.size(), (out / "runs").c_str());
            return 0;
        }
        if (collect) {
            for (experiment::Job& j : runs) experiment::ReadStatus(j);
        } else {
            std::fprintf(stderr, "aibo-experiment: %s: %zu runs, %d at a time\n", spec.name.c_str(),
                         runs.size(), jobs);
            experiment::RunJobs(runs, jobs, spec.timeout_s, progress);
        }
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        experiment::Analyse(spec, runs, fit, out, collect ? -1.0 : wall);
        int failed = 0;
        for (const experiment::Job& j : runs) failed += j.problem.empty() ? 0 : 1;
        std::fprintf(stderr, "aibo-experiment: %s/report.md (%d of %zu runs failed), %.1f s\n",
                     out.c_str(), failed, runs.size(), wall);
        return failed ? 1 : 0;
    } catch (const experiment::SpecError& e) {
        std::fprintf(stderr, "aibo-experiment: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "aibo-experiment: %s\n", e.what());
        return 1;
    }
}
