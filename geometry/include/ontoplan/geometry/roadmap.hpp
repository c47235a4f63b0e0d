#pragma once
// The roadmap of waypoints: a PRM (OMPL) over the mission volume whose validity checks ask the
// world model, strategic waypoints added on demand, and re-validation after the map changes.
#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "ontoplan/geometry/box.hpp"
#include "ontoplan/geometry/world_model.hpp"

namespace ontoplan::geometry {

struct RoadmapOptions {
  Box bounds;
  /// Radius of the sphere that must stay clear around a vehicle.
  double vehicleRadius = 0.5;
  /// Each new vertex tries to connect to this many nearest vertices.
  unsigned neighbours = 10;
  /// Edges longer than this are not attempted (0: no limit).
  double maxEdgeLength = 0;
  /// Seed of the sampler: the same seed and map give the same roadmap.
  unsigned seed = 1;
};

/// A vertex of the roadmap.
struct Waypoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  bool valid = true;
  /// Added around a point of interest rather than sampled.
  bool strategic = false;
};

/// An undirected edge between waypoints a < b.
struct RoadmapEdge {
  std::size_t a = 0, b = 0;
  double length = 0;
  bool valid = true;
};

/// What a re-validation found: indices of vertices and edges whose validity flipped, and how
/// many of each it checked.
struct RevalidationReport {
  std::vector<std::size_t> invalidatedWaypoints, restoredWaypoints;
  std::vector<std::size_t> invalidatedEdges, restoredEdges;
  std::size_t checkedWaypoints = 0, checkedEdges = 0;
  bool changed() const {
    return !invalidatedWaypoints.empty() || !restoredWaypoints.empty() ||
           !invalidatedEdges.empty() || !restoredEdges.empty();
  }
};

class Roadmap {
 public:
  /// The world model must outlive the roadmap.
  Roadmap(const WorldModel& world, RoadmapOptions options);
  ~Roadmap();
  Roadmap(const Roadmap&) = delete;
  Roadmap& operator=(const Roadmap&) = delete;

  /// Samples valid waypoints until the roadmap has `vertexCount` of them (or `timeLimitSeconds`
  /// seconds passed), connecting each to its nearest neighbours by free edges.
  void grow(std::size_t vertexCount, double timeLimitSeconds = 60);
  /// Adds each valid candidate as a strategic waypoint connected like a sampled one; returns
  /// the indices of those added (invalid or out-of-bounds candidates are skipped).
  std::vector<std::size_t> addStrategicWaypoints(std::span<const Eigen::Vector3d> candidates);
  /// Points on a ring of `count` at `distance` from a circle's centre, at depth z: where a
  /// vehicle views a circle candidate from all sides.
  static std::vector<Eigen::Vector3d> ring(const Eigen::Vector2d& centre, double distance, double z,
                                           std::size_t count);

  /// Re-checks only the waypoints and edges within reach of the changed cells.
  RevalidationReport revalidate(const MapChanges& changes);
  /// Re-checks everything (the reference for revalidate()).
  RevalidationReport revalidateAll();

  const std::vector<Waypoint>& waypoints() const { return waypoints_; }
  const std::vector<RoadmapEdge>& edges() const { return edges_; }
  /// Edge indices incident to each waypoint.
  const std::vector<std::vector<std::size_t>>& incidence() const { return incidence_; }
  const RoadmapOptions& options() const { return options_; }

 private:
  struct Prm;
  void sync();
  void check(std::size_t waypoint, RevalidationReport& report);
  void checkEdge(std::size_t edge, RevalidationReport& report);

  const WorldModel& world_;
  RoadmapOptions options_;
  std::unique_ptr<Prm> prm_;
  std::vector<Waypoint> waypoints_;
  std::vector<RoadmapEdge> edges_;
  std::vector<std::vector<std::size_t>> incidence_;
  std::size_t syncedEdges_ = 0;
};

}  // namespace ontoplan::geometry
