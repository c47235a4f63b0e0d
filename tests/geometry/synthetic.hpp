#pragma once
// Synthetic geometry for the geometry tests and benchmarks: arcs, walls, noise, with a seed.
#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace ontoplan::geometry::testing {

/// `count` points evenly spread on the arc [from, from + span] (radians) of a circle, with
/// Gaussian radial noise of deviation `noise`.
inline std::vector<Eigen::Vector2d> arc(const Eigen::Vector2d& centre, double radius, double from,
                                        double span, std::size_t count, double noise,
                                        std::mt19937& rng) {
  std::normal_distribution<double> gauss(0, noise > 0 ? noise : 1);
  std::vector<Eigen::Vector2d> points;
  for (std::size_t i = 0; i < count; ++i) {
    const double t = count > 1 ? static_cast<double>(i) / static_cast<double>(count - 1) : 0.5;
    const double angle = from + t * span;
    const double r = radius + (noise > 0 ? gauss(rng) : 0);
    points.emplace_back(centre.x() + r * std::cos(angle), centre.y() + r * std::sin(angle));
  }
  return points;
}

/// Points every `spacing` on the segment a-b, with Gaussian noise across it.
inline std::vector<Eigen::Vector2d> wall(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                         double spacing, double noise, std::mt19937& rng) {
  std::normal_distribution<double> gauss(0, noise > 0 ? noise : 1);
  const Eigen::Vector2d d = b - a;
  const Eigen::Vector2d n = Eigen::Vector2d(-d.y(), d.x()).normalized();
  std::vector<Eigen::Vector2d> points;
  const int steps = static_cast<int>(std::ceil(d.norm() / spacing));
  for (int i = 0; i <= steps; ++i)
    points.push_back(a + d * (static_cast<double>(i) / steps) + n * (noise > 0 ? gauss(rng) : 0));
  return points;
}

}  // namespace ontoplan::geometry::testing
