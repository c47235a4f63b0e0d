// Ray casting against the true scene.
#include "ontoplan/sim/true_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace ontoplan::sim {
namespace {

/// Ray against a vertical cylinder from `bottom` to `top`: the entry distance.
std::optional<double> castCylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                   const Eigen::Vector2d& c, double r, double bottom, double top) {
  const double ox = o.x() - c.x(), oy = o.y() - c.y();
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a < 1e-12) return std::nullopt;
  const double b = 2 * (ox * d.x() + oy * d.y());
  const double k = ox * ox + oy * oy - r * r;
  const double disc = b * b - 4 * a * k;
  if (disc < 0) return std::nullopt;
  const double t = (-b - std::sqrt(disc)) / (2 * a);
  if (t <= 0) return std::nullopt;
  const double z = o.z() + t * d.z();
  if (z < bottom || z > top) return std::nullopt;
  return t;
}

/// Ray against a wall: a box in the wall's frame (u along it, v across, z up).
std::optional<double> castWall(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                               const WallSpec& w, double bottom) {
  const Eigen::Vector2d along = w.to - w.from;
  const double length = along.norm();
  if (length <= 0) return std::nullopt;
  const Eigen::Vector2d u = along / length, v(-u.y(), u.x());
  const Eigen::Vector2d rel = o.head<2>() - w.from;
  const Eigen::Vector3d lo(0, -w.thickness / 2, bottom), hi(length, w.thickness / 2, w.top);
  const Eigen::Vector3d ol(rel.dot(u), rel.dot(v), o.z());
  const Eigen::Vector3d dl(d.head<2>().dot(u), d.head<2>().dot(v), d.z());
  double t0 = 0, t1 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (std::abs(dl(i)) < 1e-12) {
      if (ol(i) < lo(i) || ol(i) > hi(i)) return std::nullopt;
      continue;
    }
    double ta = (lo(i) - ol(i)) / dl(i), tb = (hi(i) - ol(i)) / dl(i);
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return std::nullopt;
  }
  if (t0 <= 0) return std::nullopt;
  return t0;
}

}  // namespace

std::optional<double> TrueScene::cast(const Eigen::Vector3d& origin,
                                      const Eigen::Vector3d& direction, double maxRange,
                                      double time) const {
  const double bottom = scenario_.siteMin.z();
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : scenario_.pillars)
    if (auto t = castCylinder(origin, direction, p.centre, p.radius, bottom, p.top))
      best = std::min(best, *t);
  for (const auto& w : scenario_.walls)
    if (w.appearsAt <= time)
      if (auto t = castWall(origin, direction, w, bottom)) best = std::min(best, *t);
  if (direction.z() < -1e-12) best = std::min(best, (bottom - origin.z()) / direction.z());
  if (best <= maxRange) return best;
  return std::nullopt;
}

bool TrueScene::lineOfSight(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double time,
                            double slack) const {
  const double length = (b - a).norm();
  if (length <= slack) return true;
  return !cast(a, (b - a) / length, length - slack, time);
}

double TrueScene::clearance(const Eigen::Vector3d& p, double time) const {
  double best = p.z() - scenario_.siteMin.z();
  for (const auto& c : scenario_.pillars) {
    const double radial = std::max(0.0, (p.head<2>() - c.centre).norm() - c.radius);
    best = std::min(best, std::hypot(radial, std::max(0.0, p.z() - c.top)));
  }
  for (const auto& w : scenario_.walls) {
    if (w.appearsAt > time) continue;
    const Eigen::Vector2d along = w.to - w.from;
    const double t = std::clamp((p.head<2>() - w.from).dot(along) / along.squaredNorm(), 0.0, 1.0);
    const double across =
        std::max(0.0, (p.head<2>() - (w.from + t * along)).norm() - w.thickness / 2);
    best = std::min(best, std::hypot(across, std::max(0.0, p.z() - w.top)));
  }
  return best;
}

std::vector<SonarSlice> TrueScene::ping(const Eigen::Vector3d& origin, double time,
                                        std::mt19937_64& rng) const {
  std::normal_distribution<double> noise(0, scenario_.sonarNoise > 0 ? scenario_.sonarNoise : 1);
  std::vector<SonarSlice> slices;
  const auto rays = scenario_.sonarRays;
  for (double offset : scenario_.sliceOffsets) {
    SonarSlice slice;
    slice.origin = origin + Eigen::Vector3d(0, 0, offset);
    for (std::size_t i = 0; i < rays; ++i) {
      const double a = 2 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(rays);
      const Eigen::Vector3d d(std::cos(a), std::sin(a), 0);
      if (auto t = cast(slice.origin, d, scenario_.sonarRange, time)) {
        const double range = *t + (scenario_.sonarNoise > 0 ? noise(rng) : 0);
        const Eigen::Vector3d hit = slice.origin + range * d;
        slice.hits.push_back(hit);
        slice.points.emplace_back(hit.x(), hit.y());
      } else {
        slice.misses.push_back(d);
      }
    }
    slices.push_back(std::move(slice));
  }
  return slices;
}

}  // namespace ontoplan::sim
