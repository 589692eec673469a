// The runner: boot, wire, run, shut down.
#include "aperios/runner.h"

#include <OPENR/OPENRMessages.h>
#include <signal.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <thread>

#include "aperios/config.h"
#include "aperios/crash.h"
#include "aperios/loader.h"
#include "aperios/ms_path.h"

namespace aperios {

namespace {

volatile sig_atomic_t g_interrupted = 0;

struct Connection {
    OServiceEntry subject;
    OServiceEntry observer;
    std::string subject_name;
};

bool SameIgnoringCase(const std::string& a, const std::string& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i) {
        if (std::toupper(static_cast<unsigned char>(a[i])) !=
            std::toupper(static_cast<unsigned char>(b[i]))) {
            return false;
        }
    }
    return true;
}

// Objects the robot's system provides; a tree that connects to one needs it.
bool IsSonySystemObject(const std::string& object) {
    static const char* const SYSTEM[] = {"OVirtualRobotComm", "OVirtualRobotAudioComm",
                                         "TCPGateway", "ANT", "IPStack"};
    for (const char* name : SYSTEM) {
        if (object == name) return true;
    }
    return false;
}

const char* HookName(Selector hook) {
    static const char* const NAMES[] = {"DoInit", "DoStart", "DoStop", "DoDestroy"};
    return hook < 4 ? NAMES[hook] : "hook";
}

}  // namespace

void Runner::Interrupt() {
    g_interrupted = 1;
    Watchdog::NoteInterrupt();
}
bool Runner::Interrupted() { return g_interrupted != 0; }

Runner::Runner(RunnerOptions options)
    : m_options(std::move(options)), m_kernel(KernelOptions{m_options.message_cost, m_options.schedule_seed, m_options.group_ties}) {
    SetActiveKernel(&m_kernel);
}

Runner::~Runner() {
    if (ActiveKernel() == &m_kernel) SetActiveKernel(nullptr);
    SetProcessMsRoot(std::nullopt);
}

void Runner::Error(const std::string& message) {
    std::fprintf(stderr, "%s\n", message.c_str());
    ++m_error_count;
}

OStatus Runner::CallHook(OID oid, Selector hook, OReason reason) {
    OReasonMessage msg(reason);
    OStatusMessage reply(oSUCCESS);
    m_kernel.Call(oid, hook, &msg, sizeof(msg), &reply, sizeof(reply));
    if (reply.status != oSUCCESS) {
        const ObjectInfo* info = m_kernel.Object(oid);
        std::fprintf(stderr, "aibo-robot: %s: %s returned status %u\n",
                     info ? info->name.c_str() : "?", HookName(hook), reply.status);
    }
    return reply.status;
}

// Each hook runs to completion, object by object in OBJECT.CFG order; what
// the objects send meanwhile waits for the scheduler.
void Runner::HookAll(Selector hook, OReason reason) {
    for (OID oid : m_objects) CallHook(oid, hook, reason);
}

int Runner::BootFailed() {
    std::fprintf(stderr, "aibo-robot: %d error(s); no object was started\n", m_error_count);
    return EXIT_BAD_INPUT;
}

int Runner::Boot() {
    m_watchdog = std::make_unique<Watchdog>(m_kernel, m_options.watchdog);
    if (!m_options.trace_file.empty()) {
        m_trace = std::make_unique<std::ofstream>(m_options.trace_file);
        if (!*m_trace) {
            std::fprintf(stderr, "aibo-robot: cannot write trace %s\n",
                         m_options.trace_file.c_str());
            return EXIT_BAD_INPUT;
        }
        std::ofstream* out = m_trace.get();
        m_kernel.SetTraceSink(
            [out](std::string_view line) { out->write(line.data(), line.size()); });
    }

    // Accept the MS folder itself, or a folder holding MS/.
    m_ms_root = m_options.ms_dir;
    std::error_code root_ec;
    if (!std::filesystem::is_directory(m_ms_root / "OPEN-R", root_ec) &&
        std::filesystem::is_directory(m_ms_root / "MS" / "OPEN-R", root_ec)) {
        m_ms_root /= "MS";
    }
    SetProcessMsRoot(m_ms_root);
    MsPath ms(m_ms_root);
    // Found now: a crash has no time to look for it.
    if (auto emon_log = ms.ResolveForCreate("/MS/OPEN-R/EMON.LOG")) SetEmonLogFile(*emon_log);

    auto conf = [&](const char* name) {
        return ms.Resolve(std::string("/MS/OPEN-R/MW/CONF/") + name);
    };
    std::optional<std::filesystem::path> object_cfg = conf("OBJECT.CFG");
    if (!object_cfg) {
        Error((m_ms_root / "OPEN-R/MW/CONF/OBJECT.CFG").string() + ": error: not found (is " +
              m_options.ms_dir.string() + " a memory-stick tree?)");
        return BootFailed();
    }

    auto read = [](const std::filesystem::path& path) { return ReadTextFile(path).value_or(""); };
    Parsed<ObjectCfgEntry> objects =
        ParseObjectCfg(read(*object_cfg), object_cfg->string(), m_options.design);
    for (const Diagnostic& d : objects.errors) Error(d.ToString());

    Parsed<ConnectEntry> connects;
    if (auto connect_cfg = conf("CONNECT.CFG")) {
        connects = ParseConnectCfg(read(*connect_cfg), connect_cfg->string(), m_options.design);
        for (const Diagnostic& d : connects.errors) Error(d.ToString());
    }

    std::map<std::string, std::string> design_db;
    if (auto design_cfg = conf("DESIGNDB.CFG")) {
        Parsed<DesignEntry> designs =
            ParseDesignDb(read(*design_cfg), design_cfg->string(), m_options.design);
        for (const Diagnostic& d : designs.errors) Error(d.ToString());
        for (const DesignEntry& e : designs.entries) {
            std::optional<std::filesystem::path> file = ms.Resolve(e.path);
            std::error_code ec;
            if (!file) {
                std::fprintf(stderr, "%s:%d: warning: %s is not on the memory stick\n",
                             design_cfg->string().c_str(), e.line, e.path.c_str());
            } else if (!std::filesystem::is_regular_file(*file, ec)) {
                // A folder, a FIFO or a device (/dev/zero) would throw or block in the
                // object's FindDesignData; a memory stick holds only files.
                Error(design_cfg->string() + ":" + std::to_string(e.line) + ": error: " + e.path +
                      " is not a regular file");
            }
            design_db[e.keyword] = e.path;
        }
    }
    m_kernel.SetDesignDb(design_db);
    m_kernel.SetRobotDesign(m_options.design);

    // The system objects the emulator provides are not loaded from the stick.
    auto provided = [this](const ObjectCfgEntry& e) {
        for (const std::string& f : m_options.system_files) {
            if (SameIgnoringCase(f, e.path)) return true;
        }
        return false;
    };
    objects.entries.erase(
        std::remove_if(objects.entries.begin(), objects.entries.end(), provided),
        objects.entries.end());

    // Every object file must be there before any is loaded.
    std::vector<std::filesystem::path> files;
    for (const ObjectCfgEntry& e : objects.entries) {
        std::optional<std::filesystem::path> file = ms.Resolve(e.path);
        std::error_code ec;  // a symbolic link loop is no file, not an exception
        if (!file || !std::filesystem::is_regular_file(*file, ec)) {
            Error(object_cfg->string() + ":" + std::to_string(e.line) + ": error: object file " +
                  e.path + " not found in " + m_ms_root.string());
        }
        files.push_back(file.value_or(std::filesystem::path()));
    }
    if (m_error_count > 0) return BootFailed();

    for (size_t i = 0; i < objects.entries.size(); ++i) {
        LoadResult loaded = LoadObject(m_kernel, files[i], objects.entries[i].path);
        if (!loaded.ok) {
            Error(object_cfg->string() + ":" + std::to_string(objects.entries[i].line) +
                  ": error: " + objects.entries[i].path + ": " + loaded.error);
            continue;
        }
        m_objects.push_back(loaded.oid);
    }
    if (m_error_count > 0) return BootFailed();
    if (m_options.install_system_objects) {
        for (OID oid : m_options.install_system_objects(m_kernel)) m_objects.push_back(oid);
    }

    HookAll(oentryINIT, oreasonBOOT);

    // The wiring is checked against what the objects registered in DoInit.
    std::vector<std::string> services = m_kernel.ServiceNames();
    auto find = [&](const ServiceName& name, const ConnectEntry& e,
                    const std::string& file) -> std::optional<OServiceEntry> {
        std::string full = name.ToString();
        std::optional<OServiceEntry> entry = m_kernel.FindService(full);
        if (!entry) {
            std::string hint;
            if (name.object == "TCPGateway") {
                hint = " (TCPGateway's services are the lines of MS/OPEN-R/MW/CONF/ROBOTGW.CFG "
                       "or HOSTGW.CFG)";
            } else if (IsSonySystemObject(name.object)) {
                hint = " (a service of Sony's system object " + name.object + ", not emulated yet)";
            } else if (std::string closest = ClosestName(full, services); !closest.empty()) {
                hint = " (did you mean " + closest + "?)";
            }
            Error(file + ":" + std::to_string(e.line) + ": error: no object registers service " +
                  full + hint);
        }
        return entry;
    };
    std::string connect_file =
        conf("CONNECT.CFG").value_or(m_ms_root / "OPEN-R/MW/CONF/CONNECT.CFG").string();
    std::vector<Connection> connections;
    for (const ConnectEntry& e : connects.entries) {
        std::optional<OServiceEntry> subject = find(e.subject, e, connect_file);
        std::optional<OServiceEntry> observer = find(e.observer, e, connect_file);
        if (subject && observer) {
            connections.push_back(Connection{*subject, *observer, e.subject.ToString()});
        }
    }
    // Remote Processing's rule: each subject-observer connection through the
    // TCPGateway has its own line and TCP connection (ObjectComm-multi's
    // RP2-BAD and RP3-BAD break it).
    std::map<std::string, int> gateway_uses;
    for (const ConnectEntry& e : connects.entries) {
        for (const ServiceName* name : {&e.subject, &e.observer}) {
            if (name->object != "TCPGateway") continue;
            if (++gateway_uses[name->ToString()] == 2) {
                Error(connect_file + ":" + std::to_string(e.line) + ": error: " +
                      name->ToString() +
                      " is connected a second time; each subject-observer connection must "
                      "have its own TCP connection (a TCPGateway service of its own)");
            }
        }
    }
    if (m_error_count > 0) return BootFailed();

    for (const Connection& c : connections) {
        OConnectMessage msg(oconnectcmdCONNECT);
        msg.entry = c.subject;
        std::snprintf(msg.subName, sizeof(msg.subName), "%s", c.subject_name.c_str());
        m_kernel.Call(c.observer.oid, c.observer.selector, &msg, sizeof(msg), nullptr, 0);
    }
    // What the connections sent (a system observer's first ready) arrives
    // before DoStart, as on the robot: Sony's SoundPlay ignores a ready that
    // comes before its DoStart and would find no free buffer in one after it.
    const std::size_t CONNECT_MESSAGES = 1000;
    m_kernel.Drain(CONNECT_MESSAGES);
    return 0;
}

int Runner::Run() {
    struct sigaction sa {};
    sa.sa_handler = [](int) { Interrupt(); };
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);

    Start();

    const Micros end = m_options.duration_s ? static_cast<Micros>(*m_options.duration_s * 1e6)
                                            : std::numeric_limits<Micros>::max();
    const auto wall_start = std::chrono::steady_clock::now();
    // Waits up to dt of wall time: for host I/O if there is a poll, else asleep.
    auto wait = [this](Micros dt) {
        if (m_options.poll_io) {
            m_options.poll_io(dt);
        } else {
            std::this_thread::sleep_for(std::chrono::microseconds(dt));
        }
    };
    // Between messages, host I/O is looked at once per virtual millisecond.
    const Micros POLL_INTERVAL = 1000;
    Micros last_poll = m_kernel.Now();
    while (!g_interrupted && !m_kernel.StopRequested()) {
        if (m_options.poll_io && m_kernel.Now() - last_poll >= POLL_INTERVAL) {
            m_options.poll_io(0);
            last_poll = m_kernel.Now();
        }
        std::optional<Micros> next = m_kernel.NextDue();
        if (!next || *next > end) {
            if (m_options.duration_s) {
                m_kernel.RunUntil(end);
                break;
            }
            // Nothing will ever happen again: idle, as the robot would, until told to stop.
            wait(20000);
            continue;
        }
        if (m_options.realtime) {
            auto wall = std::chrono::steady_clock::now() - wall_start;
            Micros ahead =
                *next - std::chrono::duration_cast<std::chrono::microseconds>(wall).count();
            if (ahead > 0) {
                wait(ahead < 20000 ? ahead : 20000);
                continue;
            }
        }
        m_kernel.DispatchOne(end);
    }
    m_kernel.ClearStop();
    Shutdown();
    return 0;
}

void Runner::Start() { HookAll(oentrySTART, oreasonBOOT); }

void Runner::Shutdown() {
    // Never wait on objects that keep talking.
    const std::size_t SHUTDOWN_MESSAGES = 1000;
    // Nothing reaches an object after its DoStop: what it was sent before, or is sent by the
    // objects stopping after it, is dropped.
    for (OID oid : m_objects) {
        CallHook(oid, oentrySTOP, oreasonSHUTDOWN);
        m_kernel.MarkStopped(oid);
    }
    m_kernel.Drain(SHUTDOWN_MESSAGES);
    HookAll(oentryDESTROY, oreasonSHUTDOWN);
    m_kernel.Drain(SHUTDOWN_MESSAGES);
    if (m_trace) m_trace->flush();
}

}  // namespace aperios
