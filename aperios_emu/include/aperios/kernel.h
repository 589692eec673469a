// The Aperios kernel as the emulator runs it: objects, their entry tables,
// messages between them, and virtual time.
//
// Every object is single-threaded and runs one message to completion, as on
// the robot. The kernel runs every object on one thread, taking messages in a
// fixed order (time, then the order they were sent), so the same tree with the
// same inputs gives the same run. Time is virtual: it advances by a fixed cost
// per dispatched message and jumps to the next timed event when nothing else
// is due, so a run is as fast as the host allows and repeatable.
//
// With a cost source (SetCostSource, aibo-robot --cpu) each object has its own
// time instead: a handler's cost makes its object busy for that long, what it
// sends leaves when it ends, and messages that reach it meanwhile wait. With a
// schedule seed, messages the OPEN-R rules leave unordered (ready at the same
// time, from different objects or of different services) are taken in an
// order a seeded generator picks.
//
// The mCOOP C API (Send, Call, GetSystemTime, ...) that robot objects call acts
// on the process's active kernel (SetActiveKernel); tests may make their own
// kernel, activate it, and pump it by hand.
#pragma once

#include <MCOOP.h>
#include <OPENR/OPENR.h>

#include <atomic>
#include <cstdint>
#include <cstddef>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <queue>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace aperios {

// Virtual time in microseconds since boot.
using Micros = std::int64_t;

// An object's entry: Aperios passes the message as the only argument.
using EntryFn = void (*)(void*);

struct KernelOptions {
    // Virtual time one dispatched message costs. Without a cost, two objects
    // that answer each other at once would stop the clock.
    Micros message_cost = 10;
    // 0: today's order. Else messages due at the same time that the rules leave
    // unordered are taken in an order drawn from this seed (SetScheduleSeed).
    std::uint64_t schedule_seed = 0;
    // The messages due at one time that are queued when the first of them is taken (a
    // group) are all delivered at that time; the clock moves on by their fixed costs once
    // the group is done. So the order a seed picks changes no time a handler reads. On
    // with any schedule seed; aibo-robot --schedule-seed 0 sets it for seed 0's order.
    bool group_ties = false;
};

// What one handler of an object cost the robot, in virtual microseconds, given the host's CPU
// time for it (CLOCK_THREAD_CPUTIME_ID, nanoseconds). See aperios/cpu.h.
struct ObjectInfo;
using CostSource = std::function<Micros(const ObjectInfo& object, Selector selector,
                                        std::int64_t host_ns)>;

// What an object cost over a run with a cost source (the --cpu report).
struct CpuStats {
    std::uint64_t handled = 0;    // measured handlers
    Micros busy_us = 0;           // their costs added up
    std::vector<Micros> costs;    // each handler's cost, in order
};

// One entry of an object: the function, and its name for traces and reports.
struct EntryPoint {
    EntryFn fn = nullptr;
    std::string name;
};

// The file of an object the emulator provides itself rather than loads from the stick.
inline constexpr const char* SYSTEM_OBJECT_FILE = "<system>";

// One object the kernel can deliver messages to.
struct ObjectInfo {
    OID oid;
    std::string name;   // for people: the .ocf name, else the file's stem
    std::string file;   // where it came from: its OBJECT.CFG path, or SYSTEM_OBJECT_FILE
    std::string image;  // the path the loader opened it under (for backtraces)
    std::unordered_map<Selector, EntryPoint> entries;
    // Set once its DoStop has run: no queued message or time event reaches it any more (they
    // are dropped), and a Call to it fails with sINVALIDOID, but for its DoDestroy.
    bool stopped = false;
    // With a cost source: the time its running handler ends; what reaches it before waits.
    Micros busy_until = 0;
    CpuStats cpu;
    // Named counts the virtual robot keeps per object ("images skipped", "effector underruns").
    std::map<std::string, std::uint64_t> counters;
    // The emulator's own objects (OVirtualRobotComm, IPStack, ...): their entries run the
    // host's code, under the host's floating-point mode (aperios/fpu.h).
    bool IsSystem() const { return file == SYSTEM_OBJECT_FILE; }
};

class Kernel {
public:
    explicit Kernel(KernelOptions options = {});
    ~Kernel();
    Kernel(const Kernel&) = delete;
    Kernel& operator=(const Kernel&) = delete;

    // --- objects
    OID AddObject(std::string name, std::string file);
    void SetEntry(OID oid, Selector selector, EntryFn fn, std::string name);
    void RenameObject(OID oid, std::string name);
    ObjectInfo* Object(OID oid);
    const ObjectInfo* Object(OID oid) const;
    std::vector<OID> Objects() const;
    // The first object of that name (what mCOOP's Find looks up, e.g. "IPStack").
    std::optional<OID> FindObject(std::string_view name) const;

    // --- messages. Send queues; Call runs the callee's entry at once and
    // returns what it passed to Reply().
    sError Send(OID dest, Selector selector, const void* msg, size_t size);
    sError Call(OID dest, Selector selector, const void* msg, size_t size, void* reply,
                size_t reply_size);
    sError Reply(const void* msg, size_t size);

    // --- time
    Micros Now() const { return m_now; }
    // Schedules msg for dest after delay, then every period (0: once).
    // Returns the event's ID, never 0.
    longword SetTimeEvent(Micros delay, Micros period, OID dest, Selector selector, const void* msg,
                          size_t size);
    bool CancelEvent(longword event_id);
    // Blocks the running object, and with it the whole (single-threaded) robot.
    void Advance(Micros dt) { m_now += dt; }

    // --- scheduling
    // Measures each handler of the tree's objects (not the emulator's) and makes its object
    // busy for what `cost` says it cost; null: the fixed message cost, as before.
    // The clock's own cost (what two reads back to back measure at least) is taken off each
    // measurement: on a virtual machine one read is a system call of a microsecond or more,
    // which would make every handler cost a robot's hundred microseconds more.
    void SetCostSource(CostSource cost);
    std::int64_t ClockOverheadNs() const { return m_clock_overhead_ns; }
    bool HasCostSource() const { return static_cast<bool>(m_cost); }
    void SetScheduleSeed(std::uint64_t seed) {
        m_options.schedule_seed = seed;
        m_rng = seed;
    }
    bool GroupsTies() const { return m_options.group_ties || m_options.schedule_seed != 0; }
    // Adds one to an object's named counter (ObjectInfo::counters).
    void Count(OID oid, const std::string& what, std::uint64_t n = 1) {
        if (ObjectInfo* info = Object(oid)) info->counters[what] += n;
    }
    // Runs the next message due at or before horizon; false if there is none.
    bool DispatchOne(Micros horizon);
    // Runs every message due at or before horizon; then, if horizon is past
    // the clock, moves the clock there. Stops early on RequestStop().
    std::size_t RunUntil(Micros horizon);
    // Runs the messages already sent, and those they send in turn, up to
    // limit messages (two objects may answer each other for ever); timed
    // events wait, even those already due. The runner drains at shutdown,
    // when no event may fire any more.
    std::size_t Drain(std::size_t limit = SIZE_MAX);
    // Marks the object stopped (ObjectInfo::stopped): what is queued for it, or sent or
    // timed for it later, is dropped instead of delivered.
    void MarkStopped(OID oid);
    // The due time of the next message or event, if there is one.
    std::optional<Micros> NextDue() const;
    void RequestStop() { m_stop_requested = true; }
    void ClearStop() { m_stop_requested = false; }
    bool StopRequested() const { return m_stop_requested; }

    // --- the running object and entry (the loader sets the object while an
    // object's global constructors run, so WhoAmI works there too)
    OID Current() const { return m_current; }
    void SetCurrent(OID oid, const char* entry_name = "") {
        m_current = oid;
        m_current_entry = entry_name;
    }
    const ObjectInfo* CurrentObject() const { return Object(m_current); }
    const char* CurrentEntryName() const { return m_current_entry; }
    // 0 while no entry runs, else a number that changes with every entry begun (a nested
    // Call's included). Safe to read from any thread: the watchdog polls it.
    std::uint64_t RunningEntry() const { return m_running_entry.load(std::memory_order_relaxed); }

    // --- the service registry behind RegisterServiceEntry and CONNECT.CFG
    OStatus RegisterService(const std::string& name, const OServiceEntry& entry);
    std::optional<OServiceEntry> FindService(const std::string& name) const;
    std::vector<std::string> ServiceNames() const;

    // --- the design database (DESIGNDB.CFG): keyword to robot path
    void SetDesignDb(std::map<std::string, std::string> keyword_to_path) {
        m_design_db = std::move(keyword_to_path);
    }
    std::optional<std::string> DesignDataPath(const std::string& keyword) const {
        auto it = m_design_db.find(keyword);
        if (it == m_design_db.end()) return std::nullopt;
        return it->second;
    }
    // The robot design the run boots as (aibo-robot --design; OPENR::GetRobotDesign).
    void SetRobotDesign(std::string design) { m_robot_design = std::move(design); }
    const std::string& RobotDesign() const { return m_robot_design; }

    // --- the robot's console (OSYSPRINT, OSYSLOG): stdout unless redirected
    void ConsoleWrite(std::string_view text);
    void SetConsole(std::function<void(std::string_view)> sink) { m_console = std::move(sink); }

    // --- shared memory regions (NewSharedMemoryRegion)
    MemoryRegionID NewRegion(size_t size, void** base);
    bool DeleteRegion(MemoryRegionID id);
    void* RegionBase(MemoryRegionID id) const;

    // --- trace: a hash of every dispatch (time, object, entry, size) and of
    // the console output; equal hashes mean equal runs.
    std::uint64_t TraceHash() const { return m_trace_hash; }
    std::uint64_t DispatchCount() const { return m_dispatch_count; }
    // What the robot said, whatever order unordered messages took: each object's console
    // output, hashed per object (and whatever else NoteOutcome is told, per stream). The
    // effector's outputs are left out: a notify and a ready of one frame may shift a command
    // by a vector either way (the sample Chaser's), which is no bug.
    std::uint64_t OutcomeHash() const;
    void NoteOutcome(std::uint64_t stream, const void* data, size_t size);
    // Each object's part of the outcome, by object name (those that wrote to the console).
    std::map<std::string, std::uint64_t> OutcomeByObject() const;
    // Writes one line per dispatch: time, object, entry, message size.
    void SetTraceSink(std::function<void(std::string_view)> sink) { m_trace = std::move(sink); }

private:
    struct Message {
        Micros due = 0;
        OID dest;
        OID from;  // who sent it (OID() for timed events and the runner)
        Selector selector = 0;
        std::uint32_t size = 0;
        std::vector<std::uint8_t> heap;  // only for messages larger than inline
        alignas(16) std::uint8_t inline_data[512];
        void* Data() { return heap.empty() ? inline_data : heap.data(); }
    };
    struct TimedEvent {
        OID dest;
        Selector selector;
        Micros period;
        std::vector<std::uint8_t> payload;
    };
    struct HeapItem {
        Micros due;
        std::uint64_t seq;
        longword id;
        bool operator>(const HeapItem& o) const { return due != o.due ? due > o.due : seq > o.seq; }
    };

    struct LaterItem {
        Micros due;
        std::uint64_t seq;
        Message* message;
        bool operator>(const LaterItem& o) const {
            return due != o.due ? due > o.due : seq > o.seq;
        }
    };

    Message* NewMessage(OID dest, Selector selector, const void* msg, size_t size, Micros due);
    // The next message to take from m_ready: the first, or with a schedule seed one of those
    // the rules leave unordered with it.
    std::deque<Message*>::iterator PickReady();
    void DispatchMeasured(Message* m, ObjectInfo* info);
    std::optional<Micros> NextLater() const;
    void ReleaseMessage(Message* m);
    void ReleaseDueEvents(Micros horizon);
    bool IsStopped(OID oid) const;
    void Dispatch(OID dest, Selector selector, void* data, size_t size, bool advance = true);
    void HashBytes(const void* data, size_t size);
    void HashWord(std::uint64_t word);

    KernelOptions m_options;
    Micros m_now = 0;
    std::vector<std::unique_ptr<ObjectInfo>> m_objects;
    std::deque<Message*> m_ready;
    std::vector<Message*> m_free;
    // Cancelled events stay in the heap until they reach the top; NextDue
    // drops them there, hence mutable.
    mutable std::priority_queue<HeapItem, std::vector<HeapItem>, std::greater<HeapItem>> m_timed;
    std::unordered_map<longword, TimedEvent> m_events;
    longword m_next_event_id = 1;
    // Messages sent by busy objects' handlers, and messages waiting for busy objects: each
    // leaves at its due time, in order with the timed events (one sequence for both).
    std::priority_queue<LaterItem, std::vector<LaterItem>, std::greater<LaterItem>> m_later;
    CostSource m_cost;
    std::int64_t m_clock_overhead_ns = 0;
    bool m_measuring = false;
    std::vector<Message*> m_held;  // sent by the handler being measured
    std::uint64_t m_rng = 0;
    // The group being delivered (KernelOptions::group_ties): how many of it are left at the
    // front of m_ready, its time, and where the clock goes when it is done.
    std::size_t m_group_left = 0;
    Micros m_group_time = 0;
    Micros m_group_end = 0;
    std::map<std::uint64_t, std::uint64_t> m_outcome;
    std::uint64_t m_seq = 0;

    OID m_current;
    const char* m_current_entry = "";
    void* m_reply_buffer = nullptr;
    size_t m_reply_size = 0;
    bool m_reply_given = false;
    int m_call_depth = 0;
    bool m_stop_requested = false;
    std::atomic<std::uint64_t> m_running_entry{0};
    std::uint64_t m_entry_serial = 0;

    std::set<std::pair<std::size_t, Selector>> m_reported_missing;  // logged once each
    std::map<std::string, OServiceEntry> m_services;
    std::map<std::string, std::string> m_design_db;
    std::string m_robot_design = "ERS-210";
    std::map<MemoryRegionID, std::unique_ptr<std::uint8_t[]>> m_regions;
    MemoryRegionID m_next_region = 1;

    std::function<void(std::string_view)> m_console;
    std::function<void(std::string_view)> m_trace;
    std::uint64_t m_trace_hash = 1469598103934665603ULL;
    std::uint64_t m_dispatch_count = 0;
};

// Virtual time as every trace writes it: seconds with six decimals ("1.000010").
std::string SecondsText(Micros t);

// The kernel the mCOOP API acts on; null until one is activated.
Kernel* ActiveKernel();
void SetActiveKernel(Kernel* kernel);

// The first OID the kernel hands out; the robot's are of this form too.
constexpr std::uintptr_t FIRST_OID = 0x80000040;

}  // namespace aperios
