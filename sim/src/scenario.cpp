// Scenario files (TOML through toml++); the only translation unit that includes toml++.
#include "ontoplan/sim/scenario.hpp"

#include <toml++/toml.h>
#include <cmath>
#include <set>
#include <sstream>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/pddl/writer.hpp"

namespace ontoplan::sim {
namespace {

/// Collects every problem of a file with its position.
struct Checker {
  std::string file;
  std::vector<base::Diagnostic> errors;

  void error(const toml::node& at, std::string message) { error(at.source(), std::move(message)); }
  void error(const toml::source_region& at, std::string message) {
    errors.push_back({file, static_cast<unsigned>(at.begin.line),
                      static_cast<unsigned>(at.begin.column), std::move(message)});
  }

  void allowOnly(const toml::table& table, std::set<std::string> keys, const std::string& what) {
    for (const auto& [key, value] : table)
      if (!keys.count(std::string(key.str())))
        error(key.source(), "unknown key '" + std::string(key.str()) + "' in " + what);
  }

  bool number(const toml::table& t, const char* key, double& out, double lo = -1e9,
              double hi = 1e9) {
    const toml::node* n = t.get(key);
    if (!n) return false;
    if (auto v = n->value<double>()) {
      if (!std::isfinite(*v) || *v < lo || *v > hi) {
        std::ostringstream range;
        range << key << " must be between " << lo << " and " << hi;
        error(*n, range.str());
        return false;
      }
      out = *v;
      return true;
    }
    error(*n, std::string(key) + " must be a number");
    return false;
  }

  template <int N>
  bool vector(const toml::table& t, const char* key, Eigen::Matrix<double, N, 1>& out) {
    const toml::node* n = t.get(key);
    if (!n) return false;
    const toml::array* a = n->as_array();
    if (!a || a->size() != N) {
      error(*n, std::string(key) + " must be an array of " + std::to_string(N) + " numbers");
      return false;
    }
    for (int i = 0; i < N; ++i) {
      auto v = a->get(static_cast<std::size_t>(i))->value<double>();
      if (!v || !std::isfinite(*v)) {
        error(*a->get(static_cast<std::size_t>(i)), std::string(key) + " must hold numbers");
        return false;
      }
      out(i) = *v;
    }
    return true;
  }

  const toml::table* table(const toml::table& t, const char* key) {
    const toml::node* n = t.get(key);
    if (!n) return nullptr;
    if (!n->is_table()) error(*n, std::string(key) + " must be a table");
    return n->as_table();
  }

  /// An array of tables ([[key]]); nullptr when absent.
  const toml::array* tables(const toml::table& t, const char* key) {
    const toml::node* n = t.get(key);
    if (!n) return nullptr;
    const toml::array* a = n->as_array();
    if (!a || !a->is_array_of_tables()) {
      error(*n, std::string(key) + " must be written [[" + key + "]]");
      return nullptr;
    }
    return a;
  }
};

}  // namespace

Scenario parseScenario(std::string_view text, std::string_view file) {
  toml::table root;
  try {
    root = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    throw base::InputError({{std::string(file), static_cast<unsigned>(where.line),
                             static_cast<unsigned>(where.column), std::string(e.description())}});
  }
  Checker c{std::string(file), {}};
  Scenario s;
  c.allowOnly(root,
              {"name", "seed", "site", "sonar", "current", "faults", "pillar", "wall", "vehicle"},
              "the scenario");
  if (const toml::node* n = root.get("name")) {
    if (auto v = n->value<std::string>())
      s.name = *v;
    else
      c.error(*n, "name must be a string");
  }
  if (const toml::node* n = root.get("seed")) {
    auto v = n->value<std::int64_t>();
    if (v && *v >= 0)
      s.seed = static_cast<std::uint64_t>(*v);
    else
      c.error(*n, "seed must be a non-negative integer");
  }
  if (const auto* site = c.table(root, "site")) {
    c.allowOnly(*site, {"min", "max", "travel_depth", "roadmap_vertices"}, "[site]");
    c.vector<3>(*site, "min", s.siteMin);
    c.vector<3>(*site, "max", s.siteMax);
    c.number(*site, "travel_depth", s.travelDepth);
    double vertices = static_cast<double>(s.roadmapVertices);
    if (c.number(*site, "roadmap_vertices", vertices, 2, 5000))
      s.roadmapVertices = static_cast<std::size_t>(vertices);
    if ((s.siteMin.array() >= s.siteMax.array()).any())
      c.error(*site, "[site] min must be below max on every axis");
    else if (s.travelDepth <= s.siteMin.z() || s.travelDepth >= s.siteMax.z())
      c.error(*site, "travel_depth must lie inside the site's depth range");
  }
  if (const auto* sonar = c.table(root, "sonar")) {
    c.allowOnly(*sonar, {"range", "noise", "rays", "slices"}, "[sonar]");
    c.number(*sonar, "range", s.sonarRange, 1, 200);
    c.number(*sonar, "noise", s.sonarNoise, 0, 1);
    double rays = static_cast<double>(s.sonarRays);
    if (c.number(*sonar, "rays", rays, 8, 10000)) s.sonarRays = static_cast<std::size_t>(rays);
    if (const toml::node* n = sonar->get("slices")) {
      const toml::array* a = n->as_array();
      s.sliceOffsets.clear();
      if (!a || a->empty()) c.error(*n, "slices must be a non-empty array of depth offsets");
      if (a)
        for (const auto& e : *a) {
          if (auto v = e.value<double>())
            s.sliceOffsets.push_back(*v);
          else
            c.error(e, "slices must hold numbers");
        }
    }
  }
  if (const auto* current = c.table(root, "current")) {
    c.allowOnly(*current, {"velocity"}, "[current]");
    c.vector<2>(*current, "velocity", s.current);
  }
  if (const auto* faults = c.table(root, "faults")) {
    c.allowOnly(*faults, {"action_failure_rate", "action_stall_rate"}, "[faults]");
    c.number(*faults, "action_failure_rate", s.actionFailureRate, 0, 0.9);
    c.number(*faults, "action_stall_rate", s.actionStallRate, 0, 0.9);
  }
  if (const auto* pillars = c.tables(root, "pillar"))
    for (const auto& node : *pillars) {
      const auto& t = *node.as_table();
      c.allowOnly(t, {"x", "y", "radius", "top"}, "[[pillar]]");
      PillarSpec p;
      p.top = s.siteMax.z() - 2;
      if (!t.get("x") || !t.get("y")) c.error(node, "a pillar needs x and y");
      c.number(t, "x", p.centre.x());
      c.number(t, "y", p.centre.y());
      c.number(t, "radius", p.radius, 0.05, 50);
      c.number(t, "top", p.top);
      // The whole pillar stands inside the site (else it fails later, far from its cause).
      if (t.get("x") && t.get("y") &&
          (p.centre.x() - p.radius < s.siteMin.x() || p.centre.x() + p.radius > s.siteMax.x() ||
           p.centre.y() - p.radius < s.siteMin.y() || p.centre.y() + p.radius > s.siteMax.y()))
        c.error(node, "the pillar at (" + pddl::formatNumber(p.centre.x()) + ", " +
                          pddl::formatNumber(p.centre.y()) + ") radius " +
                          pddl::formatNumber(p.radius) + " is not inside the site");
      s.pillars.push_back(p);
    }
  if (const auto* walls = c.tables(root, "wall"))
    for (const auto& node : *walls) {
      const auto& t = *node.as_table();
      c.allowOnly(t, {"from", "to", "thickness", "top", "appears_at"}, "[[wall]]");
      WallSpec w;
      w.top = s.siteMax.z() - 2;
      if (!t.get("from") || !t.get("to")) c.error(node, "a wall needs from and to");
      c.vector<2>(t, "from", w.from);
      c.vector<2>(t, "to", w.to);
      c.number(t, "thickness", w.thickness, 0.01, 50);
      c.number(t, "top", w.top);
      c.number(t, "appears_at", w.appearsAt, 0, 1e7);
      s.walls.push_back(w);
    }
  if (const auto* vehicles = c.tables(root, "vehicle"))
    for (const auto& node : *vehicles) {
      const auto& t = *node.as_table();
      c.allowOnly(t, {"name", "start", "speed", "drift"}, "[[vehicle]]");
      VehicleSpec v;
      v.name = "auv" + std::to_string(s.vehicles.size());
      if (const toml::node* n = t.get("name")) {
        auto name = n->value<std::string>();
        if (name && !name->empty() && name->find_first_of(" \t()") == std::string::npos)
          v.name = *name;
        else
          c.error(*n, "a vehicle name must be a non-empty word");
        for (const auto& other : s.vehicles)
          if (name && other.name == *name) c.error(*n, "two vehicles are named " + *name);
      }
      if (!t.get("start")) c.error(node, "a vehicle needs start = [x, y]");
      c.vector<2>(t, "start", v.start);
      c.number(t, "speed", v.speed, 0.01, 20);
      c.number(t, "drift", v.drift, 0, 10);
      s.vehicles.push_back(v);
    }
  if (s.vehicles.size() != 2 && c.errors.empty())
    c.errors.push_back({std::string(file), 1, 1,
                        "the mission needs exactly two [[vehicle]] entries (one lights while "
                        "the other observes); found " +
                            std::to_string(s.vehicles.size())});
  if (!c.errors.empty()) throw base::InputError(std::move(c.errors));
  return s;
}

Scenario loadScenario(const std::string& path) {
  return parseScenario(base::readFile(path), path);
}

std::string_view defaultScenarioText() {
  return R"(# The default mission: a 40 x 40 m site with two pillars, two vehicles.
name = "two pillars"
seed = 1

[site]
min = [-20.0, -20.0, -12.0]
max = [20.0, 20.0, 0.0]
travel_depth = -6.0
roadmap_vertices = 40

[sonar]
range = 30.0
noise = 0.02
rays = 3600
slices = [-1.5, 0.0, 1.5]

[[pillar]]
x = -5.0
y = 4.0
radius = 0.6

[[pillar]]
x = 6.0
y = -3.0
radius = 0.8

[[vehicle]]
name = "auv0"
start = [-15.0, -15.0]
speed = 0.5

[[vehicle]]
name = "auv1"
start = [15.0, 15.0]
speed = 0.5
)";
}

}  // namespace ontoplan::sim
