// SVG mission report.
#include "ontoplan/sim/svg_report.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

namespace ontoplan::sim {
namespace {

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", v);
  return buffer;
}

const char* colourOf(const std::string& action) {
  if (action == "do_hover_fast") return "#9ecae1";
  if (action == "do_hover_controlled") return "#6baed6";
  if (action == "correct_position") return "#c6dbef";
  if (action == "observe_inspection_point") return "#74c476";
  if (action == "observe_pillar") return "#31a354";
  if (action == "illuminate_pillar") return "#fdae6b";
  return "#bbbbbb";
}

}  // namespace

std::string svgReport(const Scenario& scenario, const MissionResult& result) {
  const double width = 800, mapHeight = 800, rowHeight = 36;
  const double sx = width / (scenario.siteMax.x() - scenario.siteMin.x());
  const double sy = mapHeight / (scenario.siteMax.y() - scenario.siteMin.y());
  const double s = std::min(sx, sy);
  const auto X = [&](double x) { return num((x - scenario.siteMin.x()) * s); };
  const auto Y = [&](double y) { return num(mapHeight - (y - scenario.siteMin.y()) * s); };
  std::map<std::string, int> rows;
  for (const auto& v : scenario.vehicles) rows.emplace(v.name, static_cast<int>(rows.size()));
  const double ganttTop = mapHeight + 40;
  const double height = ganttTop + 30 + rowHeight * static_cast<double>(rows.size()) + 60;
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg << "<rect x=\"0\" y=\"0\" width=\"" << num((scenario.siteMax.x() - scenario.siteMin.x()) * s)
      << "\" height=\"" << mapHeight << "\" fill=\"#f4f8fb\" stroke=\"#888\"/>\n";
  // Roadmap.
  for (const auto& [a, b] : result.edges)
    svg << "<line x1=\"" << X(result.waypoints[a].x()) << "\" y1=\"" << Y(result.waypoints[a].y())
        << "\" x2=\"" << X(result.waypoints[b].x()) << "\" y2=\"" << Y(result.waypoints[b].y())
        << "\" stroke=\"#d0d0d0\" stroke-width=\"0.7\"/>\n";
  for (const auto& w : result.waypoints)
    svg << "<circle cx=\"" << X(w.x()) << "\" cy=\"" << Y(w.y())
        << "\" r=\"1.8\" fill=\"#999\"/>\n";
  // Structures: walls and true pillars.
  for (const auto& w : scenario.walls)
    svg << "<line x1=\"" << X(w.from.x()) << "\" y1=\"" << Y(w.from.y()) << "\" x2=\""
        << X(w.to.x()) << "\" y2=\"" << Y(w.to.y()) << "\" stroke=\"#555\" stroke-width=\""
        << num(w.thickness * s) << "\"" << (w.appearsAt > 0 ? " stroke-dasharray=\"6,3\"" : "")
        << "/>\n";
  for (const auto& p : scenario.pillars)
    svg << "<circle cx=\"" << X(p.centre.x()) << "\" cy=\"" << Y(p.centre.y()) << "\" r=\""
        << num(p.radius * s) << "\" fill=\"#777\"/>\n";
  // Estimates.
  for (std::size_t i = 0; i < result.circles.size(); ++i) {
    const auto& c = result.circles[i];
    svg << "<circle cx=\"" << X(c.x()) << "\" cy=\"" << Y(c.y()) << "\" r=\"" << num(c.z() * s)
        << "\" fill=\"none\" stroke=\"" << (result.circleIsPillar[i] ? "#08519c" : "#de2d26")
        << "\" stroke-width=\"1.5\" stroke-dasharray=\"4,2\"/>\n";
  }
  for (const auto& ip : result.inspectionPoints)
    svg << "<path d=\"M" << X(ip.x()) << " " << Y(ip.y())
        << " m-4 0 h8 m-4 -4 v8\" stroke=\"#238b45\" "
        << "stroke-width=\"1.5\"/>\n";
  // Tracks.
  const char* trackColours[] = {"#e6550d", "#756bb1", "#31a354", "#3182bd"};
  int k = 0;
  for (const auto& [name, track] : result.tracks) {
    svg << "<polyline fill=\"none\" stroke=\"" << trackColours[k % 4]
        << "\" stroke-width=\"2\" points=\"";
    for (const auto& p : track) svg << X(p.x()) << "," << Y(p.y()) << " ";
    svg << "\"/>\n";
    if (!track.empty())
      svg << "<text x=\"" << X(track.front().x()) << "\" y=\"" << Y(track.front().y())
          << "\" dy=\"-6\" fill=\"" << trackColours[k % 4] << "\">" << name << "</text>\n";
    ++k;
  }
  // Gantt chart.
  const double span = std::max(1.0, result.missionTime);
  const double left = 60, chartWidth = width - left - 20;
  const auto T = [&](double t) { return num(left + t / span * chartWidth); };
  svg << "<text x=\"0\" y=\"" << num(ganttTop) << "\">executed actions (mission time "
      << num(result.missionTime) << " s, " << result.actions << " actions)</text>\n";
  for (const auto& [name, row] : rows)
    svg << "<text x=\"0\" y=\"" << num(ganttTop + 30 + rowHeight * row + 22) << "\">" << name
        << "</text>\n";
  for (const auto& e : result.executed) {
    auto it = rows.find(e.vehicle);
    if (it == rows.end()) continue;
    const double y = ganttTop + 30 + rowHeight * it->second + 4;
    svg << "<rect x=\"" << T(e.start) << "\" y=\"" << num(y) << "\" width=\""
        << num(std::max(1.0, (e.end - e.start) / span * chartWidth)) << "\" height=\""
        << num(rowHeight - 8) << "\" fill=\"" << colourOf(e.action) << "\" stroke=\""
        << (e.success ? "#333" : "#d00") << "\" stroke-width=\"" << (e.success ? "0.5" : "2")
        << "\"><title>" << e.action << " " << num(e.start) << "-" << num(e.end)
        << (e.success ? "" : " FAILED") << "</title></rect>\n";
  }
  const double axis = ganttTop + 30 + rowHeight * static_cast<double>(rows.size()) + 10;
  for (int i = 0; i <= 10; ++i) {
    const double t = span * i / 10;
    svg << "<text x=\"" << T(t) << "\" y=\"" << num(axis + 14) << "\" text-anchor=\"middle\">"
        << num(t) << "</text>\n";
  }
  // Legend.
  double lx = left;
  for (const char* a : {"do_hover_fast", "do_hover_controlled", "correct_position",
                        "observe_inspection_point", "observe_pillar", "illuminate_pillar"}) {
    svg << "<rect x=\"" << num(lx) << "\" y=\"" << num(axis + 26)
        << "\" width=\"10\" height=\"10\" fill=\"" << colourOf(a) << "\"/><text x=\""
        << num(lx + 14) << "\" y=\"" << num(axis + 35) << "\">" << a << "</text>\n";
    lx += 120;
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace ontoplan::sim
