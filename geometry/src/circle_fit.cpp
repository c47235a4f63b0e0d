// Circle fitting: the algebraic hyper fit as a start, then Levenberg-Marquardt (Eigen's
// unsupported module) on the geometric residuals, with the covariance from the Jacobian.
// This is the one translation unit of geometry/ that instantiates Eigen's solvers.
#include <Eigen/Dense>
#include <cmath>
#include <unsupported/Eigen/LevenbergMarquardt>

#include "ontoplan/geometry/circle.hpp"

namespace ontoplan::geometry {
namespace {

/// Geometric residuals |p_i - c| - r of a circle; parameters (cx, cy, r), or (cx, cy) with a
/// fixed radius.
struct CircleResiduals : Eigen::DenseFunctor<double> {
  CircleResiduals(std::span<const Eigen::Vector2d> points, std::optional<double> fixedRadius)
      : Eigen::DenseFunctor<double>(fixedRadius ? 2 : 3, static_cast<int>(points.size())),
        points(points),
        fixedRadius(fixedRadius) {}

  int operator()(const InputType& x, ValueType& f) const {
    const double r = fixedRadius ? *fixedRadius : x(2);
    for (std::size_t i = 0; i < points.size(); ++i)
      f(static_cast<Eigen::Index>(i)) = (points[i] - x.head<2>()).norm() - r;
    return 0;
  }

  int df(const InputType& x, JacobianType& jac) const {
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto row = static_cast<Eigen::Index>(i);
      const Eigen::Vector2d d = points[i] - x.head<2>();
      const double n = d.norm();
      if (n > 0) {
        jac(row, 0) = -d.x() / n;
        jac(row, 1) = -d.y() / n;
      } else {
        jac(row, 0) = jac(row, 1) = 0;
      }
      if (!fixedRadius) jac(row, 2) = -1;
    }
    return 0;
  }

  std::span<const Eigen::Vector2d> points;
  std::optional<double> fixedRadius;
};

bool finite(const Eigen::Vector2d& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y());
}

}  // namespace

std::optional<CircleFit> hyperFit(std::span<const Eigen::Vector2d> points) {
  const auto n = static_cast<Eigen::Index>(points.size());
  if (n < 3) return std::nullopt;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(n);
  double spread = 0;
  for (const auto& p : points) spread += (p - mean).squaredNorm();
  spread = std::sqrt(spread / static_cast<double>(n));
  if (!(spread > 0) || !std::isfinite(spread)) return std::nullopt;

  // Centred and scaled design matrix [z x y 1], z = x^2 + y^2.
  Eigen::MatrixXd design(n, 4);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector2d q = (points[static_cast<std::size_t>(i)] - mean) / spread;
    design.row(i) << q.squaredNorm(), q.x(), q.y(), 1.0;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(design, Eigen::ComputeFullV);
  Eigen::Vector4d singular = Eigen::Vector4d::Zero();  // three points: the fourth is zero
  singular.head(svd.singularValues().size()) = svd.singularValues();
  const Eigen::Matrix4d v = svd.matrixV();
  Eigen::Vector4d a;
  if (singular(3) / singular(0) < 1e-12) {
    a = v.col(3);  // the points lie exactly on a circle (or a line)
  } else {
    // Hyper constraint matrix for centred data; its inverse is explicit.
    const double zMean = design.col(0).mean();
    Eigen::Matrix4d constraint;
    constraint << 8 * zMean, 0, 0, 2, 0, 1, 0, 0, 0, 0, 1, 0, 2, 0, 0, 0;
    const Eigen::Matrix4d w = v * singular.asDiagonal() * v.transpose();
    const Eigen::Matrix4d m = w * constraint.inverse() * w;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(0.5 * (m + m.transpose()));
    if (eigen.info() != Eigen::Success) return std::nullopt;
    // Eigenvalues ascending: the constraint is indefinite, so the first is negative and the
    // second is the smallest positive one, the solution.
    a = w.colPivHouseholderQr().solve(eigen.eigenvectors().col(1));
  }
  if (!(std::abs(a(0)) > 1e-12 * a.norm())) return std::nullopt;  // a line, not a circle
  CircleFit fit;
  fit.centre = mean + spread * Eigen::Vector2d(-a(1) / (2 * a(0)), -a(2) / (2 * a(0)));
  const double disc = a(1) * a(1) + a(2) * a(2) - 4 * a(0) * a(3);
  if (!(disc > 0)) return std::nullopt;
  fit.radius = spread * std::sqrt(disc) / (2 * std::abs(a(0)));
  if (!finite(fit.centre) || !std::isfinite(fit.radius)) return std::nullopt;
  fit.pointCount = points.size();
  double sum = 0;
  for (const auto& p : points) sum += std::pow((p - fit.centre).norm() - fit.radius, 2);
  fit.rmsResidual = std::sqrt(sum / static_cast<double>(n));
  fit.arcAngle = arcCoverage(points, fit.centre);
  return fit;
}

std::optional<CircleFit> fitCircle(std::span<const Eigen::Vector2d> points,
                                   const CircleFitOptions& options) {
  const std::optional<double> fixedRadius = options.knownRadius;
  if (fixedRadius && !(*fixedRadius > 0)) return std::nullopt;
  const std::size_t parameters = fixedRadius ? 2 : 3;
  if (points.size() < parameters) return std::nullopt;
  for (const auto& p : points)
    if (!finite(p)) return std::nullopt;

  // Starting point: the hyper fit; with a known radius, the point at that radius from the
  // points' mean towards the hyper centre (the hyper centre itself may be far off on short arcs).
  std::optional<CircleFit> start = hyperFit(points);
  if (!start && !fixedRadius) return std::nullopt;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::VectorXd x(parameters);
  if (fixedRadius) {
    Eigen::Vector2d towards =
        start ? Eigen::Vector2d(start->centre - mean) : Eigen::Vector2d::Zero();
    if (!(towards.norm() > 0)) {
      // Two points, or a straight run: start on the perpendicular of the run.
      const Eigen::Vector2d run = points.back() - points.front();
      towards = Eigen::Vector2d(-run.y(), run.x());
      if (!(towards.norm() > 0)) towards = Eigen::Vector2d::UnitX();
    }
    x.head<2>() = mean + *fixedRadius * towards.normalized();
  } else {
    x << start->centre.x(), start->centre.y(), start->radius;
  }

  CircleResiduals residuals(points, fixedRadius);
  Eigen::VectorXd f(static_cast<Eigen::Index>(points.size()));
  const auto refine = [&](Eigen::VectorXd& at) {
    Eigen::LevenbergMarquardt<CircleResiduals> lm(residuals);
    lm.setMaxfev(options.maxIterations);
    const Eigen::VectorXd before = at;
    lm.minimize(at);
    if (!std::isfinite(at.norm())) at = before;
    residuals(at, f);
    return f.squaredNorm();
  };
  const double cost = refine(x);
  if (fixedRadius) {
    // On a short arc the side of the centre is ambiguous for the start: try the mirror image
    // of the start through the points' mean too and keep the better fit.
    Eigen::VectorXd mirrored = x;
    mirrored.head<2>() = 2 * mean - Eigen::Vector2d(x.head<2>());
    if (refine(mirrored) < cost) x = mirrored;
  }

  CircleFit fit;
  fit.centre = x.head<2>();
  fit.radius = fixedRadius ? *fixedRadius : std::abs(x(2));
  fit.radiusFixed = fixedRadius.has_value();
  fit.pointCount = points.size();
  residuals(x, f);
  fit.rmsResidual = std::sqrt(f.squaredNorm() / static_cast<double>(points.size()));
  fit.arcAngle = arcCoverage(points, fit.centre);

  // Covariance sigma^2 (J^T J)^-1 with sigma^2 estimated from the residuals.
  Eigen::MatrixXd jac(static_cast<Eigen::Index>(points.size()),
                      static_cast<Eigen::Index>(parameters));
  residuals.df(x, jac);
  const Eigen::MatrixXd normal = jac.transpose() * jac;
  const std::size_t dof = points.size() > parameters ? points.size() - parameters : 1;
  const double sigma2 = f.squaredNorm() / static_cast<double>(dof);
  Eigen::FullPivLU<Eigen::MatrixXd> lu(normal);
  if (lu.isInvertible()) {
    const Eigen::MatrixXd cov = sigma2 * lu.inverse();
    fit.covariance.topLeftCorner(parameters, parameters) = cov;
  } else {
    fit.covariance.setConstant(std::numeric_limits<double>::infinity());
  }
  if (!finite(fit.centre) || !std::isfinite(fit.radius)) return std::nullopt;
  return fit;
}

}  // namespace ontoplan::geometry
