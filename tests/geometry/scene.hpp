#pragma once
// A tiny analytic scene (vertical cylinders and boxes) and a ray caster that plays the sonar,
// for the world-model, roadmap and visibility tests and benchmarks.
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

namespace ontoplan::geometry::testing {

struct Cylinder {
  Eigen::Vector2d centre;
  double radius, zMin, zMax;
};
struct Block {
  Eigen::Vector3d min, max;
};

struct Scene {
  std::vector<Cylinder> cylinders;
  std::vector<Block> blocks;

  /// Distance along the unit direction d from o to the first surface, if within maxRange.
  std::optional<double> cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                             double maxRange) const {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& c : cylinders) {
      const Eigen::Vector2d oc(o.x() - c.centre.x(), o.y() - c.centre.y());
      const double a = d.x() * d.x() + d.y() * d.y();
      if (a < 1e-12) continue;
      const double b = 2 * (oc.x() * d.x() + oc.y() * d.y());
      const double k = oc.squaredNorm() - c.radius * c.radius;
      const double disc = b * b - 4 * a * k;
      if (disc < 0) continue;
      const double t = (-b - std::sqrt(disc)) / (2 * a);
      const double z = o.z() + t * d.z();
      if (t > 0 && z >= c.zMin && z <= c.zMax) best = std::min(best, t);
    }
    for (const auto& bl : blocks) {
      double t0 = 0, t1 = std::numeric_limits<double>::infinity();
      bool miss = false;
      for (int i = 0; i < 3 && !miss; ++i) {
        if (std::abs(d(i)) < 1e-12) {
          if (o(i) < bl.min(i) || o(i) > bl.max(i)) miss = true;
          continue;
        }
        double ta = (bl.min(i) - o(i)) / d(i), tb = (bl.max(i) - o(i)) / d(i);
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1) miss = true;
      }
      if (!miss && t0 > 0) best = std::min(best, t0);
    }
    if (best <= maxRange) return best;
    return std::nullopt;
  }

  /// Distance from p to the nearest solid (0 inside).
  double clearance(const Eigen::Vector3d& p) const {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& c : cylinders) {
      const double radial =
          std::max(0.0, std::hypot(p.x() - c.centre.x(), p.y() - c.centre.y()) - c.radius);
      const double vertical = std::max({0.0, c.zMin - p.z(), p.z() - c.zMax});
      best = std::min(best, std::hypot(radial, vertical));
    }
    for (const auto& b : blocks) {
      const Eigen::Vector3d q = p.cwiseMax(b.min).cwiseMin(b.max);
      best = std::min(best, (p - q).norm());
    }
    return best;
  }
};

/// A ping from `origin`: `azimuths` rays around the vertical axis at each elevation.
struct Ping {
  std::vector<Eigen::Vector3d> hits, misses;
};
inline Ping ping(const Scene& scene, const Eigen::Vector3d& origin, int azimuths,
                 const std::vector<double>& elevations, double maxRange) {
  Ping result;
  for (double elevation : elevations)
    for (int i = 0; i < azimuths; ++i) {
      const double a = 2 * std::numbers::pi * i / azimuths;
      const Eigen::Vector3d d(std::cos(a) * std::cos(elevation), std::sin(a) * std::cos(elevation),
                              std::sin(elevation));
      if (auto t = scene.cast(origin, d, maxRange))
        result.hits.push_back(origin + *t * d);
      else
        result.misses.push_back(d);
    }
  return result;
}

/// Rays from `origin` aimed at every `spacing` of the cylinders' surfaces between zMin and zMax
/// (the side facing the origin): a scan that leaves no gaps on the pillars.
inline Ping pillarScan(const Scene& scene, const Eigen::Vector3d& origin, double zMin, double zMax,
                       double spacing, double maxRange) {
  Ping result;
  for (const auto& c : scene.cylinders) {
    const int around = static_cast<int>(std::ceil(2 * std::numbers::pi * c.radius / spacing));
    for (double z = std::max(zMin, c.zMin); z <= std::min(zMax, c.zMax); z += spacing)
      for (int i = 0; i < around; ++i) {
        const double a = 2 * std::numbers::pi * i / around;
        const Eigen::Vector3d n(std::cos(a), std::sin(a), 0);
        const Eigen::Vector3d p = Eigen::Vector3d(c.centre.x(), c.centre.y(), z) + c.radius * n;
        if (n.dot(origin - p) <= 0) continue;
        const Eigen::Vector3d d = (p - origin).normalized();
        if (auto t = scene.cast(origin, d, maxRange)) result.hits.push_back(origin + *t * d);
      }
  }
  return result;
}

}  // namespace ontoplan::geometry::testing
