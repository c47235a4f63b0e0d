#pragma once
// Ctrl-C as a stop condition: the first SIGINT asks the planner and the executor to end with
// what they have (the best plan so far, a mission report with its goals open); a second one
// ends the process as usual.
#include "ontoplan/planner/planner.hpp"

namespace ontoplan::cli {

/// A stop condition that holds once SIGINT has arrived (installs the handler on first use).
planner::StopCondition whenInterrupted();

}  // namespace ontoplan::cli
