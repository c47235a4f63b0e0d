#pragma once
// The picture of a mission that a person reads without the code: a title (scenario, seed,
// knowledge mode), a top view in metres with a scale bar and a legend of every symbol
// (structures, true and estimated pillars, roadmap, inspection points, each vehicle's track),
// and a Gantt chart of the executed actions per vehicle, where the light and the observation of
// a pillar show side by side, failures are outlined and replans are numbered and listed with
// their reasons. Colours are colour-blind safe (Okabe and Ito).
#include <string>

#include "ontoplan/sim/mission.hpp"
#include "ontoplan/sim/scenario.hpp"

namespace ontoplan::sim {

std::string svgReport(const Scenario& scenario, const MissionOptions& options,
                      const MissionResult& result);

}  // namespace ontoplan::sim
