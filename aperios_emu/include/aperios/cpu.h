// The robot's CPU: what a handler would have cost on the ERS-210's processor.
//
// With `aibo-robot --cpu MODEL` the kernel measures each handler of the tree's objects on the
// host (the thread's CPU time, so other processes on the PC do not count) and scales it by the
// model's factor: that is how long the object is busy in virtual time (kernel.h). The factors
// and what they assume are in docs/cpu.md. A run's costs can be written to a file and read
// back, so a measured run can be repeated exactly (--cpu-costs, --cpu-replay).
#pragma once

#include <cstdint>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "aperios/kernel.h"

namespace aperios {

enum class CpuModel {
    Fixed,    // no model: every message costs --message-cost (the default; deterministic)
    Host,     // the host's own CPU time, unscaled
    Ers210,   // the ERS-210's 192 MHz MIPS R4000-series core
    Ers210A,  // the ERS-210A's 384 MHz core
};

std::optional<CpuModel> ParseCpuModel(std::string_view name);
const char* CpuModelName(CpuModel model);
// How many times longer a handler takes on the model than on the host (docs/cpu.md).
double CpuFactor(CpuModel model);

// Scales the host's CPU time by `factor`, optionally writing every cost to a costs file.
class MeasuredCosts {
public:
    explicit MeasuredCosts(double factor) : m_factor(factor) {}
    // Writes one line per measured handler: object, selector, cost in microseconds.
    bool RecordTo(const std::string& path);
    Micros operator()(const ObjectInfo& object, Selector selector, std::int64_t host_ns);
    void Flush();

private:
    double m_factor;
    std::unique_ptr<std::ofstream> m_out;
};

// Plays a costs file back: the run takes each handler's cost from it, in order, so a measured
// run repeats message for message. A handler the file does not match (another tree, other
// options) is told once and costs its measured time from then on.
class ReplayedCosts {
public:
    ReplayedCosts(double fallback_factor) : m_fallback(fallback_factor) {}
    bool Open(const std::string& path, std::string* error);
    Micros operator()(const ObjectInfo& object, Selector selector, std::int64_t host_ns);
    bool Diverged() const { return m_diverged; }

private:
    MeasuredCosts m_fallback;
    std::ifstream m_in;
    std::string m_path;
    unsigned long m_line = 0;
    bool m_diverged = false;
};

// One object's line of the report.
struct CpuObjectStats {
    std::string name;
    unsigned long long handlers = 0;  // handlers measured
    double cpu_percent = 0.0;         // their cost against run_us, in % of one CPU
    Micros p50_us = 0, p90_us = 0, p99_us = 0, max_us = 0;  // their costs' percentiles
    unsigned long long images_skipped = 0;
    unsigned long long effector_underruns = 0;
};

// The report's lines for the tree's objects (not the emulator's own), in the kernel's order,
// over run_us of virtual time. Also what a robot in a match sends the world (world_link.h).
std::vector<CpuObjectStats> CpuObjectReport(const Kernel& kernel, Micros run_us);

// The report at the end of a run: per object, its share of the run's time, its handlers'
// cost percentiles, and the counts the virtual robot kept (images skipped, underruns).
std::string CpuReport(const Kernel& kernel, Micros run_us, CpuModel model, double factor);

}  // namespace aperios
