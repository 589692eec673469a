// The runner: boots a memory-stick tree the way the robot's system does.
//
// Boot reads OBJECT.CFG, CONNECT.CFG and DESIGNDB.CFG, loads every object, runs
// DoInit on all of them, checks the wiring against the services they
// registered, and connects subjects to observers. Any bad input (a missing
// object file, a malformed line, an unknown service, a data-name mismatch, a
// duplicate object) is reported as FILE:LINE: error: ... and Boot fails before
// any object is started. Run then calls DoStart on all objects, dispatches
// messages in virtual time until the duration is over, SIGINT arrives or an
// object asks for shutdown, and ends with DoStop and DoDestroy on all objects.
#pragma once

#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aperios/kernel.h"
#include "aperios/watchdog.h"

namespace aperios {

constexpr int EXIT_BAD_INPUT = 2;

struct RunnerOptions {
    std::filesystem::path ms_dir;      // the folder that stands for /MS
    std::optional<double> duration_s;  // virtual seconds; none: until SIGINT
    std::string design = "ERS-210";    // selects [ERS-210] sections
    bool realtime = false;             // pace virtual time to the wall clock
    Micros message_cost = KernelOptions().message_cost;
    std::uint64_t schedule_seed = 0;  // KernelOptions::schedule_seed
    bool group_ties = false;          // KernelOptions::group_ties
    std::string trace_file;  // one line per dispatch, if set
    // Adds the robot's system objects (OVirtualRobotComm, ...) to the kernel
    // once the tree's objects are loaded; they get the lifecycle hooks after
    // the tree's objects, and their services can be connected to.
    std::function<std::vector<OID>(Kernel&)> install_system_objects;
    // OBJECT.CFG paths of Sony's system objects that the emulator provides
    // itself (e.g. /MS/OPEN-R/SYSTEM/OBJS/TCPGW.BIN): such a line is not
    // loaded, whether the file is on the stick or not. Matched ignoring case.
    std::vector<std::string> system_files;
    // Host I/O (the network stack's sockets): called between messages with 0,
    // and, where the runner would sleep, with the wall time it may wait.
    std::function<void(Micros max_wait)> poll_io;
    // How long one entry may run before the run ends with its report (watchdog.h).
    WatchdogOptions watchdog;
};

class Runner {
public:
    explicit Runner(RunnerOptions options);
    ~Runner();

    // 0 on success, EXIT_BAD_INPUT with the errors printed on stderr.
    int Boot();
    // Starts the objects, runs them, and shuts them down; returns the
    // process exit status.
    int Run();
    // The parts of Run, for callers that pump the kernel themselves:
    // DoStart on every object, and DoStop then DoDestroy on every object.
    void Start();
    void Shutdown();

    Kernel& kernel() { return m_kernel; }

    // Makes Run end cleanly, as SIGINT does; safe to call from a signal handler.
    static void Interrupt();
    // Whether SIGINT, SIGTERM or Interrupt() asked the run to end.
    static bool Interrupted();

private:
    void Error(const std::string& message);
    int BootFailed();
    OStatus CallHook(OID oid, Selector hook, OReason reason);
    void HookAll(Selector hook, OReason reason);

    RunnerOptions m_options;
    Kernel m_kernel;
    std::filesystem::path m_ms_root;
    std::vector<OID> m_objects;
    std::unique_ptr<std::ofstream> m_trace;
    // From Boot on: the objects' constructors, every hook and every entry are watched.
    std::unique_ptr<Watchdog> m_watchdog;
    int m_error_count = 0;
};

}  // namespace aperios
