// The true scene: ray casts with known answers, walls that appear, sonar pings.
#include "ontoplan/sim/true_scene.hpp"

#include <gtest/gtest.h>

namespace ontoplan::sim {
namespace {

Scenario scene() {
  Scenario s;
  s.pillars.push_back({{5, 0}, 1.0, -2});
  s.walls.push_back({{0, 5}, {10, 5}, 0.4, -2, 30});
  s.sonarNoise = 0;
  s.sonarRays = 720;
  s.sliceOffsets = {0};
  return s;
}

TEST(TrueScene, RaysHitThePillarTheWallAndTheSeabed) {
  const Scenario s = scene();
  TrueScene world(s);
  auto t = world.cast({0, 0, -6}, {1, 0, 0}, 30, 0);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 4.0, 1e-12);
  EXPECT_FALSE(world.cast({0, 0, -6}, {1, 0, 0}, 3.9, 0));  // out of range
  EXPECT_FALSE(world.cast({5, 0, -1}, {0, 0, 1}, 30, 0));   // above the pillar's top
  auto seabed = world.cast({0, 0, -6}, {0, 0, -1}, 30, 0);
  ASSERT_TRUE(seabed);
  EXPECT_NEAR(*seabed, 6.0, 1e-12);
  // The wall exists from 30 s on.
  EXPECT_FALSE(world.cast({5, 2, -6}, {0, 1, 0}, 30, 10));
  auto wall = world.cast({5, 2, -6}, {0, 1, 0}, 30, 40);
  ASSERT_TRUE(wall);
  EXPECT_NEAR(*wall, 2.8, 1e-12);
  EXPECT_TRUE(world.lineOfSight({5, 2, -6}, {5, 8, -6}, 10));
  EXPECT_FALSE(world.lineOfSight({5, 2, -6}, {5, 8, -6}, 40));
  EXPECT_NEAR(world.clearance({5, 3, -6}, 40), 2.0 - 0.2 + 0.0, 1e-12);
  EXPECT_NEAR(world.clearance({5, 3, -6}, 0), 2.0, 1e-12);  // the pillar only
}

TEST(TrueScene, APingSeesTheNearSideOfThePillar) {
  const Scenario s = scene();
  TrueScene world(s);
  std::mt19937_64 rng(1);
  const auto slices = world.ping({0, 0, -6}, 0, rng);
  ASSERT_EQ(slices.size(), 1u);
  const auto& slice = slices[0];
  EXPECT_EQ(slice.hits.size() + slice.misses.size(), 720u);
  ASSERT_FALSE(slice.points.empty());
  for (const auto& p : slice.points) {
    EXPECT_NEAR((p - Eigen::Vector2d(5, 0)).norm(), 1.0, 1e-9);
    EXPECT_LT(p.x(), 5.0);  // the side facing the sensor
  }
  // asin(1/5) either side of the axis, every half degree.
  EXPECT_NEAR(static_cast<double>(slice.points.size()), 2 * std::asin(0.2) * 180 / M_PI * 2, 2);
}

}  // namespace
}  // namespace ontoplan::sim
