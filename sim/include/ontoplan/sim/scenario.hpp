#pragma once
// A mission scenario: the site, its true structures (pillars, walls), the two vehicles, the
// sonar, currents and faults. Read from TOML (schema in sim/scenarios/README.md).
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace ontoplan::sim {

/// A vertical cylinder from the seabed to `top`.
struct PillarSpec {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.5;
  double top = -2;
};

/// A vertical slab from the seabed to `top`, between two points, that may appear mid-mission.
struct WallSpec {
  Eigen::Vector2d from = Eigen::Vector2d::Zero(), to = Eigen::Vector2d::Zero();
  double thickness = 0.3;
  double top = -2;
  /// Mission time (s) at which the wall exists; 0: from the start.
  double appearsAt = 0;
};

struct VehicleSpec {
  std::string name;
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  /// Speed of a fast hover (m/s); a controlled hover takes twice as long.
  double speed = 0.5;
  /// Standard deviation (m) of where a fast hover ends around its target.
  double drift = 0.3;
};

struct Scenario {
  std::string name = "unnamed";
  std::uint64_t seed = 1;
  Eigen::Vector3d siteMin = Eigen::Vector3d(-20, -20, -12);
  Eigen::Vector3d siteMax = Eigen::Vector3d(20, 20, 0);
  double travelDepth = -6;
  std::size_t roadmapVertices = 40;
  double sonarRange = 15;
  double sonarNoise = 0.02;
  std::size_t sonarRays = 3600;
  std::vector<double> sliceOffsets = {-1.5, 0, 1.5};
  Eigen::Vector2d current = Eigen::Vector2d::Zero();
  /// Fraction of actions that fail (a move aborts half way back, an observation sees nothing).
  double actionFailureRate = 0;
  /// Fraction of actions that stall (a thruster or sensor hangs): they never end by themselves,
  /// only when the executor's timeout cancels them.
  double actionStallRate = 0;
  std::vector<PillarSpec> pillars;
  std::vector<WallSpec> walls;
  std::vector<VehicleSpec> vehicles;
};

/// Parses a scenario; throws base::InputError with file:line:column for malformed TOML, unknown
/// keys, wrong types, out-of-range values and missing vehicles, all at once.
Scenario parseScenario(std::string_view text, std::string_view file = "<scenario>");
Scenario loadScenario(const std::string& path);
/// The scenario `ontoplan mission` runs when given none (two pillars, two vehicles).
std::string_view defaultScenarioText();

}  // namespace ontoplan::sim
