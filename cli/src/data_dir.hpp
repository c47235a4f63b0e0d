#pragma once
// Where the ontoplan binary finds the data it ships (rules/auv, pddl/domains, sim/scenarios).
#include <string>

namespace ontoplan::cli {

/// The data folder: `given` (--data-dir) if not empty, else $ONTOPLAN_DATA, else the install
/// prefix's share/ontoplan next to this executable (../share/ontoplan), else the source tree
/// the executable was built from. Throws CommandError when the chosen folder lacks the data.
std::string dataDirectory(const std::string& given);

}  // namespace ontoplan::cli
