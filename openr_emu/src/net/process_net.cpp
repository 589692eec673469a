// The process-wide copy of the robot's network settings.
#include "net/process_net.h"

#include <atomic>

namespace openr::net {
namespace {

std::atomic<const NetConfig*>& ProcessNetSlot() {
    static std::atomic<const NetConfig*> slot{nullptr};
    return slot;
}

}  // namespace

void SetProcessNetConfig(std::optional<NetConfig> config) {
    const NetConfig* next = config ? new NetConfig(std::move(*config)) : nullptr;
    // As with the memory-stick root: the old copy is freed, the current one
    // never is, so that a robot object's static destructors may still read it.
    delete ProcessNetSlot().exchange(next);
}

const NetConfig* ProcessNetConfig() { return ProcessNetSlot().load(); }

}  // namespace openr::net
