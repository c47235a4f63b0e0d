#pragma once
// The true world of a simulated mission (what the vehicles do not know): pillars, walls that
// may appear mid-mission, the seabed; ray casting for the sonar and lines of sight.
#include <Eigen/Core>
#include <optional>
#include <random>
#include <vector>

#include "ontoplan/sim/scenario.hpp"

namespace ontoplan::sim {

/// The returns of one sonar ping: per horizontal slice, its origin, the 2D points of the
/// returns (for the circle fitter) and the 3D hits and no-return directions (for the map).
struct SonarSlice {
  Eigen::Vector3d origin;
  std::vector<Eigen::Vector2d> points;
  std::vector<Eigen::Vector3d> hits, misses;
};

class TrueScene {
 public:
  explicit TrueScene(const Scenario& scenario) : scenario_(scenario) {}

  /// Distance along the unit direction from `origin` to the first surface present at `time`,
  /// if within `maxRange`.
  std::optional<double> cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                             double maxRange, double time) const;
  /// Nothing solid between a and b (up to `slack` short of b) at `time`.
  bool lineOfSight(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double time,
                   double slack = 0.05) const;
  /// Distance from p to the nearest solid present at `time`.
  double clearance(const Eigen::Vector3d& p, double time) const;

  /// A ping from `origin`: horizontal rays all around in each slice of the scenario, with
  /// Gaussian range noise.
  std::vector<SonarSlice> ping(const Eigen::Vector3d& origin, double time,
                               std::mt19937_64& rng) const;

  const Scenario& scenario() const { return scenario_; }

 private:
  const Scenario& scenario_;
};

}  // namespace ontoplan::sim
