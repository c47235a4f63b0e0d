// Arc coverage: how much of a circle a set of points spans, from their bearings.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "ontoplan/geometry/circle.hpp"

namespace ontoplan::geometry {

double arcCoverage(std::span<const Eigen::Vector2d> points, const Eigen::Vector2d& centre) {
  if (points.size() < 2) return 0;
  std::vector<double> bearings;
  bearings.reserve(points.size());
  for (const auto& p : points)
    bearings.push_back(std::atan2(p.y() - centre.y(), p.x() - centre.x()));
  std::sort(bearings.begin(), bearings.end());
  const double twoPi = 2 * std::numbers::pi;
  double largestGap = bearings.front() + twoPi - bearings.back();
  for (std::size_t i = 1; i < bearings.size(); ++i)
    largestGap = std::max(largestGap, bearings[i] - bearings[i - 1]);
  return twoPi - largestGap;
}

}  // namespace ontoplan::geometry
