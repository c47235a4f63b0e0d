// Observation quality and sightings against a brute-force line-of-sight test.
#include "ontoplan/geometry/visibility.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>

#include "scene.hpp"

namespace ontoplan::geometry {
namespace {

TEST(ObservationQuality, FallsWithRangeAndIncidence) {
  const ObservationModel model;  // ideal 2 m, max 8 m, 75 degrees
  const InspectionTarget target{{0, 0, 0}, {1, 0, 0}};
  EXPECT_DOUBLE_EQ(observationQuality({1.5, 0, 0}, target, model), 1.0);
  EXPECT_NEAR(observationQuality({5, 0, 0}, target, model), 0.5, 1e-12);
  EXPECT_EQ(observationQuality({9, 0, 0}, target, model), 0);
  EXPECT_EQ(observationQuality({-1, 0, 0}, target, model), 0);  // behind the surface
  EXPECT_NEAR(observationQuality({1, 1, 0}, target, model), std::sqrt(0.5), 1e-12);
  EXPECT_EQ(observationQuality({0.1, 1, 0}, target, model), 0);  // 84 degrees: too oblique
  EXPECT_EQ(observationQuality({0, 0, 0}, target, model), 0);
  const InspectionTarget noNormal{{0, 0, 0}, {0, 0, 0}};
  EXPECT_EQ(observationQuality({1, 0, 0}, noNormal, model), 0);
}

TEST(Sightings, MatchQualityAndLineOfSight) {
  testing::Scene scene;
  scene.cylinders.push_back({{0, 0}, 0.5, -8, -2});
  scene.cylinders.push_back({{0, 2.5}, 0.4, -8, -2});  // hides part of the first from the north
  WorldModel world({0.1, 9});
  for (const Eigen::Vector3d& origin : {Eigen::Vector3d(0, 6, -5), Eigen::Vector3d(0, -4, -5),
                                        Eigen::Vector3d(4, 0, -5), Eigen::Vector3d(-4, 0, -5)}) {
    const auto p = testing::ping(scene, origin, 720, {-0.1, 0, 0.1}, 9);
    world.insertScan(origin, p.hits, p.misses);
  }
  // Targets around the first pillar; waypoints on a grid around both.
  std::vector<InspectionTarget> targets;
  for (int i = 0; i < 8; ++i) {
    const double a = i * std::numbers::pi / 4;
    const Eigen::Vector3d n(std::cos(a), std::sin(a), 0);
    targets.push_back({Eigen::Vector3d(0, 0, -5) + 0.5 * n, n});
  }
  std::vector<Eigen::Vector3d> waypoints;
  for (double x = -5; x <= 5; x += 1)
    for (double y = -5; y <= 6; y += 1)
      if (scene.clearance({x, y, -5}) > 0.6) waypoints.emplace_back(x, y, -5);
  const ObservationModel model;
  const auto sightings = computeSightings(world, waypoints, targets, model);
  ASSERT_FALSE(sightings.empty());
  // Brute force: every pair with quality, walked in 1 cm steps through the map; a step inside
  // an occupied cell more than the surface tolerance from the target blocks it.
  std::size_t expected = 0, agree = 0;
  std::set<std::pair<std::size_t, std::size_t>> found;
  for (const auto& s : sightings) {
    found.insert({s.waypoint, s.target});
    EXPECT_DOUBLE_EQ(s.quality,
                     observationQuality(waypoints[s.waypoint], targets[s.target], model));
  }
  for (std::size_t w = 0; w < waypoints.size(); ++w)
    for (std::size_t t = 0; t < targets.size(); ++t) {
      if (observationQuality(waypoints[w], targets[t], model) <= 0) continue;
      const Eigen::Vector3d a = waypoints[w], b = targets[t].position;
      bool blocked = false;
      const int steps = static_cast<int>((b - a).norm() / 0.01);
      for (int i = 0; i <= steps && !blocked; ++i) {
        const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(i) / steps);
        if ((p - b).norm() > model.surfaceTolerance + 0.09 && world.at(p) == Occupancy::Occupied)
          blocked = true;
      }
      if (!blocked) ++expected;
      if (!blocked == (found.count({w, t}) > 0)) ++agree;
    }
  // Sampling at 1 cm can miss a cell's corner or count a cell by the tolerance band; allow 2%.
  const std::size_t pairs = [&] {
    std::size_t n = 0;
    for (std::size_t w = 0; w < waypoints.size(); ++w)
      for (std::size_t t = 0; t < targets.size(); ++t)
        n += observationQuality(waypoints[w], targets[t], model) > 0;
    return n;
  }();
  EXPECT_GE(static_cast<double>(agree), 0.98 * static_cast<double>(pairs));
  EXPECT_LT(found.size(), pairs);  // the second pillar hides some
  EXPECT_GT(expected, 0u);
}

}  // namespace
}  // namespace ontoplan::geometry
