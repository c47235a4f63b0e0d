#pragma once
// Ctrl-C (SIGINT) as a flag: the planner and the executor stop on it and end with what they
// have (the best plan so far, a mission report with its goals open); the REPL interrupts the
// running command with it.
#include <atomic>

#include "ontoplan/planner/planner.hpp"

namespace ontoplan::cli {

/// The flag SIGINT sets once catchInterrupts() has installed the handler (never set before).
std::atomic<bool>& interruptFlag();

/// Installs the handler that sets interruptFlag(); a read in progress returns (no SA_RESTART).
/// With `repeat` every Ctrl-C sets the flag (the caller clears it: the REPL, per command);
/// without, the first one sets it and the second ends the process as usual.
void catchInterrupts(bool repeat);

/// A stop condition that holds once SIGINT has arrived (installs the handler, not repeating,
/// on first use).
planner::StopCondition whenInterrupted();

}  // namespace ontoplan::cli
