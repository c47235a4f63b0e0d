// The top view of the mission report.
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "svg_layout.hpp"
#include "svg_parts.hpp"

namespace ontoplan::sim::detail {

const char* vehicleColour(std::size_t index) {
  static const char* colours[] = {palette::kVermillion, palette::kPurple, palette::kOrange,
                                  palette::kSkyBlue, palette::kBlack};
  return colours[index % 5];
}

namespace {

constexpr double kMapSize = 600;  // the longer side of the site, px
constexpr double kAxisTick = 11, kMapLabel = 12;

// A legend entry: its sample drawn by `sample` in a 24x14 box at (x, y - 10).
struct MapLegendEntry {
  std::string label;
  std::function<void(Canvas&, double, double)> sample;
};

}  // namespace

Extent drawMap(Canvas& c, const Scenario& scenario, const MissionResult& result, double left,
               double top) {
  const double dx = scenario.siteMax.x() - scenario.siteMin.x();
  const double dy = scenario.siteMax.y() - scenario.siteMin.y();
  const double s = kMapSize / std::max(dx, dy);
  const double w = dx * s, h = dy * s;
  const auto X = [&](double x) { return left + (x - scenario.siteMin.x()) * s; };
  const auto Y = [&](double y) { return top + h - (y - scenario.siteMin.y()) * s; };

  c.rect(left, top, w, h, "#f7fbff", "#888", 1);
  // Grid and axes in metres, at round values.
  for (double x : roundTicks(scenario.siteMin.x(), scenario.siteMax.x(), 9)) {
    c.line(X(x), top, X(x), top + h, "#e3e3e3", 0.6);
    c.line(X(x), top + h, X(x), top + h + 4, "#666", 1);
    c.text(X(x), top + h + 16, tickLabel(x), kAxisTick, Canvas::Anchor::Middle, "#222", kTickClass);
  }
  for (double y : roundTicks(scenario.siteMin.y(), scenario.siteMax.y(), 9)) {
    c.line(left, Y(y), left + w, Y(y), "#e3e3e3", 0.6);
    c.line(left - 4, Y(y), left, Y(y), "#666", 1);
    c.text(left - 7, Y(y) + 4, tickLabel(y), kAxisTick, Canvas::Anchor::End, "#222", kTickClass);
  }
  c.text(left + w / 2, top + h + 34, "x (m)", kMapLabel, Canvas::Anchor::Middle);
  c.text(left - 44, top + h / 2, "y (m)", kMapLabel, Canvas::Anchor::Middle, "#222",
         "transform=\"rotate(-90 " + num(left - 44) + " " + num(top + h / 2) + ")\"");

  // Roadmap, structures, estimates, inspection points, tracks.
  for (const auto& [a, b] : result.edges)
    c.line(X(result.waypoints[a].x()), Y(result.waypoints[a].y()), X(result.waypoints[b].x()),
           Y(result.waypoints[b].y()), "#cfcfcf", 0.7);
  for (const auto& p : result.waypoints) c.circle(X(p.x()), Y(p.y()), 1.8, "#8c8c8c", "none", 0);
  bool laterWall = false;
  for (const auto& wall : scenario.walls) {
    laterWall = laterWall || wall.appearsAt > 0;
    c.line(X(wall.from.x()), Y(wall.from.y()), X(wall.to.x()), Y(wall.to.y()), "#333",
           std::max(2.0, wall.thickness * s), wall.appearsAt > 0 ? "6,3" : "");
  }
  for (const auto& p : scenario.pillars)
    c.circle(X(p.centre.x()), Y(p.centre.y()), std::max(2.0, p.radius * s), "#bdbdbd", "#636363",
             1);
  bool pillarEstimate = false, otherEstimate = false;
  for (std::size_t i = 0; i < result.circles.size(); ++i) {
    const auto& e = result.circles[i];
    const bool pillar = i < result.circleIsPillar.size() && result.circleIsPillar[i];
    (pillar ? pillarEstimate : otherEstimate) = true;
    c.circle(X(e.x()), Y(e.y()), std::max(2.0, e.z() * s), "none",
             pillar ? palette::kBlue : "#555555", 1.5, pillar ? "5,2" : "2,2");
  }
  for (const auto& ip : result.inspectionPoints) c.cross(X(ip.x()), Y(ip.y()), 4, palette::kGreen);
  std::size_t index = 0;
  std::vector<MapLegendEntry> legend;
  for (const auto& vehicle : scenario.vehicles) {
    const char* colour = vehicleColour(index++);
    auto it = result.tracks.find(vehicle.name);
    if (it != result.tracks.end() && !it->second.empty()) {
      c.raw() << "<polyline fill=\"none\" stroke=\"" << colour
              << "\" stroke-width=\"2\" stroke-linejoin=\"round\" points=\"";
      for (const auto& p : it->second) c.raw() << num(X(p.x())) << ',' << num(Y(p.y())) << ' ';
      c.raw() << "\"/>\n";
    }
    c.circle(X(vehicle.start.x()), Y(vehicle.start.y()), 4, colour, "white", 1);
    legend.push_back({vehicle.name + ": track, start", [colour](Canvas& c, double x, double y) {
                        c.line(x, y - 4, x + 24, y - 4, colour, 2);
                        c.circle(x + 4, y - 4, 4, colour, "white", 1);
                      }});
  }

  // Scale bar: a round length near a fifth of the map, bottom left inside the map.
  const double bar = roundStep(std::max(dx, dy) / 5, 2);
  const double bx = left + 12, by = top + h - 14;
  c.rect(bx - 4, by - 16, bar * s + 8 + textWidth(tickLabel(bar) + " m", kAxisTick) + 6, 24,
         "white", "none", 0);
  c.line(bx, by, bx + bar * s, by, "#222", 3);
  c.line(bx, by - 5, bx, by + 3, "#222", 1);
  c.line(bx + bar * s, by - 5, bx + bar * s, by + 3, "#222", 1);
  c.text(bx + bar * s + 6, by + 4, tickLabel(bar) + " m", kAxisTick);

  // The legend of every symbol drawn, to the right of the map.
  if (!scenario.pillars.empty())
    legend.push_back({"pillar (true position)", [](Canvas& c, double x, double y) {
                        c.circle(x + 12, y - 4, 5, "#bdbdbd", "#636363", 1);
                      }});
  if (pillarEstimate)
    legend.push_back({"circle seen, taken for a pillar", [](Canvas& c, double x, double y) {
                        c.circle(x + 12, y - 4, 6, "none", palette::kBlue, 1.5, "5,2");
                      }});
  if (otherEstimate)
    legend.push_back({"circle seen, not (yet) a pillar", [](Canvas& c, double x, double y) {
                        c.circle(x + 12, y - 4, 6, "none", "#555555", 1.5, "2,2");
                      }});
  if (!result.inspectionPoints.empty())
    legend.push_back({"inspection point", [](Canvas& c, double x, double y) {
                        c.cross(x + 12, y - 4, 4, palette::kGreen);
                      }});
  if (!scenario.walls.empty())
    legend.push_back({"wall", [](Canvas& c, double x, double y) {
                        c.line(x, y - 4, x + 24, y - 4, "#333", 3);
                      }});
  if (laterWall)
    legend.push_back({"wall that appears during the mission", [](Canvas& c, double x, double y) {
                        c.line(x, y - 4, x + 24, y - 4, "#333", 3, "6,3");
                      }});
  if (!result.waypoints.empty())
    legend.push_back({"roadmap waypoint and edge", [](Canvas& c, double x, double y) {
                        c.line(x, y - 4, x + 24, y - 4, "#cfcfcf", 1);
                        c.circle(x + 12, y - 4, 2, "#8c8c8c", "none", 0);
                      }});
  const double lx = left + w + 28;
  double ly = top + 12, right = left + w;
  c.text(lx, ly, "Map", kMapLabel + 1, Canvas::Anchor::Start, "#222", "font-weight=\"bold\"");
  ly += 22;
  for (const auto& entry : legend) {
    entry.sample(c, lx, ly);
    c.text(lx + 32, ly, entry.label, kMapLabel);
    right = std::max(right, lx + 32 + textWidth(entry.label, kMapLabel));
    ly += 22;
  }
  return {std::max(top + h + 40, ly), right};
}

}  // namespace ontoplan::sim::detail
