// The PRM roadmap: edges clear of obstacles, incremental re-validation, strategic waypoints.
#include "ontoplan/geometry/roadmap.hpp"

#include <gtest/gtest.h>

#include "scene.hpp"

namespace ontoplan::geometry {
namespace {

using testing::Scene;

const std::vector<double> kRoadmapElevations = {-0.6, -0.4, -0.2, 0, 0.2, 0.4, 0.6};
const Box volume{{-10, -10, -9}, {10, 10, -1}};

Scene pillars() {
  Scene scene;
  scene.cylinders.push_back({{3, 2}, 0.6, -10, 0});
  scene.cylinders.push_back({{-4, -3}, 0.8, -10, 0});
  scene.blocks.push_back({{-10, -10, -10}, {10, 10, -9.5}});  // seabed
  return scene;
}

/// A map seen from several places: sonar pings, plus (if asked) scans aimed at the pillars'
/// surfaces wherever a vehicle in the volume could come near them, so that no part of a pillar next
/// to the volume is unknown.
WorldModel survey(const Scene& scene, bool aimAtPillars) {
  WorldModel world({0.1, 12});
  for (const Eigen::Vector3d& origin :
       {Eigen::Vector3d(0, 0, -5), Eigen::Vector3d(8, 8, -5), Eigen::Vector3d(-8, 8, -5),
        Eigen::Vector3d(8, -8, -5), Eigen::Vector3d(-8, -8, -5)}) {
    const auto p = testing::ping(scene, origin, 360, kRoadmapElevations, 12);
    world.insertScan(origin, p.hits, p.misses);
    if (!aimAtPillars) continue;
    const auto aimed =
        testing::pillarScan(scene, origin, volume.min.z() - 0.6, volume.max.z() + 0.6, 0.1, 12);
    world.insertScan(origin, aimed.hits);
  }
  world.takeChanges();
  return world;
}

/// The survey of pillars(), made once for the tests that only read it.
const WorldModel& surveyed() {
  static const WorldModel world = survey(pillars(), true);
  return world;
}

TEST(Roadmap, EdgesNeverCrossAnObstacle) {
  const Scene scene = pillars();
  const WorldModel& world = surveyed();
  // The surveyed surface: every occupied cell is an obstacle the vehicle must keep clear of.
  std::vector<Eigen::Vector3d> cells;
  world.forEachOccupied([&](const Eigen::Vector3d& c) { cells.push_back(c); });
  Roadmap roadmap(world, {volume, 0.5, 10, 0, 3});
  roadmap.grow(300);
  ASSERT_EQ(roadmap.waypoints().size(), 300u);
  ASSERT_GT(roadmap.edges().size(), 600u);
  for (const auto& w : roadmap.waypoints()) {
    EXPECT_TRUE(volume.contains(w.position));
    EXPECT_GT(scene.clearance(w.position), 0.5 - 0.1);
  }
  // Dense sampling of every edge (every 2 cm) against the true scene: the swept sphere keeps
  // its radius, less one cell of map discretisation, from every solid; and against the map.
  for (const auto& e : roadmap.edges()) {
    const Eigen::Vector3d a = roadmap.waypoints()[e.a].position;
    const Eigen::Vector3d b = roadmap.waypoints()[e.b].position;
    EXPECT_NEAR(e.length, (b - a).norm(), 1e-9);
    const int steps = std::max(1, static_cast<int>((b - a).norm() / 0.02));
    for (int i = 0; i <= steps; ++i) {
      const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(i) / steps);
      ASSERT_GT(scene.clearance(p), 0.5 - 0.1) << e.a << "-" << e.b;
    }
  }
  // And the map-level statement exactly: no occupied cell within reach of an edge.
  const double reach = 0.5 + 0.5 * std::sqrt(3.0) * 0.1;
  for (std::size_t i = 0; i < roadmap.edges().size(); i += 7) {
    const auto& e = roadmap.edges()[i];
    for (const auto& c : cells)
      ASSERT_GE(distanceToSegment(c, roadmap.waypoints()[e.a].position,
                                  roadmap.waypoints()[e.b].position),
                reach);
  }
}

TEST(Roadmap, SameSeedSameRoadmap) {
  const WorldModel& world = surveyed();
  Roadmap first(world, {volume, 0.5, 10, 0, 11});
  Roadmap second(world, {volume, 0.5, 10, 0, 11});
  Roadmap other(world, {volume, 0.5, 10, 0, 12});
  first.grow(100);
  second.grow(100);
  other.grow(100);
  ASSERT_EQ(first.waypoints().size(), second.waypoints().size());
  for (std::size_t i = 0; i < first.waypoints().size(); ++i)
    EXPECT_EQ(first.waypoints()[i].position, second.waypoints()[i].position);
  ASSERT_EQ(first.edges().size(), second.edges().size());
  EXPECT_NE(first.waypoints()[0].position, other.waypoints()[0].position);
}

TEST(Roadmap, IncrementalRevalidationEqualsAFullRecheck) {
  Scene scene = pillars();
  WorldModel world = survey(scene, false);
  Roadmap incremental(world, {volume, 0.5, 10, 0, 5});
  Roadmap full(world, {volume, 0.5, 10, 0, 5});
  incremental.grow(400);
  full.grow(400);
  // A wall appears across the middle (the paper's Figure 6) and is seen from two places.
  scene.blocks.push_back({{-0.2, -6, -9.5}, {0.2, 6, -1}});
  for (const Eigen::Vector3d& origin : {Eigen::Vector3d(-3, 0, -5), Eigen::Vector3d(3, 0, -5)}) {
    const auto p = testing::ping(scene, origin, 360, kRoadmapElevations, 12);
    world.insertScan(origin, p.hits, p.misses);
  }
  const auto changes = world.takeChanges();
  ASSERT_FALSE(changes.empty());
  const auto report = incremental.revalidate(changes);
  const auto reference = full.revalidateAll();
  EXPECT_FALSE(report.invalidatedEdges.empty());
  EXPECT_EQ(report.invalidatedEdges, reference.invalidatedEdges);
  EXPECT_EQ(report.invalidatedWaypoints, reference.invalidatedWaypoints);
  EXPECT_LT(report.checkedEdges, reference.checkedEdges);
  for (std::size_t i = 0; i < full.edges().size(); ++i)
    EXPECT_EQ(incremental.edges()[i].valid, full.edges()[i].valid) << i;
  for (std::size_t i = 0; i < full.waypoints().size(); ++i)
    EXPECT_EQ(incremental.waypoints()[i].valid, full.waypoints()[i].valid) << i;
  // No valid edge crosses the part of the wall the sonar saw.
  for (const auto& e : incremental.edges()) {
    const Eigen::Vector3d a = incremental.waypoints()[e.a].position;
    const Eigen::Vector3d b = incremental.waypoints()[e.b].position;
    if (!e.valid || (a.x() < 0) == (b.x() < 0)) continue;
    const Eigen::Vector3d crossing = a + (b - a) * (-a.x() / (b.x() - a.x()));
    if (std::abs(crossing.y()) < 3 && crossing.z() > -6.5 && crossing.z() < -3.5) {
      ADD_FAILURE() << "edge " << e.a << "-" << e.b << " crosses the wall at "
                    << crossing.transpose();
    }
  }
  // Nothing changed since: nothing to re-check.
  EXPECT_EQ(incremental.revalidate(world.takeChanges()).checkedEdges, 0u);
}

TEST(Roadmap, StrategicWaypointsRingACircle) {
  const WorldModel& world = surveyed();
  Roadmap roadmap(world, {volume, 0.5, 10, 0, 9});
  roadmap.grow(150);
  auto ring = Roadmap::ring({3, 2}, 2.0, -5, 8);
  ASSERT_EQ(ring.size(), 8u);
  for (const auto& p : ring) EXPECT_NEAR((p.head<2>() - Eigen::Vector2d(3, 2)).norm(), 2.0, 1e-12);
  ring.push_back({3, 2, -5});   // inside the pillar: rejected
  ring.push_back({50, 0, -5});  // outside the volume: rejected
  const auto added = roadmap.addStrategicWaypoints(ring);
  EXPECT_EQ(added.size(), 8u);
  for (auto i : added) {
    EXPECT_TRUE(roadmap.waypoints()[i].strategic);
    EXPECT_FALSE(roadmap.incidence()[i].empty()) << "strategic waypoint " << i << " unconnected";
  }
  EXPECT_EQ(roadmap.waypoints().size(), 158u);
}

}  // namespace
}  // namespace ontoplan::geometry
