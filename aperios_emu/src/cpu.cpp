// The robot's CPU: models, costs files and the report.
#include "aperios/cpu.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

namespace aperios {

namespace {

// The calibration (docs/cpu.md, "The factors"; bench/segment_bench.cpp): the colour
// segmentation of a 176 x 144 image took 6.884777 ms on a real ERS-210 and 2.721932 ms on an
// ERS-210A (Tekkotsu 2.0's profiler runs), about 21.5 us on the bench machine.
constexpr double ERS210_MS = 6.884777;
constexpr double ERS210A_MS = 2.721932;
constexpr double ERS210_FACTOR = 320.0;
constexpr double ERS210A_FACTOR = ERS210_FACTOR * ERS210A_MS / ERS210_MS;

}  // namespace

std::optional<CpuModel> ParseCpuModel(std::string_view name) {
    if (name == "ers210") return CpuModel::Ers210;
    if (name == "ers210a") return CpuModel::Ers210A;
    if (name == "host") return CpuModel::Host;
    if (name == "fixed") return CpuModel::Fixed;
    return std::nullopt;
}

const char* CpuModelName(CpuModel model) {
    switch (model) {
        case CpuModel::Fixed:
            return "fixed";
        case CpuModel::Host:
            return "host";
        case CpuModel::Ers210:
            return "ers210";
        case CpuModel::Ers210A:
            return "ers210a";
    }
    return "?";
}

double CpuFactor(CpuModel model) {
    switch (model) {
        case CpuModel::Ers210:
            return ERS210_FACTOR;
        case CpuModel::Ers210A:
            return ERS210A_FACTOR;
        default:
            return 1.0;
    }
}

bool MeasuredCosts::RecordTo(const std::string& path) {
    m_out = std::make_unique<std::ofstream>(path);
    return static_cast<bool>(*m_out);
}

Micros MeasuredCosts::operator()(const ObjectInfo& object, Selector selector,
                                 std::int64_t host_ns) {
    Micros cost = static_cast<Micros>(std::llround(static_cast<double>(host_ns) * m_factor / 1e3));
    if (cost < 1) cost = 1;
    if (m_out) *m_out << object.name << ' ' << selector << ' ' << cost << '\n';
    return cost;
}

void MeasuredCosts::Flush() {
    if (m_out) m_out->flush();
}

bool ReplayedCosts::Open(const std::string& path, std::string* error) {
    m_in.open(path);
    m_path = path;
    if (!m_in) {
        *error = "cannot read " + path;
        return false;
    }
    return true;
}

Micros ReplayedCosts::operator()(const ObjectInfo& object, Selector selector,
                                 std::int64_t host_ns) {
    if (!m_diverged) {
        std::string name;
        Selector recorded = 0;
        Micros cost = 0;
        ++m_line;
        if (m_in >> name >> recorded >> cost && name == object.name && recorded == selector) {
            return cost;
        }
        m_diverged = true;
        std::fprintf(stderr,
                     "aibo-robot: --cpu-replay: %s:%lu does not match this run (%s, selector "
                     "%u); measured costs from here on\n",
                     m_path.c_str(), m_line, object.name.c_str(), selector);
    }
    return m_fallback(object, selector, host_ns);
}

std::vector<CpuObjectStats> CpuObjectReport(const Kernel& kernel, Micros run_us) {
    std::vector<CpuObjectStats> out;
    for (OID oid : kernel.Objects()) {
        const ObjectInfo* info = kernel.Object(oid);
        if (info == nullptr || info->IsSystem()) continue;
        std::vector<Micros> costs = info->cpu.costs;
        std::sort(costs.begin(), costs.end());
        auto percentile = [&costs](double p) -> Micros {
            if (costs.empty()) return 0;
            std::size_t i =
                static_cast<std::size_t>(p * static_cast<double>(costs.size() - 1) + 0.5);
            return costs[i];
        };
        auto counter = [info](const char* name) -> unsigned long long {
            auto it = info->counters.find(name);
            return it == info->counters.end() ? 0 : it->second;
        };
        CpuObjectStats stats;
        stats.name = info->name;
        stats.handlers = static_cast<unsigned long long>(info->cpu.handled);
        stats.cpu_percent = run_us > 0 ? 100.0 * static_cast<double>(info->cpu.busy_us) /
                                             static_cast<double>(run_us)
                                       : 0.0;
        stats.p50_us = percentile(0.5);
        stats.p90_us = percentile(0.9);
        stats.p99_us = percentile(0.99);
        stats.max_us = costs.empty() ? 0 : costs.back();
        stats.images_skipped = counter("images skipped");
        stats.effector_underruns = counter("effector underruns");
        out.push_back(std::move(stats));
    }
    return out;
}

std::string CpuReport(const Kernel& kernel, Micros run_us, CpuModel model, double factor) {
    std::ostringstream out;
    char line[256];
    std::snprintf(line, sizeof(line),
                  "cpu report (--cpu %s, factor %g, %s s of virtual time; %lld ns of clock "
                  "reading taken off each handler)\n"
                  "%-22s %9s %7s %9s %9s %9s %9s %8s %10s\n",
                  CpuModelName(model), factor, SecondsText(run_us).c_str(),
                  static_cast<long long>(kernel.ClockOverheadNs()), "object", "handlers", "cpu%",
                  "p50_us", "p90_us", "p99_us", "max_us", "skipped", "underruns");
    out << line;
    double total_share = 0;
    for (const CpuObjectStats& o : CpuObjectReport(kernel, run_us)) {
        total_share += o.cpu_percent;
        std::snprintf(line, sizeof(line),
                      "%-22s %9llu %6.1f%% %9lld %9lld %9lld %9lld %8llu %10llu\n", o.name.c_str(),
                      o.handlers, o.cpu_percent, static_cast<long long>(o.p50_us),
                      static_cast<long long>(o.p90_us), static_cast<long long>(o.p99_us),
                      static_cast<long long>(o.max_us), o.images_skipped, o.effector_underruns);
        out << line;
    }
    std::snprintf(line, sizeof(line), "all objects: %.1f%% of one CPU%s\n", total_share,
                  total_share > 100.0 ? " (more than the robot has: each object is modelled on a "
                                        "CPU of its own, the robot would fall further behind)"
                                      : "");
    out << line;
    return out.str();
}

}  // namespace aperios
