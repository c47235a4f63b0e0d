#pragma once
// The picture of a mission: a top view (structures, true and estimated pillars, roadmap,
// inspection points, each vehicle's track) over a Gantt chart of the executed actions per
// vehicle, where the light and the observation of a pillar show side by side.
#include <string>

#include "ontoplan/sim/mission.hpp"
#include "ontoplan/sim/scenario.hpp"

namespace ontoplan::sim {

std::string svgReport(const Scenario& scenario, const MissionResult& result);

}  // namespace ontoplan::sim
