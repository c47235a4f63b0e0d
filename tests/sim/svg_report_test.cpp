// The mission report read back from its own SVG: no two labels overlap (their boxes estimated
// from the font size with per-character widths wider than DejaVu Sans's), everything lies on the
// page, axis ticks fall on round values, every symbol and action drawn is in a legend, and the
// action colours stay apart for red-green colour blindness.
#include "ontoplan/sim/svg_report.hpp"

#include "ontoplan/compiler/kb_compiler.hpp"
#include "ontoplan/pddl/parser.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace ontoplan::sim {
namespace {

struct TextBox {
  std::string text;
  double x0, y0, x1, y1;
  double x, y;
  std::string anchor;
  bool tick = false;  // an axis's tick label
};

// An upper bound of DejaVu Sans's advance widths, in em, by character class.
double charWidth(unsigned char c) {
  if (c == ' ') return 0.33;
  if (c == 'm' || c == 'w' || c == 'M' || c == 'W') return 1.0;
  if (std::isupper(c)) return 0.8;
  if (c == 'i' || c == 'l' || c == 'j' || c == '.' || c == ',' || c == ':' || c == '\'')
    return 0.34;
  if (c == 't' || c == 'r' || c == 'f' || c == '(' || c == ')' || c == '-') return 0.45;
  return 0.66;
}

std::string unescape(std::string s) {
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&amp;", "&"}}) {
    for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
      s.replace(at, from.size(), to);
  }
  return s;
}

std::vector<TextBox> textBoxes(const std::string& svg) {
  static const std::regex text(
      R"re(<text x="([-0-9.]+)" y="([-0-9.]+)" font-size="([0-9.]+)" text-anchor="(\w+)"[^>]*?(transform="rotate\(-90[^"]*")?[^>]*>([^<]*)</text>)re");
  std::vector<TextBox> out;
  for (std::sregex_iterator it(svg.begin(), svg.end(), text), end; it != end; ++it) {
    const auto& m = *it;
    TextBox b;
    b.x = std::stod(m[1]);
    b.y = std::stod(m[2]);
    const double size = std::stod(m[3]);
    b.anchor = m[4];
    b.text = unescape(m[6]);
    b.tick = m.str(0).find("class=\"tick\"") != std::string::npos;
    double w = 0;
    for (unsigned char c : b.text) w += (c & 0xC0) == 0x80 ? 0 : charWidth(c) * size;
    if (m[5].matched) {  // rotated a quarter turn about its anchor point
      b.x0 = b.x - 0.8 * size;
      b.x1 = b.x + 0.25 * size;
      b.y0 = b.y - w / 2;
      b.y1 = b.y + w / 2;
    } else {
      b.x0 = b.anchor == "start" ? b.x : b.anchor == "middle" ? b.x - w / 2 : b.x - w;
      b.x1 = b.x0 + w;
      b.y0 = b.y - 0.8 * size;
      b.y1 = b.y + 0.25 * size;
    }
    out.push_back(b);
  }
  return out;
}

std::array<double, 2> pageSize(const std::string& svg) {
  std::smatch m;
  EXPECT_TRUE(std::regex_search(
      svg, m, std::regex(R"re(<svg [^>]*width="([0-9.]+)" height="([0-9.]+)")re")));
  return {std::stod(m[1]), std::stod(m[2])};
}

void expectReadable(const std::string& svg) {
  const auto boxes = textBoxes(svg);
  ASSERT_GT(boxes.size(), 20u);
  const auto [width, height] = pageSize(svg);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const auto& a = boxes[i];
    EXPECT_GE(a.x0, 0) << a.text;
    EXPECT_LE(a.x1, width) << a.text;
    EXPECT_GE(a.y0, 0) << a.text;
    EXPECT_LE(a.y1, height) << a.text;
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      const auto& b = boxes[j];
      const bool overlap = a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
      EXPECT_FALSE(overlap) << "'" << a.text << "' at (" << a.x << ", " << a.y << ") and '"
                            << b.text << "' at (" << b.x << ", " << b.y << ")";
    }
  }
  // Tick labels in a row (an x axis) or a right-aligned column (a y axis) are numbers that step
  // by a round value, each a multiple of it.
  std::map<std::string, std::vector<double>> axes;
  static const std::regex number(R"(-?[0-9]+(\.[0-9]+)?)");
  for (const auto& b : boxes) {
    if (!b.tick) continue;
    EXPECT_TRUE(std::regex_match(b.text, number)) << b.text;
    if (b.anchor == "middle") axes["row " + std::to_string(b.y)].push_back(std::stod(b.text));
    if (b.anchor == "end") axes["column " + std::to_string(b.x)].push_back(std::stod(b.text));
  }
  std::size_t checked = 0;
  for (const auto& [where, values] : axes) {
    if (values.size() < 3) continue;
    const double step = std::abs(values[1] - values[0]);
    const double power = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    const double mantissa = step / power;
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-6 || std::abs(mantissa - 2) < 1e-6 ||
                std::abs(mantissa - 5) < 1e-6)
        << where << ": step " << step;
    for (std::size_t k = 1; k < values.size(); ++k) {
      EXPECT_NEAR(std::abs(values[k] - values[k - 1]), step, 1e-9) << where;
      EXPECT_NEAR(std::remainder(values[k], step), 0, 1e-9) << where << ": " << values[k];
    }
    ++checked;
  }
  EXPECT_GE(checked, 3u);  // the map's two axes and the time axis
}

bool hasText(const std::string& svg, const std::string& text) {
  for (const auto& b : textBoxes(svg))
    if (b.text == text) return true;
  return false;
}

// sRGB hex to CIELAB, after simulating a dichromat (Vienot, Brettel and Mollon 1999) or not.
std::array<double, 3> lab(const std::string& hex, int simulate) {
  std::array<double, 3> rgb{};
  for (int k = 0; k < 3; ++k) {
    const double c = std::stoi(hex.substr(1 + 2 * k, 2), nullptr, 16) / 255.0;
    rgb[k] = c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  }
  if (simulate == 1) {  // protanopia
    const double r = 0.11238 * rgb[0] + 0.88762 * rgb[1],
                 b = 0.00401 * rgb[0] - 0.00401 * rgb[1] + rgb[2];
    rgb = {r, r, b};
  } else if (simulate == 2) {  // deuteranopia
    const double r = 0.29275 * rgb[0] + 0.70725 * rgb[1],
                 b = -0.02234 * rgb[0] + 0.02234 * rgb[1] + rgb[2];
    rgb = {r, r, b};
  }
  const double X = (0.4124 * rgb[0] + 0.3576 * rgb[1] + 0.1805 * rgb[2]) / 0.95047;
  const double Y = 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
  const double Z = (0.0193 * rgb[0] + 0.1192 * rgb[1] + 0.9505 * rgb[2]) / 1.08883;
  const auto f = [](double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116; };
  return {116 * f(Y) - 16, 500 * (f(X) - f(Y)), 200 * (f(Y) - f(Z))};
}

Scenario site() {
  return parseScenario(R"(
name = "report test"
[site]
min = [-12.0, -10.0, -10.0]
max = [37.0, 30.0, 0.0]
[[pillar]]
x = 0.0
y = 0.0
radius = 0.6
[[wall]]
from = [10.0, 10.0]
to = [20.0, 10.0]
appears_at = 40.0
[[vehicle]]
name = "auv0"
start = [-7.0, -7.0]
[[vehicle]]
name = "a_vehicle_with_a_long_name"
start = [7.0, 7.0]
)");
}

// A mission result made to crowd the report: every action, long and unknown names, failures,
// replans close together, unachieved goals.
MissionResult crowded() {
  MissionResult r;
  // The roles of the shipped domain's actions, as a mission has them (their colours).
  const std::string domains = std::string(ONTOPLAN_SOURCE) + "/pddl/domains/auv_inspection";
  r.actionRoles =
      pddl::parseMappingFile(domains + ".map", pddl::parseDomainFile(domains + ".pddl")).actions;
  r.missionTime = 557.3;
  r.actions = 60;
  const std::vector<std::string> actions = {"do_hover_fast",
                                            "do_hover_controlled",
                                            "correct_position",
                                            "observe_inspection_point",
                                            "observe_pillar",
                                            "illuminate_pillar",
                                            "a_custom_action_with_a_very_long_name_indeed",
                                            "scan"};
  for (int i = 0; i < 60; ++i)
    r.executed.push_back({i % 2 ? "auv0" : "a_vehicle_with_a_long_name",
                          actions[i % actions.size()],
                          {"w1", "w2"},
                          i * 9.0,
                          i * 9.0 + 8.5,
                          i % 7 != 3});
  for (int i = 0; i < 45; ++i)
    r.replanEvents.push_back({i < 20 ? 100 + i * 0.5 : 200 + i * 7.0, ReplanReason::ActionFailed,
                              "failure: observe_inspection_point c1_ip_" + std::to_string(i) +
                                  " c1_wp_ne by auv0, and a reason long enough to need cutting "
                                  "at the edge of the page so that it does not run off it"});
  r.unachieved = {"(>= (observed c9_ip_n) 1): no plan reaches it even alone"};
  r.circles = {{0.2, 0.1, 0.65}, {15, 20, 1.5}};
  r.circleIsPillar = {true, false};
  r.inspectionPoints = {{13, 20, -5}, {17, 20, -5}};
  r.waypoints = {{-7, -7, -5}, {7, 7, -5}, {20, 25, -5}};
  r.edges = {{0, 1}, {1, 2}};
  r.tracks["auv0"] = {{-7, -7, -5, 0}, {7, 7, -5, 100}};
  return r;
}

TEST(SvgReport, ACrowdedMissionStaysReadable) {
  MissionOptions o;
  o.seed = 42;
  const auto svg = svgReport(site(), o, crowded());
  expectReadable(svg);
  EXPECT_TRUE(hasText(svg, "Mission 'report test', seed 42, with pillar knowledge"));
  for (const char* label :
       {"observe_pillar", "illuminate_pillar", "a_custom_action_with_a_very_long_name_indeed",
        "failed or stopped (outline)", "pillar (true position)", "circle seen, taken for a pillar",
        "circle seen, not (yet) a pillar", "inspection point",
        "wall that appears during the mission", "roadmap waypoint and edge", "auv0: track, start",
        "x (m)", "y (m)", "mission time (s)"})
    EXPECT_TRUE(hasText(svg, label)) << label;
  // 40 replans listed, the rest counted.
  EXPECT_TRUE(hasText(svg, "... and 5 more (the mission log has all)"));
}

TEST(SvgReport, ActionColoursStayApartForColourBlindReaders) {
  const auto svg = svgReport(site(), MissionOptions{}, crowded());
  static const std::regex bar(R"re(<rect [^>]*fill="(#[0-9A-Fa-f]{6})"[^>]*><title>([a-z_]+) )re");
  std::map<std::string, std::string> colourOf;
  for (std::sregex_iterator it(svg.begin(), svg.end(), bar), end; it != end; ++it)
    colourOf[(*it)[2]] = (*it)[1];
  ASSERT_EQ(colourOf.size(), 8u);
  const std::vector<std::string> domain = {"do_hover_fast",    "do_hover_controlled",
                                           "correct_position", "observe_inspection_point",
                                           "observe_pillar",   "illuminate_pillar"};
  for (int vision = 0; vision < 3; ++vision)
    for (std::size_t i = 0; i < domain.size(); ++i)
      for (std::size_t j = i + 1; j < domain.size(); ++j) {
        const auto a = lab(colourOf[domain[i]], vision), b = lab(colourOf[domain[j]], vision);
        const double delta = std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
        EXPECT_GT(delta, 15) << domain[i] << " and " << domain[j] << " under vision " << vision;
      }
}

TEST(SvgReport, WithoutPillarKnowledgeTheTitleSaysSo) {
  MissionOptions o;
  o.pillarKnowledge = false;
  const auto svg = svgReport(site(), o, crowded());
  EXPECT_TRUE(
      hasText(svg, "Mission 'report test', seed 1, inspection points only (no pillar knowledge)"));
}

// A report written by `ontoplan mission --svg` (tests/cli/report_test.sh gives its path).
TEST(SvgReport, AGivenReportIsReadable) {
  const char* path = std::getenv("ONTOPLAN_REPORT_SVG");
  if (!path) GTEST_SKIP() << "ONTOPLAN_REPORT_SVG names no report";
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::stringstream text;
  text << in.rdbuf();
  expectReadable(text.str());
}

}  // namespace
}  // namespace ontoplan::sim
