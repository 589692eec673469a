// openrapi_internal.h: what the files of the OPENR:: calls share inside libOPENR (not an SDK
// header): the warning for calls not emulated, the process's table of opened primitives, the
// record of which shared regions are which kind of vector, and the sound primitives' requests.
#pragma once

#include <OPENR/OPENRAPI.h>

#include <map>
#include <mutex>

#include "../body/ers210_primitives.h"

namespace openr {

// Logs "<call> is not emulated yet" the first time call is made, and returns
// status. Every call the emulator does not provide yet goes through here.
OStatus Unsupported(const char* call, OStatus status);


// Which ERS-210 primitives the robot's objects have opened. One for the
// process: every object of a run shares it, as they share OVirtualRobotComm
// on the robot, so an ID means the same primitive to all of them.
body::PrimitiveRegistry& Primitives();

// The regions one New...VectorData call made, each with the base it was
// given, so that its Delete... call frees nothing else: not a region some
// other call made, nor one the kernel has already dropped (same ID, other
// base). One set per kind of vector.
class VectorRegions {
public:
    void Add(MemoryRegionID mem_id, void* base) {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_bases[mem_id] = base;
    }
    // Removes mem_id and tells whether it was one of these vectors still at base.
    bool Remove(MemoryRegionID mem_id, void* base) {
        std::lock_guard<std::mutex> lock(m_mutex);
        auto it = m_bases.find(mem_id);
        if (it == m_bases.end()) return false;
        const bool same = it->second == base;
        m_bases.erase(it);
        return same;
    }
    // The base mem_id was made at, or NULL when it is not one of these vectors.
    void* Find(MemoryRegionID mem_id) {
        std::lock_guard<std::mutex> lock(m_mutex);
        auto it = m_bases.find(mem_id);
        return it == m_bases.end() ? NULL : it->second;
    }

private:
    std::mutex m_mutex;
    std::map<MemoryRegionID, void*> m_bases;
};

// ControlPrimitive for the speaker and the mic (sound.cpp); false when primitive_id is neither
// (the caller goes on), else true with *status set.
bool ControlSound(OPrimitiveID primitive_id, OPrimitiveRequest request, void* param,
                  size_t param_size, void* result, size_t result_size, OStatus* status);

}  // namespace openr
