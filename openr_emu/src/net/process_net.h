// The robot's network settings as every library of the process sees them.
//
// The runner (aibo-robot) loads the memory stick's WLAN settings once, hands
// them to the IPStack object and publishes the same copy here, so that code
// linked into robot objects, libERA201D1 first of all, answers from the
// settings the stack uses without reaching into the stack. It lives in
// libOPENR, which every robot object links, so that there is one copy in the
// process.
#pragma once

#include <optional>

#include "net/net_config.h"

namespace openr::net {

// Replaces the published settings (nullopt: none, as in a process with no
// network). Callers promise that no robot code is reading them at the time:
// the runner sets them before objects run.
void SetProcessNetConfig(std::optional<NetConfig> config);

// The published settings, or nullptr when none are.
const NetConfig* ProcessNetConfig();

}  // namespace openr::net
