#pragma once
// The panels of the mission report, each drawn from a top edge, returning its bottom edge.
#include <string>
#include <vector>

#include "ontoplan/sim/mission.hpp"
#include "ontoplan/sim/scenario.hpp"
#include "svg_canvas.hpp"

namespace ontoplan::sim::detail {

/// The colour of vehicle number `index` (its track, its start marker).
const char* vehicleColour(std::size_t index);

/// The top view in metres (axes, grid, scale bar) at [left, top], with its legend on the right.
/// Returns {bottom, right}: the lowest and rightmost coordinates drawn.
struct Extent {
  double bottom = 0, right = 0;
};
Extent drawMap(Canvas& canvas, const Scenario& scenario, const MissionResult& result, double left,
               double top);

/// The Gantt chart of the executed actions per vehicle across `width`, replans marked and
/// numbered, failures outlined, with its legend. Returns the bottom.
double drawGantt(Canvas& canvas, const Scenario& scenario, const MissionResult& result, double top,
                 double width);

/// Lines of text under a heading, each cut to `width`; at most `maxLines`, then a count of
/// the rest. Returns the bottom.
double drawList(Canvas& canvas, const std::string& heading, const std::vector<std::string>& lines,
                double left, double top, double width, std::size_t maxLines);

}  // namespace ontoplan::sim::detail
