// Outline checks for circle candidates.
#include "outline_checks.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace ontoplan::geometry::detail {
namespace {

/// Sum of squared distances to the total-least-squares line, from running sums.
struct LineSums {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  void add(const Eigen::Vector2d& p, double sign = 1) {
    n += sign;
    sx += sign * p.x();
    sy += sign * p.y();
    sxx += sign * p.x() * p.x();
    sxy += sign * p.x() * p.y();
    syy += sign * p.y() * p.y();
  }
  double squaredResidual() const {
    if (n < 2) return 0;
    const double cxx = sxx - sx * sx / n, cxy = sxy - sx * sy / n, cyy = syy - sy * sy / n;
    // The smaller eigenvalue of the scatter matrix.
    const double mean = 0.5 * (cxx + cyy);
    const double spread = std::sqrt(0.25 * (cxx - cyy) * (cxx - cyy) + cxy * cxy);
    return std::max(0.0, mean - spread);
  }
};

}  // namespace

double lineResidual(std::span<const Eigen::Vector2d> points) {
  LineSums sums;
  for (const auto& p : points) sums.add(p);
  return std::sqrt(sums.squaredResidual() / std::max(1.0, sums.n));
}

double cornerResidual(std::span<const Eigen::Vector2d> points, const Eigen::Vector2d& centre) {
  constexpr std::size_t kMinRun = 3;
  if (points.size() < 2 * kMinRun) return std::numeric_limits<double>::infinity();
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d d = points[i] - centre;
    order.emplace_back(std::atan2(d.y(), d.x()), i);
  }
  std::sort(order.begin(), order.end());
  // An arc may straddle the angle's wrap: start the order after the widest gap.
  std::size_t first = 0;
  double widest = -1;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const double next =
        k + 1 < order.size() ? order[k + 1].first : order[0].first + 2 * std::numbers::pi;
    if (next - order[k].first > widest) {
      widest = next - order[k].first;
      first = (k + 1) % order.size();
    }
  }
  std::vector<Eigen::Vector2d> sorted;
  for (std::size_t k = 0; k < order.size(); ++k)
    sorted.push_back(points[order[(first + k) % order.size()].second]);
  LineSums left, right;
  for (const auto& p : sorted) right.add(p);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + kMinRun <= sorted.size(); ++k) {
    if (k >= kMinRun) best = std::min(best, left.squaredResidual() + right.squaredResidual());
    left.add(sorted[k]);
    right.add(sorted[k], -1);
  }
  return std::sqrt(best / static_cast<double>(points.size()));
}

bool consistentWithView(const CircleFit& fit, std::span<const Eigen::Vector2d> points,
                        const Eigen::Vector2d& origin, double fraction) {
  const Eigen::Vector2d axis = fit.centre - origin;
  const double distance = axis.norm();
  if (distance <= fit.radius) return false;  // the sensor inside its own circle
  const double halfCone = std::asin(fit.radius / distance);
  // Points further round than the tangent points, with a margin for noise, are hidden.
  const double visible = std::acos(fit.radius / distance) + 10 * std::numbers::pi / 180;
  const Eigen::Vector2d towardSensor = -axis / distance;
  std::size_t hidden = 0;
  double lo = 0, hi = 0;
  for (const auto& p : points) {
    const Eigen::Vector2d ray = p - origin;
    const double bearing =
        std::atan2(axis.x() * ray.y() - axis.y() * ray.x(), axis.dot(ray));  // from the axis
    lo = std::min(lo, bearing);
    hi = std::max(hi, bearing);
    const Eigen::Vector2d radial = (p - fit.centre).normalized();
    if (std::acos(std::clamp(radial.dot(towardSensor), -1.0, 1.0)) > visible) ++hidden;
  }
  return static_cast<double>(hidden) <= 0.05 * static_cast<double>(points.size()) &&
         hi - lo >= fraction * 2 * halfCone;
}

}  // namespace ontoplan::geometry::detail
