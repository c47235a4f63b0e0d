// Octree queries in a scene with known obstacles.
#include "ontoplan/geometry/world_model.hpp"

#include <gtest/gtest.h>

#include <random>

#include "scene.hpp"

namespace ontoplan::geometry {
namespace {

using testing::Scene;

const std::vector<double> kSonarElevations = {-0.4, -0.3, -0.2, -0.1, 0, 0.1, 0.2, 0.3, 0.4};

Scene wallScene() {
  Scene scene;
  scene.blocks.push_back({{4, -5, -10}, {4.3, 5, 0}});
  scene.cylinders.push_back({{-3, 2}, 0.5, -10, 0});
  return scene;
}

WorldModel mapOf(const Scene& scene, const Eigen::Vector3d& origin) {
  WorldModel world({0.1, 12});
  const auto p = testing::ping(scene, origin, 720, kSonarElevations, 12);
  world.insertScan(origin, p.hits, p.misses);
  return world;
}

/// Whether the segment a-b meets the cube of half-edge `half` around c: clip the segment's
/// parameter interval against each pair of faces.
bool segmentMeetsCube(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                      double half) {
  double lo = 0, hi = 1;
  for (int i = 0; i < 3; ++i) {
    const double d = b(i) - a(i);
    const double near = c(i) - half - a(i), far = c(i) + half - a(i);
    if (d == 0) {
      if (near > 0 || far < 0) return false;
      continue;
    }
    lo = std::max(lo, std::min(near / d, far / d));
    hi = std::min(hi, std::max(near / d, far / d));
  }
  return lo <= hi;
}

TEST(WorldModel, RaysClearSpaceAndMarkHits) {
  const Eigen::Vector3d origin(0, 0, -5);
  WorldModel world = mapOf(wallScene(), origin);
  EXPECT_EQ(world.at(origin), Occupancy::Free);
  EXPECT_EQ(world.at({2, 0, -5}), Occupancy::Free);
  EXPECT_EQ(world.at({4.05, 0, -5}), Occupancy::Occupied);
  EXPECT_EQ(world.at({6, 0, -5}), Occupancy::Unknown);   // behind the wall
  EXPECT_EQ(world.at({-3, 2, -5}), Occupancy::Unknown);  // inside the pillar
  EXPECT_EQ(world.at({0, 0, -30}), Occupancy::Unknown);  // never reached
  EXPECT_GT(world.occupiedCount(), 100u);
  // The index agrees with the octree.
  std::size_t fromTree = 0;
  world.forEachOccupied([&](const Eigen::Vector3d& c) {
    ++fromTree;
    EXPECT_EQ(world.at(c), Occupancy::Occupied);
  });
  EXPECT_EQ(fromTree, world.occupiedCount());
}

TEST(WorldModel, SpheresAndEdgesAgainstTheOccupiedCells) {
  const Eigen::Vector3d origin(0, 0, -5);
  WorldModel world = mapOf(wallScene(), origin);
  EXPECT_TRUE(world.isSphereFree(origin, 0.5));
  EXPECT_FALSE(world.isSphereFree({3.7, 0, -5}, 0.5));
  EXPECT_FALSE(world.isEdgeFree(origin, {6, 0, -5}, 0.5));      // through the wall
  EXPECT_TRUE(world.isEdgeFree({2, -3, -5}, {2, 3, -5}, 0.5));  // along it
  // A thin ray passes 0.4 m beside the pillar's seen side; the vehicle's sphere does not.
  EXPECT_TRUE(world.isEdgeFree({-6, 1.1, -5}, {0, 1.1, -5}, 0.0));
  EXPECT_FALSE(world.isEdgeFree({-6, 1.1, -5}, {0, 1.1, -5}, 0.5));

  // Random edges: free exactly when no occupied cell centre is within radius + half diagonal.
  std::vector<Eigen::Vector3d> cells;
  world.forEachOccupied([&](const Eigen::Vector3d& c) { cells.push_back(c); });
  std::mt19937 rng(5);
  std::uniform_real_distribution<> x(-6, 6), z(-8, -2);
  const double reach = 0.5 + 0.5 * std::sqrt(3.0) * 0.1;
  int blocked = 0;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d a(x(rng), x(rng), z(rng)), b(x(rng), x(rng), z(rng));
    bool near = false;
    for (const auto& c : cells) near = near || distanceToSegment(c, a, b) < reach;
    EXPECT_EQ(world.isEdgeFree(a, b, 0.5), !near) << i;
    blocked += near;
  }
  EXPECT_GT(blocked, 30);
  EXPECT_LT(blocked, 290);
}

TEST(WorldModel, ARingIsFreeOnlyWhenNoStructureIsInIt) {
  const Eigen::Vector3d origin(0, 0, -5);
  WorldModel world = mapOf(wallScene(), origin);
  // Round the pillar, just outside its outline: open water.
  EXPECT_TRUE(world.isRingFree({-3, 2}, 0.85, 1.35, -5));
  // A small circle at the wall's end: the wall's face is in the ring.
  EXPECT_FALSE(world.isRingFree({4.15, 5}, 0.5, 1.0, -5));
  // A wide ring round the pillar reaches the wall 7 m away; a narrower one does not.
  EXPECT_FALSE(world.isRingFree({-3, 2}, 6.8, 7.6, -5));
  EXPECT_TRUE(world.isRingFree({-3, 2}, 5.0, 5.8, -5));
  // Against every occupied cell: a ring is free exactly when no cell centre is within its
  // spheres (radius half the width plus the cell's half diagonal) of the ring's middle.
  std::vector<Eigen::Vector3d> cells;
  world.forEachOccupied([&](const Eigen::Vector3d& c) { cells.push_back(c); });
  std::mt19937 rng(7);
  std::uniform_real_distribution<> x(-6, 6), r(0.2, 4);
  int free = 0;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector2d centre(x(rng), x(rng));
    const double inner = r(rng), outer = inner + 0.5;
    bool nearRing = false, inRing = false;
    for (const auto& c : cells) {
      const double radial = (c.head<2>() - centre).norm();
      const double dz = std::abs(c.z() + 5);
      inRing = inRing || (radial >= inner && radial <= outer && dz < 0.2);
      nearRing = nearRing || std::hypot(radial - 0.5 * (inner + outer), dz) < 0.25 + 0.1;
    }
    const bool result = world.isRingFree(centre, inner, outer, -5);
    if (inRing) {
      EXPECT_FALSE(result) << i;  // nothing in the ring is missed
    }
    if (!nearRing) {
      EXPECT_TRUE(result) << i;  // nothing far from it counts
    }
    free += result;
  }
  EXPECT_GT(free, 20);
  EXPECT_LT(free, 180);
}

TEST(WorldModel, VisibilityMatchesABruteForceRayTest) {
  const Eigen::Vector3d origin(0, 0, -5);
  WorldModel world = mapOf(wallScene(), origin);
  std::vector<Eigen::Vector3d> cells;
  world.forEachOccupied([&](const Eigen::Vector3d& c) { cells.push_back(c); });
  std::mt19937 rng(6);
  std::uniform_real_distribution<> x(-5, 8), z(-8, -2);
  std::uniform_int_distribution<std::size_t> pick(0, cells.size() - 1);
  const double tolerance = 0.25;
  int visible = 0, hidden = 0;
  for (int i = 0; i < 150; ++i) {
    const Eigen::Vector3d from(x(rng), x(rng), z(rng));
    const Eigen::Vector3d target = cells[pick(rng)];
    bool surely = false, maybe = false;
    for (const auto& c : cells) {
      if ((c - target).norm() <= tolerance || distanceToSegment(c, from, target) > 0.1) continue;
      surely = surely || segmentMeetsCube(from, target, c, 0.05 - 1e-3);
      maybe = maybe || segmentMeetsCube(from, target, c, 0.05 + 1e-3);
    }
    const bool seen = world.isVisible(from, target, tolerance);
    if (surely) {
      EXPECT_FALSE(seen) << i;
    }
    if (!maybe) {
      EXPECT_TRUE(seen) << i;
    }
    seen ? ++visible : ++hidden;
  }
  EXPECT_GT(visible, 10);
  EXPECT_GT(hidden, 10);
}

TEST(WorldModel, FrontierLiesBetweenKnownFreeAndUnknown) {
  const Eigen::Vector3d origin(0, 0, -5);
  WorldModel world = mapOf(wallScene(), origin);
  const Box behind{{4.5, -4, -6}, {8, 4, -4}};
  EXPECT_GT(world.unknownFraction(behind, 0.5), 0.9);
  EXPECT_LT(world.unknownFraction(Box{{-1, -1, -5.2}, {1, 1, -4.8}}, 0.2), 0.05);
  const auto frontier = world.frontier(Box{{-12, -12, -10}, {12, 12, 0}}, 0.5);
  ASSERT_FALSE(frontier.empty());
  for (const auto& p : frontier) EXPECT_EQ(world.at(p), Occupancy::Unknown);
  // Around the sensor almost everything is known: few frontier points (of 363 grid points).
  EXPECT_LT(world.frontier(Box{{-1, -1, -5.2}, {1, 1, -4.8}}, 0.2).size(), 18u);
}

TEST(WorldModel, ChangesAreReportedOnce) {
  WorldModel world({0.1, 12});
  const auto p = testing::ping(wallScene(), {0, 0, -5}, 360, {0.0}, 12);
  world.insertScan({0, 0, -5}, p.hits, p.misses);
  const auto changes = world.takeChanges();
  EXPECT_EQ(changes.cells.size(), world.occupiedCount());  // each newly occupied cell, once
  EXPECT_EQ(changes.cellSize, 0.1);
  EXPECT_TRUE(world.takeChanges().empty());
  world.insertScan({0, 0, -5}, p.hits, p.misses);  // the same again: the state is unchanged
  EXPECT_TRUE(world.takeChanges().empty());
}

TEST(WorldModel, ConfirmedPillarIsFilledAndCleaned) {
  Scene scene;
  scene.cylinders.push_back({{3, 0}, 0.5, -8, -2});
  WorldModel world({0.1, 12});
  auto p = testing::ping(scene, {0, 0, -5}, 720, kSonarElevations, 12);
  p.hits.push_back({2.3, 0.05, -5.05});  // speckle 0.2 m in front of the surface
  world.insertScan({0, 0, -5}, p.hits, p.misses);
  ASSERT_EQ(world.at({2.3, 0.05, -5.05}), Occupancy::Occupied);
  ASSERT_EQ(world.at({3, 0, -5}), Occupancy::Unknown);
  world.takeChanges();
  world.confirmPillar({3, 0}, 0.5, -8, -2, 0.4);
  EXPECT_EQ(world.at({3, 0, -5}), Occupancy::Occupied);
  EXPECT_EQ(world.at({3.3, -0.3, -7.5}), Occupancy::Occupied);
  EXPECT_EQ(world.at({2.3, 0.05, -5.05}), Occupancy::Free);
  const auto changes = world.takeChanges();
  EXPECT_GT(changes.cells.size(), 1000u);  // pi * 0.5^2 * 6 m / 0.001 m^3 = 4712 cells inside
  EXPECT_FALSE(world.isSphereFree({3, 0, -5}, 0.1));
}

TEST(WorldModel, LonelyCellsAreSpeckle) {
  WorldModel world({0.1, 12});
  const auto p = testing::ping(wallScene(), {0, 0, -5}, 720, kSonarElevations, 12);
  std::vector<Eigen::Vector3d> hits = p.hits;
  hits.push_back({1.55, 1.55, -5.55});
  world.insertScan({0, 0, -5}, hits, p.misses);
  ASSERT_EQ(world.at({1.55, 1.55, -5.55}), Occupancy::Occupied);
  const std::size_t before = world.occupiedCount();
  EXPECT_GE(world.removeSpeckles(), 1u);
  EXPECT_EQ(world.at({1.55, 1.55, -5.55}), Occupancy::Free);
  EXPECT_EQ(world.at({4.05, 0, -5}), Occupancy::Occupied);
  EXPECT_GT(world.occupiedCount(), before / 2);
}

TEST(WorldModel, WritesAnOctomapFile) {
  WorldModel world = mapOf(wallScene(), {0, 0, -5});
  const std::string path = ::testing::TempDir() + "/world.bt";
  EXPECT_TRUE(world.writeBinary(path));
  EXPECT_FALSE(world.writeBinary("/nonexistent/dir/world.bt"));
}

}  // namespace
}  // namespace ontoplan::geometry
