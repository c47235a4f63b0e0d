#pragma once
// The world model: an OctoMap occupancy octree built from sonar rays, with the queries the
// roadmap, the visibility analysis and the mission need, and a record of which cells changed.
#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "ontoplan/geometry/box.hpp"
#include "ontoplan/geometry/voxel_index.hpp"

namespace ontoplan::geometry {

struct WorldModelOptions {
  double resolution = 0.1;
  /// Returns farther than this from the sensor only clear space up to it.
  double maxRange = 30;
};

enum class Occupancy { Free, Occupied, Unknown };

/// Cells that became occupied or stopped being occupied (unknown and free both let a vehicle
/// pass, so a cell becoming known free is no change).
struct MapChanges {
  std::vector<Eigen::Vector3d> cells;
  double cellSize = 0;
  bool empty() const { return cells.empty(); }
};

/// Occupancy map of what the sonar saw. Unknown space counts as free for motion (treating it as
/// blocked isolates most of a sonar map); sphere and edge queries treat a vehicle as blocked by
/// an occupied cell whose centre is closer than its radius plus half the cell diagonal, so they
/// are conservative at the cell scale.
class WorldModel {
 public:
  explicit WorldModel(WorldModelOptions options = {});
  ~WorldModel();
  WorldModel(WorldModel&&) noexcept;
  WorldModel& operator=(WorldModel&&) noexcept;

  /// One ping: free space along each ray from `origin`, occupied at each hit. `misses` are
  /// directions in which nothing returned within range: free up to maxRange.
  void insertScan(const Eigen::Vector3d& origin, std::span<const Eigen::Vector3d> hits,
                  std::span<const Eigen::Vector3d> misses = {});

  Occupancy at(const Eigen::Vector3d& p) const;
  /// No occupied cell within `radius` of the point.
  bool isSphereFree(const Eigen::Vector3d& p, double radius) const;
  /// The sphere swept along the straight edge a-b meets no occupied cell.
  bool isEdgeFree(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) const;
  /// No occupied cell in the horizontal ring between `inner` and `outer` from `centre` at depth
  /// `z` (tested as spheres of the ring's half width along its middle, at most that far apart,
  /// so reaching as far above and below): whether a circle stands clear of other structure.
  bool isRingFree(const Eigen::Vector2d& centre, double inner, double outer, double z) const;
  /// No occupied cell on the line of sight from `from` to `target`, except cells within
  /// `targetTolerance` of the target (the target's own surface).
  bool isVisible(const Eigen::Vector3d& from, const Eigen::Vector3d& target,
                 double targetTolerance) const;

  /// Unexplored space: grid points (every `spacing`) in the box whose cell is unknown and that
  /// have a known free neighbour at `spacing`: where looking next adds to the map.
  std::vector<Eigen::Vector3d> frontier(const Box& box, double spacing) const;
  /// Fraction of grid points (every `spacing`) in the box whose cell is unknown.
  double unknownFraction(const Box& box, double spacing) const;

  /// A confirmed pillar (vertical cylinder): cells inside become occupied and occupied cells
  /// outside its surface, up to `margin`, become free (sonar speckle).
  void confirmPillar(const Eigen::Vector2d& centre, double radius, double zMin, double zMax,
                     double margin);
  /// Occupied cells none of whose 26 neighbours is occupied become free. Returns how many.
  std::size_t removeSpeckles();

  /// The cells changed since the last call (and forgets them).
  MapChanges takeChanges();

  std::size_t occupiedCount() const { return occupied_.size(); }
  void forEachOccupied(const std::function<void(const Eigen::Vector3d&)>& f) const;
  double resolution() const { return options_.resolution; }
  double maxRange() const { return options_.maxRange; }
  /// Writes the octree in OctoMap's binary format (.bt), for octovis.
  bool writeBinary(const std::string& path) const;

 private:
  struct Tree;
  /// Brings the occupied index up to date for these cells (the only ones an update touched
  /// that can have changed state) and records those that did.
  void refresh(std::span<const Eigen::Vector3d> cells);
  double blockingRadius(double radius) const;

  WorldModelOptions options_;
  std::unique_ptr<Tree> tree_;
  VoxelIndex occupied_;
  std::vector<Eigen::Vector3d> pendingChanges_;
};

}  // namespace ontoplan::geometry
