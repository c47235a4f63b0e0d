#pragma once
// Where the PDDL tests' own domains, problems and plans are (tests/data/pddl).
#include <string>

namespace ontoplan::testing {
inline const std::string kPddlData = std::string(ONTOPLAN_TEST_DATA) + "/pddl/";
}  // namespace ontoplan::testing
