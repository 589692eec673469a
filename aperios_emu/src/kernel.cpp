// The kernel: object table, message queue, timed events and virtual time.
#include "aperios/kernel.h"

#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <cstdint>
#include <ctime>
#include <set>
#include <tuple>

#include "aperios/fpu.h"

namespace aperios {

namespace {

Kernel* g_active_kernel = nullptr;

std::size_t OidIndex(OID oid) {
    return reinterpret_cast<std::uintptr_t>(oid.GetAddress()) - FIRST_OID;
}

}  // namespace

std::string SecondsText(Micros t) {
    char text[32];
    std::snprintf(text, sizeof(text), "%" PRId64 ".%06" PRId64, t / 1000000, t % 1000000);
    return text;
}

Kernel* ActiveKernel() { return g_active_kernel; }
void SetActiveKernel(Kernel* kernel) { g_active_kernel = kernel; }

Kernel::Kernel(KernelOptions options) : m_options(options), m_rng(options.schedule_seed) {
    m_console = [](std::string_view text) {
        std::fwrite(text.data(), 1, text.size(), stdout);
        std::fflush(stdout);
    };
}

Kernel::~Kernel() {
    for (Message* m : m_ready) delete m;
    for (Message* m : m_held) delete m;
    while (!m_later.empty()) {
        delete m_later.top().message;
        m_later.pop();
    }
    for (Message* m : m_free) delete m;
    if (g_active_kernel == this) g_active_kernel = nullptr;
}

OID Kernel::AddObject(std::string name, std::string file) {
    auto info = std::make_unique<ObjectInfo>();
    info->oid = OID(reinterpret_cast<void*>(FIRST_OID + m_objects.size()));
    info->name = std::move(name);
    info->file = std::move(file);
    OID oid = info->oid;
    m_objects.push_back(std::move(info));
    return oid;
}

void Kernel::SetEntry(OID oid, Selector selector, EntryFn fn, std::string name) {
    ObjectInfo* info = Object(oid);
    if (info == nullptr) return;
    info->entries[selector] = EntryPoint{fn, std::move(name)};
}

void Kernel::RenameObject(OID oid, std::string name) {
    if (ObjectInfo* info = Object(oid)) info->name = std::move(name);
}

ObjectInfo* Kernel::Object(OID oid) {
    std::size_t index = OidIndex(oid);
    return index < m_objects.size() ? m_objects[index].get() : nullptr;
}

const ObjectInfo* Kernel::Object(OID oid) const {
    std::size_t index = OidIndex(oid);
    return index < m_objects.size() ? m_objects[index].get() : nullptr;
}

std::vector<OID> Kernel::Objects() const {
    std::vector<OID> oids;
    for (const auto& info : m_objects) oids.push_back(info->oid);
    return oids;
}

std::optional<OID> Kernel::FindObject(std::string_view name) const {
    for (const auto& info : m_objects) {
        if (info->name == name) return info->oid;
    }
    return std::nullopt;
}

Kernel::Message* Kernel::NewMessage(OID dest, Selector selector, const void* msg, size_t size,
                                    Micros due) {
    Message* m;
    if (m_free.empty()) {
        m = new Message;
    } else {
        m = m_free.back();
        m_free.pop_back();
    }
    m->due = due;
    m->dest = dest;
    m->from = m_current;
    m->selector = selector;
    m->size = static_cast<std::uint32_t>(size);
    if (size > sizeof(m->inline_data)) {
        m->heap.assign(static_cast<const std::uint8_t*>(msg),
                       static_cast<const std::uint8_t*>(msg) + size);
    } else {
        m->heap.clear();
        if (size > 0) std::memcpy(m->inline_data, msg, size);
    }
    return m;
}

void Kernel::ReleaseMessage(Message* m) {
    if (!m->heap.empty()) std::vector<std::uint8_t>().swap(m->heap);
    m_free.push_back(m);
}

sError Kernel::Send(OID dest, Selector selector, const void* msg, size_t size) {
    if (Object(dest) == nullptr) return sINVALIDOID;
    Message* m = NewMessage(dest, selector, msg, size, m_now);
    if (m_measuring) {
        m_held.push_back(m);  // leaves when the handler ends
    } else {
        m_ready.push_back(m);
    }
    return sSUCCESS;
}

sError Kernel::Call(OID dest, Selector selector, const void* msg, size_t size, void* reply,
                    size_t reply_size) {
    if (Object(dest) == nullptr) return sINVALIDOID;
    // A stopped object answers nobody; only its own DoDestroy still reaches it.
    if (IsStopped(dest) && selector != oentryDESTROY) return sINVALIDOID;
    // The callee gets its own copy, as a message it may change freely.
    Message* m = NewMessage(dest, selector, msg, size, m_now);
    void* saved_buffer = m_reply_buffer;
    size_t saved_size = m_reply_size;
    bool saved_given = m_reply_given;
    m_reply_buffer = reply;
    m_reply_size = reply_size;
    m_reply_given = false;
    ++m_call_depth;
    Dispatch(dest, selector, m->Data(), m->size);
    --m_call_depth;
    m_reply_buffer = saved_buffer;
    m_reply_size = saved_size;
    m_reply_given = saved_given;
    ReleaseMessage(m);
    return sSUCCESS;
}

sError Kernel::Reply(const void* msg, size_t size) {
    if (m_call_depth == 0 || m_reply_given) return sINVALIDREPLY;
    if (m_reply_buffer != nullptr && msg != nullptr) {
        std::memcpy(m_reply_buffer, msg, size < m_reply_size ? size : m_reply_size);
    }
    m_reply_given = true;
    return sSUCCESS;
}

longword Kernel::SetTimeEvent(Micros delay, Micros period, OID dest, Selector selector,
                              const void* msg, size_t size) {
    longword id = m_next_event_id++;
    if (m_next_event_id == 0) m_next_event_id = 1;
    TimedEvent event{dest, selector, period, {}};
    if (size > 0) {
        event.payload.assign(static_cast<const std::uint8_t*>(msg),
                             static_cast<const std::uint8_t*>(msg) + size);
    }
    m_events.emplace(id, std::move(event));
    m_timed.push(HeapItem{m_now + (delay < 0 ? 0 : delay), m_seq++, id});
    return id;
}

bool Kernel::CancelEvent(longword event_id) { return m_events.erase(event_id) > 0; }

void Kernel::ReleaseDueEvents(Micros horizon) {
    for (;;) {
        const bool timed = !m_timed.empty() && m_timed.top().due <= horizon;
        const bool later = !m_later.empty() && m_later.top().due <= horizon;
        if (!timed && !later) break;
        if (later && (!timed || m_later.top().due < m_timed.top().due ||
                      (m_later.top().due == m_timed.top().due &&
                       m_later.top().seq < m_timed.top().seq))) {
            m_ready.push_back(m_later.top().message);
            m_later.pop();
            continue;
        }
        HeapItem item = m_timed.top();
        m_timed.pop();
        auto it = m_events.find(item.id);
        if (it == m_events.end()) continue;  // cancelled
        TimedEvent& event = it->second;
        m_ready.push_back(NewMessage(event.dest, event.selector, event.payload.data(),
                                     event.payload.size(), item.due));
        if (event.period > 0) {
            m_timed.push(HeapItem{item.due + event.period, m_seq++, item.id});
        } else {
            m_events.erase(it);
        }
    }
}

std::optional<Micros> Kernel::NextLater() const {
    while (!m_timed.empty() && m_events.count(m_timed.top().id) == 0) m_timed.pop();
    std::optional<Micros> next;
    if (!m_timed.empty()) next = m_timed.top().due;
    if (!m_later.empty() && (!next || m_later.top().due < *next)) next = m_later.top().due;
    return next;
}

std::optional<Micros> Kernel::NextDue() const {
    if (!m_ready.empty()) return m_now;
    return NextLater();
}

// The OPEN-R rules order the messages from one object to one service; those due at the
// same time from different objects, or for different services, may come in any order on
// the robot, where the objects run concurrently.
std::deque<Kernel::Message*>::iterator Kernel::PickReady() {
    if (m_options.schedule_seed == 0 || m_group_left < 2) return m_ready.begin();
    std::vector<std::deque<Message*>::iterator> heads;
    std::set<std::tuple<std::uintptr_t, std::uintptr_t, Selector>> seen;
    std::size_t n = 0;
    for (auto it = m_ready.begin(); it != m_ready.end() && n < m_group_left; ++it, ++n) {
        auto key = std::make_tuple(reinterpret_cast<std::uintptr_t>((*it)->from.GetAddress()),
                                   reinterpret_cast<std::uintptr_t>((*it)->dest.GetAddress()),
                                   (*it)->selector);
        if (seen.insert(key).second) heads.push_back(it);
    }
    if (heads.size() < 2) return m_ready.begin();
    // splitmix64: small, seeded from outside, the same on every host.
    m_rng += 0x9e3779b97f4a7c15ULL;
    std::uint64_t z = m_rng;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return heads[z % heads.size()];
}

bool Kernel::DispatchOne(Micros horizon) {
    if (m_now > horizon) return false;
    ReleaseDueEvents(m_now < horizon ? m_now : horizon);
    if (m_ready.empty()) {
        std::optional<Micros> next = NextLater();
        if (!next || *next > horizon) return false;
        if (*next > m_now) m_now = *next;
        ReleaseDueEvents(m_now);
        if (m_ready.empty()) return false;
    }
    const bool grouped = GroupsTies();
    if (grouped) {
        if (m_group_left == 0) {
            const Micros due = m_ready.front()->due;
            for (Message* q : m_ready) {
                if (q->due != due) break;
                ++m_group_left;
            }
            m_group_time = m_now;
            m_group_end = m_now;
        }
        m_now = m_group_time;
    }
    auto picked = m_options.schedule_seed == 0 ? m_ready.begin() : PickReady();
    Message* m = *picked;
    if (picked == m_ready.begin()) {
        m_ready.pop_front();  // erase() at the front costs several times as much
    } else {
        m_ready.erase(picked);
    }
    bool waits = false;
    if (!IsStopped(m->dest)) {
        ObjectInfo* info = m_cost ? Object(m->dest) : nullptr;
        if (info != nullptr && !info->IsSystem()) {
            if (info->busy_until > m_now) {
                // Its object is still busy: it waits, behind what waits already.
                m->due = info->busy_until;
                m_later.push(LaterItem{m->due, m_seq++, m});
                waits = true;
            } else {
                DispatchMeasured(m, info);
            }
        } else {
            Dispatch(m->dest, m->selector, m->Data(), m->size);
        }
    }
    if (!waits) ReleaseMessage(m);
    if (grouped) {
        m_group_end += m_now - m_group_time;  // what this one cost
        --m_group_left;
        m_now = m_group_left > 0 ? m_group_time : m_group_end;
    }
    return true;
}

namespace {

std::int64_t ThreadCpuNanos() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<std::int64_t>(t.tv_sec) * 1000000000 + t.tv_nsec;
}

}  // namespace

void Kernel::SetCostSource(CostSource cost) {
    m_cost = std::move(cost);
    if (!m_cost) return;
    std::int64_t least = INT64_MAX;
    for (int i = 0; i < 200; ++i) {
        const std::int64_t a = ThreadCpuNanos();
        const std::int64_t b = ThreadCpuNanos();
        if (b - a < least) least = b - a;
    }
    m_clock_overhead_ns = least;
}

void Kernel::DispatchMeasured(Message* m, ObjectInfo* info) {
    m_measuring = true;
    const std::int64_t start = ThreadCpuNanos();
    Dispatch(m->dest, m->selector, m->Data(), m->size, false);
    std::int64_t host_ns = ThreadCpuNanos() - start - m_clock_overhead_ns;
    if (host_ns < 0) host_ns = 0;
    m_measuring = false;
    Micros cost = m_cost(*info, m->selector, host_ns);
    if (cost < 1) cost = 1;  // a handler takes time, or two objects could stop the clock
    const Micros end = m_now + cost;
    info->busy_until = end;
    info->cpu.handled++;
    info->cpu.busy_us += cost;
    info->cpu.costs.push_back(cost);
    for (Message* sent : m_held) {
        sent->due = end;
        m_later.push(LaterItem{end, m_seq++, sent});
    }
    m_held.clear();
}

void Kernel::MarkStopped(OID oid) {
    if (ObjectInfo* info = Object(oid)) info->stopped = true;
}

bool Kernel::IsStopped(OID oid) const {
    const ObjectInfo* info = Object(oid);
    return info != nullptr && info->stopped;
}

std::size_t Kernel::RunUntil(Micros horizon) {
    std::size_t count = 0;
    while (!m_stop_requested && DispatchOne(horizon)) ++count;
    if (!m_stop_requested && m_now < horizon) m_now = horizon;
    return count;
}

std::size_t Kernel::Drain(std::size_t limit) {
    std::size_t count = 0;
    // What busy objects sent, or waits for them, is sent already: it goes too.
    while (!m_later.empty()) {
        m_ready.push_back(m_later.top().message);
        m_later.pop();
    }
    while (!m_stop_requested && !m_ready.empty() && count < limit) {
        Message* m = m_ready.front();
        m_ready.pop_front();
        if (!IsStopped(m->dest)) {
            Dispatch(m->dest, m->selector, m->Data(), m->size);
            ++count;
        }
        ReleaseMessage(m);
    }
    return count;
}

void Kernel::HashBytes(const void* data, size_t size) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    for (size_t i = 0; i < size; ++i) {
        m_trace_hash ^= p[i];
        m_trace_hash *= 1099511628211ULL;
    }
}

// One multiply-xorshift round per word: the per-dispatch record is hashed
// on every message, so it must be cheap; it only needs to tell runs apart.
void Kernel::HashWord(std::uint64_t word) {
    m_trace_hash ^= word;
    m_trace_hash *= 0x9e3779b97f4a7c15ULL;
    m_trace_hash ^= m_trace_hash >> 32;
}

void Kernel::Dispatch(OID dest, Selector selector, void* data, size_t size, bool advance) {
    ObjectInfo* info = Object(dest);
    if (info == nullptr) return;
    auto entry = info->entries.find(selector);
    if (entry == info->entries.end()) {
        if (m_reported_missing.insert({OidIndex(dest), selector}).second) {
            std::fprintf(stderr,
                         "aperios: object %s has no entry for selector %u; message dropped\n",
                         info->name.c_str(), selector);
        }
        return;
    }
    ++m_dispatch_count;
    HashWord(static_cast<std::uint64_t>(m_now));
    HashWord((static_cast<std::uint64_t>(OidIndex(dest)) << 32) | selector);
    HashWord(size);
    if (m_trace) {
        char line[256];
        std::snprintf(line, sizeof(line), "%s %s %s %zu\n", SecondsText(m_now).c_str(),
                      info->name.c_str(), entry->second.name.c_str(), size);
        m_trace(line);
    }
    OID saved_current = m_current;
    const char* saved_entry = m_current_entry;
    m_current = dest;
    m_current_entry = entry->second.name.c_str();
    const std::uint64_t outer_entry = m_running_entry.load(std::memory_order_relaxed);
    m_running_entry.store(++m_entry_serial, std::memory_order_relaxed);
    if (info->IsSystem()) {
        HostFpuMode fpu;
        entry->second.fn(data);
    } else {
        RobotFpuMode fpu;
        entry->second.fn(data);
    }
    m_running_entry.store(outer_entry, std::memory_order_relaxed);
    m_current = saved_current;
    m_current_entry = saved_entry;
    if (advance) m_now += m_options.message_cost;
}

OStatus Kernel::RegisterService(const std::string& name, const OServiceEntry& entry) {
    auto [it, inserted] = m_services.emplace(name, entry);
    if (!inserted) return oALREADY_EXIST;
    return oSUCCESS;
}

std::optional<OServiceEntry> Kernel::FindService(const std::string& name) const {
    auto it = m_services.find(name);
    if (it == m_services.end()) return std::nullopt;
    return it->second;
}

std::vector<std::string> Kernel::ServiceNames() const {
    std::vector<std::string> names;
    for (const auto& [name, entry] : m_services) names.push_back(name);
    return names;
}

void Kernel::ConsoleWrite(std::string_view text) {
    HashBytes(text.data(), text.size());
    NoteOutcome(OidIndex(m_current), text.data(), text.size());
    if (m_console) m_console(text);
}

void Kernel::NoteOutcome(std::uint64_t stream, const void* data, size_t size) {
    auto [it, inserted] = m_outcome.emplace(stream, 1469598103934665603ULL);
    const auto* p = static_cast<const std::uint8_t*>(data);
    for (size_t i = 0; i < size; ++i) {
        it->second ^= p[i];
        it->second *= 1099511628211ULL;
    }
}

std::uint64_t Kernel::OutcomeHash() const {
    std::uint64_t hash = 1469598103934665603ULL;
    for (const auto& [stream, h] : m_outcome) {
        for (std::uint64_t word : {stream, h}) {
            hash ^= word;
            hash *= 0x9e3779b97f4a7c15ULL;
            hash ^= hash >> 32;
        }
    }
    return hash;
}

std::map<std::string, std::uint64_t> Kernel::OutcomeByObject() const {
    std::map<std::string, std::uint64_t> by_object;
    for (const auto& [stream, hash] : m_outcome) {
        if (stream < m_objects.size()) by_object[m_objects[stream]->name] = hash;
    }
    return by_object;
}

MemoryRegionID Kernel::NewRegion(size_t size, void** base) {
    MemoryRegionID id = m_next_region++;
    auto memory = std::make_unique<std::uint8_t[]>(size > 0 ? size : 1);
    std::memset(memory.get(), 0, size);
    *base = memory.get();
    m_regions.emplace(id, std::move(memory));
    return id;
}

bool Kernel::DeleteRegion(MemoryRegionID id) { return m_regions.erase(id) > 0; }

void* Kernel::RegionBase(MemoryRegionID id) const {
    auto it = m_regions.find(id);
    return it == m_regions.end() ? nullptr : it->second.get();
}

}  // namespace aperios
