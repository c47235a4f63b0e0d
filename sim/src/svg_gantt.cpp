// The Gantt chart of the mission report, and its lists.
#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "svg_layout.hpp"
#include "svg_parts.hpp"

namespace ontoplan::sim::detail {

namespace {

constexpr double kRow = 30, kTick = 11, kLabel = 12, kMarker = 10;

// The colour of what an action does: fast and controlled moves, corrections, inspections,
// lights and observations each have their own.
const char* roleColour(const pddl::ActionRole& role) {
  using Kind = pddl::ActionRole::Kind;
  switch (role.kind) {
    case Kind::Move:
      return role.ends == pddl::ActionRole::Ends::Near ? palette::kSkyBlue : palette::kBlue;
    case Kind::Correct:
      return palette::kYellow;
    case Kind::Inspect:
      return palette::kGreen;
    case Kind::Light:
      return palette::kOrange;
    case Kind::Observe:
      return palette::kPurple;
  }
  return "#999999";
}

std::map<std::string, std::string> actionColours(const MissionResult& result) {
  std::map<std::string, std::string> colours;
  for (const auto& role : result.actionRoles) colours[role.action] = roleColour(role);
  static const char* spare[] = {"#999999", "#666666", "#CCCCCC", palette::kVermillion};
  std::size_t next = 0;
  for (const auto& e : result.executed)
    if (!colours.count(e.action)) colours[e.action] = spare[next++ % 4];
  return colours;
}

// The actions that occur, in the mapping file's order, then any others by name.
std::vector<std::string> actionsShown(const MissionResult& result) {
  std::vector<std::string> shown;
  for (const auto& role : result.actionRoles)
    for (const auto& e : result.executed)
      if (e.action == role.action) {
        shown.push_back(role.action);
        break;
      }
  std::vector<std::string> others;
  for (const auto& e : result.executed)
    if (std::find(shown.begin(), shown.end(), e.action) == shown.end() &&
        std::find(others.begin(), others.end(), e.action) == others.end())
      others.push_back(e.action);
  std::sort(others.begin(), others.end());
  shown.insert(shown.end(), others.begin(), others.end());
  return shown;
}

std::string fixed1(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", v);
  return buffer;
}

}  // namespace

double drawGantt(Canvas& c, const Scenario& scenario, const MissionResult& result, double top,
                 double width) {
  std::map<std::string, std::size_t> rows;
  double nameWidth = 40;
  for (const auto& v : scenario.vehicles) {
    rows.emplace(v.name, rows.size());
    nameWidth = std::max(nameWidth, textWidth(v.name, kLabel));
  }
  const double left = 20 + nameWidth + 12, chartWidth = width - left - 20;
  double span = std::max(1.0, result.missionTime);
  for (const auto& e : result.executed) span = std::max(span, e.end);
  const auto T = [&](double t) { return left + t / span * chartWidth; };

  c.text(20, top + 14, "Executed actions per vehicle", kLabel + 1, Canvas::Anchor::Start, "#222",
         "font-weight=\"bold\"");
  // Replan markers: numbered above the rows, a label moved up a level when it would touch the
  // one before at its level.
  std::vector<double> levelEnds;
  std::vector<std::size_t> levelOf;
  for (std::size_t i = 0; i < result.replanEvents.size(); ++i) {
    const std::string label = std::to_string(i + 1);
    const double half = textWidth(label, kMarker) / 2 + 2;
    const double x = T(result.replanEvents[i].time);
    std::size_t level = 0;
    while (level < levelEnds.size() && levelEnds[level] > x - half) ++level;
    if (level == levelEnds.size()) levelEnds.push_back(0);
    levelEnds[level] = x + half;
    levelOf.push_back(level);
  }
  const double band = 12 * static_cast<double>(levelEnds.size());
  const double rowsTop = top + 28 + band;
  const double rowsBottom = rowsTop + kRow * static_cast<double>(rows.size());
  for (const auto& [name, row] : rows) {
    const double y = rowsTop + kRow * static_cast<double>(row);
    if (row % 2 == 1) c.rect(left, y, chartWidth, kRow, "#f4f4f4");
    c.text(20, y + kRow / 2 + 4, name, kLabel);
  }
  const auto colours = actionColours(result);
  for (const auto& e : result.executed) {
    auto it = rows.find(e.vehicle);
    if (it == rows.end()) continue;
    const double y = rowsTop + kRow * static_cast<double>(it->second) + 5;
    std::string title = e.action;
    for (const auto& a : e.args) title += " " + a;
    title += ", " + fixed1(e.start) + "-" + fixed1(e.end) + " s";
    if (!e.success) title += ", failed";
    c.rect(T(e.start), y, std::max(1.0, T(e.end) - T(e.start)), kRow - 10, colours.at(e.action),
           e.success ? "#333" : palette::kVermillion, e.success ? 0.5 : 2.5, title);
  }
  for (std::size_t i = 0; i < result.replanEvents.size(); ++i) {
    const double x = T(result.replanEvents[i].time);
    const double labelY = rowsTop - 4 - 12 * static_cast<double>(levelOf[i]);
    c.line(x, labelY + 2, x, rowsBottom, "#222", 1, "3,2");
    c.text(x, labelY, std::to_string(i + 1), kMarker, Canvas::Anchor::Middle);
  }
  // Time axis at round values.
  c.line(left, rowsBottom, left + chartWidth, rowsBottom, "#666", 1);
  for (double t : roundTicks(0, span, 11)) {
    c.line(T(t), rowsBottom, T(t), rowsBottom + 4, "#666", 1);
    c.text(T(t), rowsBottom + 16, tickLabel(t), kTick, Canvas::Anchor::Middle, "#222", kTickClass);
  }
  c.text(left + chartWidth / 2, rowsBottom + 34, "mission time (s)", kLabel,
         Canvas::Anchor::Middle);

  // Legend: one entry per action shown, the failure outline and the replan marker, flowed
  // into lines as wide as the chart.
  double x = left, y = rowsBottom + 58;
  const auto place = [&](double entryWidth) {
    if (x > left && x + entryWidth > left + chartWidth) {
      x = left;
      y += 20;
    }
    const double at = x;
    x += entryWidth + 18;
    return at;
  };
  for (const auto& action : actionsShown(result)) {
    const double at = place(18 + textWidth(action, kLabel));
    c.rect(at, y - 10, 12, 12, colours.at(action), "#333", 0.5);
    c.text(at + 18, y, action, kLabel);
  }
  bool failed = false;
  for (const auto& e : result.executed) failed = failed || !e.success;
  if (failed) {
    const std::string label = "failed or stopped (outline)";
    const double at = place(18 + textWidth(label, kLabel));
    c.rect(at, y - 10, 12, 12, "white", palette::kVermillion, 2.5);
    c.text(at + 18, y, label, kLabel);
  }
  if (!result.replanEvents.empty()) {
    const std::string label = "replan n (reasons listed below)";
    const double at = place(18 + textWidth(label, kLabel));
    c.line(at + 6, y - 12, at + 6, y + 2, "#222", 1, "3,2");
    c.text(at + 18, y, label, kLabel);
  }
  return y + 10;
}

double drawList(Canvas& c, const std::string& heading, const std::vector<std::string>& lines,
                double left, double top, double width, std::size_t maxLines) {
  if (lines.empty()) return top;
  double y = top + 14;
  c.text(left, y, heading, kLabel + 1, Canvas::Anchor::Start, "#222", "font-weight=\"bold\"");
  y += 6;
  for (std::size_t i = 0; i < lines.size() && i < maxLines; ++i) {
    y += 17;
    c.text(left, y, fitted(lines[i], width, kTick), kTick);
  }
  if (lines.size() > maxLines) {
    y += 17;
    c.text(left, y,
           "... and " + std::to_string(lines.size() - maxLines) + " more (the mission log has all)",
           kTick);
  }
  return y + 8;
}

}  // namespace ontoplan::sim::detail
