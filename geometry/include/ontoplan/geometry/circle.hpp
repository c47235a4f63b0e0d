#pragma once
// Circles fitted to sonar returns: centre, radius, their uncertainty and how much of the circle
// the points cover.
#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace ontoplan::geometry {

using Points2 = std::vector<Eigen::Vector2d>;

/// A circle estimated from points on (part of) its circumference.
struct CircleFit {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0;
  /// Covariance of (centre x, centre y, radius); the radius row and column are zero when the
  /// radius was given rather than fitted.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  /// Root mean square of the geometric residuals |p - c| - r.
  double rmsResidual = 0;
  /// Angle in radians of the circle the points cover: 2*pi minus the largest angular gap.
  double arcAngle = 0;
  std::size_t pointCount = 0;
  bool radiusFixed = false;
};

struct CircleFitOptions {
  /// Fit the centre alone with this radius (a pillar's radius known from the ontology).
  std::optional<double> knownRadius;
  /// Iterations of the geometric (Levenberg-Marquardt) refinement.
  int maxIterations = 100;
};

/// The algebraic "hyper" fit (Al-Sharadqah and Chernov, 2009): unbiased to second order on
/// partial arcs. Needs 3 points not on one line; nullopt otherwise.
std::optional<CircleFit> hyperFit(std::span<const Eigen::Vector2d> points);

/// Hyper fit refined by minimising the geometric residuals (Levenberg-Marquardt), with the
/// covariance of the estimate and the arc coverage. With a known radius, the centre alone is
/// fitted (needs 2 points). nullopt when the points determine no circle.
std::optional<CircleFit> fitCircle(std::span<const Eigen::Vector2d> points,
                                   const CircleFitOptions& options = {});

/// Angle (radians) of the circle around `centre` that the points cover: 2*pi minus the largest
/// gap between consecutive point bearings; 0 for fewer than two points.
double arcCoverage(std::span<const Eigen::Vector2d> points, const Eigen::Vector2d& centre);

}  // namespace ontoplan::geometry
