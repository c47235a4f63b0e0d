#pragma once
// The small site the mission tests run on: 20 x 20 m, one pillar at the centre, two vehicles in
// opposite corners, 15 roadmap vertices (a mission takes well under a second).
#include "ontoplan/sim/scenario.hpp"

namespace ontoplan::sim::testing {

inline Scenario tinySite() {
  return parseScenario(R"(
name = "tiny"
[site]
min = [-10.0, -10.0, -10.0]
max = [10.0, 10.0, 0.0]
travel_depth = -5.0
roadmap_vertices = 15
[sonar]
range = 20.0
rays = 2400
[[pillar]]
x = 0.0
y = 0.0
radius = 0.6
[[vehicle]]
name = "auv0"
start = [-7.0, -7.0]
[[vehicle]]
name = "auv1"
start = [7.0, 7.0]
)");
}

}  // namespace ontoplan::sim::testing
