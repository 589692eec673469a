// What a robot run with --cpu tells the world about its CPU (docs/cpu.md): the CpuReport
// message of the wire protocol (protocol.h) and what the monitor shows of it (monitor.h).
// Plain values, apart from the codec, so that the monitor needs no part of the protocol.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace world {

// The most objects a CpuReport lists (a tree's OBJECT.CFG names a few dozen at most).
constexpr size_t MAX_CPU_REPORT_OBJECTS = 256;

// One object's line of a CpuReport: what `aibo-robot --cpu` prints at the end of a run.
struct CpuObjectLine {
    std::string object;        // its name in OBJECT.CFG's tree (MAX_NAME_LENGTH)
    uint64_t handlers = 0;     // handlers measured
    double cpu_percent = 0.0;  // their cost against the virtual time so far, in % of one CPU
    // Their costs on the modelled CPU (microseconds): median, 90th, 99th percentile, largest.
    uint64_t p50_us = 0, p90_us = 0, p99_us = 0, max_us = 0;
    uint64_t images_skipped = 0;      // images it was too busy for
    uint64_t effector_underruns = 0;  // 8 ms frames its effector buffers were dry
};

// Robot to world, once a virtual second and at the end of the run (--cpu only).
struct CpuReport {
    uint32_t tick = 0;       // the tick whose RobotTick follows (the end: the last one sent)
    std::string model;       // "ers210", "ers210a" or "host" (MAX_NAME_LENGTH)
    double factor = 1.0;     // host CPU time to the model's, above 0
    double virtual_s = 0.0;  // the robot's virtual time the report covers
    bool last = false;       // the run's last report
    std::vector<CpuObjectLine> objects;
};

}  // namespace world
