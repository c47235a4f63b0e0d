// The mission report: a title, the top view with its legend, the Gantt chart with its legend,
// and the replans and unachieved goals with their reasons.
#include "ontoplan/sim/svg_report.hpp"

#include <algorithm>
#include <cstdio>

#include "svg_layout.hpp"
#include "svg_parts.hpp"

namespace ontoplan::sim {

std::string svgReport(const Scenario& scenario, const MissionOptions& options,
                      const MissionResult& result) {
  detail::Canvas c;
  const std::uint64_t seed = options.seed.value_or(scenario.seed);
  const std::string title = "Mission '" + scenario.name + "', seed " + std::to_string(seed) + ", " +
                            (options.pillarKnowledge ? "with pillar knowledge"
                                                     : "inspection points only (no pillar "
                                                       "knowledge)");
  char summary[256];
  std::snprintf(summary, sizeof summary,
                "mission time %.1f s, %zu actions, goals %zu/%zu, %zu replan%s, %zu plan%s in "
                "%.2f s of planning",
                result.missionTime, result.actions, result.goalsAchieved, result.goalsTotal,
                result.replanEvents.size(), result.replanEvents.size() == 1 ? "" : "s",
                result.plans, result.plans == 1 ? "" : "s", result.planningSeconds);
  c.text(20, 28, title, 17, detail::Canvas::Anchor::Start, "#222", "font-weight=\"bold\"");
  c.text(20, 50, summary, 12);

  const auto map = detail::drawMap(c, scenario, result, 80, 76);
  const double width = std::max({980.0, map.right + 20, detail::textWidth(title, 17) * 1.1 + 40,
                                 detail::textWidth(summary, 12) + 40});
  double y = detail::drawGantt(c, scenario, result, map.bottom + 20, width);

  std::vector<std::string> replans;
  for (std::size_t i = 0; i < result.replanEvents.size(); ++i) {
    char at[64];
    std::snprintf(at, sizeof at, "%zu. at %.1f s: ", i + 1, result.replanEvents[i].time);
    replans.push_back(at + result.replanEvents[i].reason);
  }
  y = detail::drawList(c, "Replans", replans, 20, y + 16, width - 40, 40);
  y = detail::drawList(c, "Goals not achieved", result.unachieved, 20, y + 10, width - 40, 20);
  return c.document(width, y + 20);
}

}  // namespace ontoplan::sim
