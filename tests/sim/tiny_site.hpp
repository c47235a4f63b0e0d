#pragma once
// The small site the mission tests run on (tests/data/sim/tiny_site.toml, which the report test
// runs too): 20 x 20 m, one pillar at the centre, two vehicles in opposite corners, 15 roadmap
// vertices (a mission takes well under a second).
#include <string>

#include "ontoplan/sim/scenario.hpp"

namespace ontoplan::sim::testing {

inline Scenario tinySite() {
  return loadScenario(std::string(ONTOPLAN_SOURCE) + "/tests/data/sim/tiny_site.toml");
}

}  // namespace ontoplan::sim::testing
