#pragma once
// Fusion of circle fits of the same pillar seen in several slices and pings into one estimate
// per structure, refitted on the union of their points, so it tightens as more of the circle
// is seen.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "ontoplan/geometry/circle.hpp"

namespace ontoplan::geometry {

struct CircleMergerOptions {
  /// Two fits are the same structure when their centres are closer than this fraction of the
  /// sum of their radii (disjoint pillars are always farther apart than the sum).
  double gate = 0.5;
  /// Points kept per angular sector of 5 degrees (the oldest go first), bounding memory.
  std::size_t pointsPerSector = 16;
  /// Radius of the structures when the ontology knows it (fit the centre alone).
  std::optional<double> knownRadius;
};

/// One structure's fused estimate.
struct MergedCircle {
  std::size_t id = 0;
  CircleFit estimate;
  double minDepth = 0, maxDepth = 0;
  std::size_t observations = 0;
  /// False once the track was found to be another track's structure and merged into it.
  bool alive = true;
};

/// Keeps one track per structure; add() associates a new fit with the nearest compatible
/// track (or opens one) and refits that track on all its retained points.
class CircleMerger {
 public:
  explicit CircleMerger(CircleMergerOptions options = {}) : options_(options) {}

  /// Returns the id of the track the fit joined or opened (after which tracks that turn out to
  /// overlap are merged: the survivor is the one with more observations).
  std::size_t add(const CircleFit& fit, std::span<const Eigen::Vector2d> points, double depth);

  const std::vector<MergedCircle>& tracks() const { return tracks_; }
  const MergedCircle* find(std::size_t id) const;

 private:
  struct Sector {
    std::vector<Eigen::Vector2d> points;
    std::size_t next = 0;  // ring-buffer position of the oldest point once full
  };
  void retain(std::size_t track, std::span<const Eigen::Vector2d> points);
  void refit(std::size_t track);
  /// Merges into `track` every live track whose estimate now overlaps it.
  void absorbOverlaps(std::size_t track);

  CircleMergerOptions options_;
  std::vector<MergedCircle> tracks_;
  std::vector<std::vector<Sector>> sectors_;  // per track, 72 sectors around the first centre
  std::vector<Eigen::Vector2d> anchors_;      // per track, the centre the sectors are taken around
};

}  // namespace ontoplan::geometry
