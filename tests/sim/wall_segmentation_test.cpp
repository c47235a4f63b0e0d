// Sonar slices of a site with a thick wall and pillars, seen from many places: the ends and
// corners of the wall must never come out as circles, and the pillars must.
#include <gtest/gtest.h>

#include "ontoplan/geometry/slice_segmentation.hpp"
#include "ontoplan/sim/true_scene.hpp"
#include "sample_count.hpp"

namespace ontoplan::sim {
namespace {

Scenario site() {
  Scenario s;
  s.pillars.push_back({{-5, 4}, 0.6, -2});
  s.pillars.push_back({{6, -3}, 0.8, -2});
  s.walls.push_back({{-2, -12}, {-2, -2}, 0.4, -2, 0});  // as in sim/scenarios/wall.toml
  s.walls.push_back({{8, 6}, {14, 6}, 0.6, -2, 0});
  s.walls.push_back({{14, 6}, {14, 12}, 0.6, -2, 0});  // with a corner
  s.sonarRange = 30;
  return s;
}

double distanceToPillar(const Scenario& s, const Eigen::Vector2d& c) {
  double best = 1e9;
  for (const auto& p : s.pillars) best = std::min(best, (p.centre - c).norm());
  return best;
}

/// A place in the open the site is pinged from, and the circles its slices give.
struct Vantage {
  Eigen::Vector3d origin;
  std::vector<geometry::CircleCandidate> circles;
};

/// Every point of a 3 m grid at the travel depth at least 1.5 m from any structure, pinged once
/// and each slice segmented (with the sensor's origin, as the perception bridge does).
std::vector<Vantage> vantagePoints(const Scenario& s, std::uint64_t seed) {
  TrueScene world(s);
  std::mt19937_64 rng(seed);
  geometry::SegmentationOptions options;
  options.maxRadius = 5;
  std::vector<Vantage> out;
  // Under the sanitisers every other point of the grid, a checkerboard (sample_count.hpp).
  const int stride = test_support::kSanitized ? 2 : 1;
  for (int i = 0; i <= 12; ++i)
    for (int j = 0; j <= 12; ++j) {
      if ((i + j) % stride != 0) continue;
      Vantage v{{-18.0 + 3 * i, -18.0 + 3 * j, -6}, {}};
      if (world.clearance(v.origin, 0) < 1.5) continue;
      options.origin = v.origin.head<2>();
      for (const auto& slice : world.ping(v.origin, 0, rng))
        for (auto& c : geometry::segmentCircles(slice.points, options))
          v.circles.push_back(std::move(c));
      out.push_back(std::move(v));
    }
  return out;
}

// One set of vantage points for both properties: the pings and their segmentation are what
// the test costs (a second seed doubled it, 22 s under ASan, for the same two properties).
TEST(WallSegmentation, WallEndsAndCornersAreNeverCirclesAndPillarsInClearViewAreFound) {
  const Scenario s = site();
  const auto vantages = vantagePoints(s, 7);
  EXPECT_GT(vantages.size(), test_support::sampleCount(100, 50));

  std::size_t wallCircles = 0;
  std::string where;
  for (const auto& v : vantages)
    for (const auto& c : v.circles)
      if (distanceToPillar(s, c.fit.centre) > 0.5) {
        ++wallCircles;
        where += " (" + std::to_string(c.fit.centre.x()) + ", " + std::to_string(c.fit.centre.y()) +
                 ") r " + std::to_string(c.fit.radius) + " from (" + std::to_string(v.origin.x()) +
                 ", " + std::to_string(v.origin.y()) + ");";
      }
  EXPECT_EQ(wallCircles, 0u) << where;

  TrueScene world(s);
  std::size_t views = 0, found = 0;
  for (const auto& v : vantages)
    for (const auto& p : s.pillars) {
      const Eigen::Vector3d centre(p.centre.x(), p.centre.y(), -6);
      const double range = (centre - v.origin).norm();
      // In range and in the open: nothing within 2 m of the line of sight but the pillar.
      if (range > 12) continue;
      bool open = true;
      for (double t = 0; t < range - p.radius - 0.1; t += 0.1) {
        const Eigen::Vector3d q = v.origin + (centre - v.origin) * (t / range);
        open = open && world.clearance(q, 0) >= std::min(2.0, range - t - p.radius) - 1e-6;
      }
      if (!open) continue;
      ++views;
      bool seen = false;
      for (const auto& c : v.circles) seen = seen || (c.fit.centre - p.centre).norm() < 0.5;
      found += seen;
    }
  EXPECT_GT(views, 20u);
  EXPECT_GE(static_cast<double>(found), 0.95 * static_cast<double>(views))
      << found << " of " << views;
}

}  // namespace
}  // namespace ontoplan::sim
