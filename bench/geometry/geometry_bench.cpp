// Geometry speed figures: octree insertion of a 360-degree sonar ping, PRM build time, roadmap
// re-validation after a wall appears (incremental against a full re-check in the same run), and
// visibility of 60 inspection targets from 2000 waypoints.
#include <chrono>
#include <cstdio>
#include <numbers>

#include "ontoplan/geometry/roadmap.hpp"
#include "ontoplan/geometry/visibility.hpp"
#include "scene.hpp"

using namespace ontoplan::geometry;
namespace t = ontoplan::geometry::testing;

namespace {

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

std::vector<double> elevations(int count, double half) {
  std::vector<double> e;
  for (int i = 0; i < count; ++i) e.push_back(-half + 2 * half * i / (count - 1));
  return e;
}

/// A 100 x 100 x 19 m site: seabed, a manifold wall and three pillars.
t::Scene site() {
  t::Scene scene;
  scene.blocks.push_back({{-50, -50, -21}, {50, 50, -20}});
  scene.blocks.push_back({{10, -20, -20}, {11, 20, -8}});
  scene.cylinders.push_back({{-10, 5}, 0.6, -20, -2});
  scene.cylinders.push_back({{-2, -12}, 0.8, -20, -2});
  scene.cylinders.push_back({{4, 15}, 0.5, -20, -2});
  return scene;
}

}  // namespace

int main() {
  const t::Scene scene = site();
  const Box volume{{-50, -50, -19}, {50, 50, 0}};
  const double range = 20;

  // 1. Octree insertion: one ping of 720 x 16 rays, into an empty map and into a known one.
  {
    WorldModel world({0.1, range});
    const Eigen::Vector3d origin(0, 0, -10);
    const auto p = t::ping(scene, origin, 720, elevations(16, 0.75), range);
    const std::size_t rays = p.hits.size() + p.misses.size();
    auto start = std::chrono::steady_clock::now();
    world.insertScan(origin, p.hits, p.misses);
    const double first = seconds(start);
    start = std::chrono::steady_clock::now();
    world.insertScan(origin, p.hits, p.misses);
    const double again = seconds(start);
    std::printf(
        "octree insert, 360-degree ping of %zu rays (%zu returns, 20 m range, 0.1 m):\n"
        "  empty map %.3f s = %.0f rays/s; same ping again %.3f s = %.0f rays/s\n",
        rays, p.hits.size(), first, static_cast<double>(rays) / first, again,
        static_cast<double>(rays) / again);
  }

  // The survey the roadmap uses: pings from a lawnmower of 9 places.
  WorldModel world({0.1, range});
  auto start = std::chrono::steady_clock::now();
  std::size_t rays = 0;
  for (double x : {-30.0, 0.0, 30.0})
    for (double y : {-30.0, 0.0, 30.0}) {
      const Eigen::Vector3d origin(x, y, -10);
      const auto p = t::ping(scene, origin, 720, elevations(12, 0.6), range);
      rays += p.hits.size() + p.misses.size();
      world.insertScan(origin, p.hits, p.misses);
    }
  world.takeChanges();
  std::printf("survey: %zu rays in %.2f s, %zu occupied cells\n", rays, seconds(start),
              world.occupiedCount());

  // 2. PRM build.
  for (std::size_t n : {500u, 2000u}) {
    Roadmap roadmap(world, {volume, 0.5, 10, 0, 1});
    start = std::chrono::steady_clock::now();
    roadmap.grow(n);
    std::printf("PRM %zu vertices (k = 10, swept-sphere edges): %.3f s, %zu edges\n",
                roadmap.waypoints().size(), seconds(start), roadmap.edges().size());
  }

  // 3. A wall appears between two places the roadmap connects; re-validate.
  {
    Roadmap incremental(world, {volume, 0.5, 10, 0, 1});
    Roadmap full(world, {volume, 0.5, 10, 0, 1});
    incremental.grow(2000);
    full.grow(2000);
    t::Scene changed = scene;
    changed.blocks.push_back({{-20, 0, -19}, {0, 0.4, -1}});
    const Eigen::Vector3d origin(-10, -5, -10);
    const auto p = t::ping(changed, origin, 720, elevations(12, 0.6), range);
    world.insertScan(origin, p.hits, p.misses);
    const auto changes = world.takeChanges();
    start = std::chrono::steady_clock::now();
    const auto a = incremental.revalidate(changes);
    const double ti = seconds(start);
    start = std::chrono::steady_clock::now();
    const auto b = full.revalidateAll();
    const double tf = seconds(start);
    std::printf(
        "re-validate after a wall appears (%zu changed cells, 2000 vertices, %zu edges):\n"
        "  incremental %.4f s (%zu waypoints, %zu edges checked; %zu edges invalid)\n"
        "  full re-check %.4f s (%zu edges invalid); incremental is %.1fx faster\n",
        changes.cells.size(), incremental.edges().size(), ti, a.checkedWaypoints, a.checkedEdges,
        a.invalidatedEdges.size(), tf, b.invalidatedEdges.size(), tf / ti);
    if (a.invalidatedEdges != b.invalidatedEdges)
      std::printf("  MISMATCH with the full re-check\n");
  }

  // 4. Visibility: 60 targets around the three pillars (20 each), 2000 waypoints.
  {
    Roadmap roadmap(world, {volume, 0.5, 10, 0, 2});
    roadmap.grow(2000);
    std::vector<Eigen::Vector3d> waypoints;
    for (const auto& w : roadmap.waypoints()) waypoints.push_back(w.position);
    std::vector<InspectionTarget> targets;
    for (const auto& c : scene.cylinders)
      for (int i = 0; i < 20; ++i) {
        const double a = 2 * std::numbers::pi * (i % 10) / 10;
        const Eigen::Vector3d n(std::cos(a), std::sin(a), 0);
        targets.push_back(
            {Eigen::Vector3d(c.centre.x(), c.centre.y(), i < 10 ? -12 : -6) + c.radius * n, n});
      }
    ObservationModel model;
    model.maxRange = 15;
    start = std::chrono::steady_clock::now();
    const auto sightings = computeSightings(world, waypoints, targets, model);
    std::printf("visibility %zu waypoints x %zu targets (15 m range): %.3f s, %zu sightings\n",
                waypoints.size(), targets.size(), seconds(start), sightings.size());
  }
  return 0;
}
