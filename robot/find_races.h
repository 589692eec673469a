// aibo-robot --find-races N: the same run under N schedule seeds, each a child process.
//
// Seed 0 is today's order; each seed s in 1..N takes the messages the OPEN-R rules leave
// unordered in another order (kernel.h). A run's outcome (each object's console output)
// must not depend on that order; the first seed whose outcome
// hash differs from seed 0's is reported with the two message orders where the dispatch
// traces first part and the first console line that differs.
#pragma once

#include <string>
#include <vector>

namespace aibo_robot {

// Runs `self` (this executable) with `args` (the run's own options, without --find-races,
// --schedule-seed, --trace FILE and --trace-hash) for seeds 0..seeds. Returns the process's
// exit status: 0 when every seed gave seed 0's outcome, 4 when one did not, else the first
// failing child's status.
int FindRaces(const std::string& self, const std::vector<std::string>& args, int seeds);

constexpr int EXIT_RACE_FOUND = 4;

// Whether an option of this run is one FindRaces gives each child itself (--find-races N,
// --schedule-seed S, --trace-hash and the message trace, --trace FILE or --trace
// messages=FILE), and so leaves out of the arguments it passes on (cli::CommandLine's
// Arguments).
bool ChildSetsItself(const std::string& name, const std::string& value);

}  // namespace aibo_robot
