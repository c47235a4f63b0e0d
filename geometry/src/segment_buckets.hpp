#pragma once
// A spatial hash from coarse cubes to the segments (roadmap edges; a waypoint is a segment of
// length zero) that pass within a reach of them: which edges a changed map cell may affect.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

namespace ontoplan::geometry::detail {

class SegmentBuckets {
 public:
  SegmentBuckets(double bucket, double reach) : bucket_(bucket), reach_(reach) {}

  /// Registers segment `id` in every cube that lies within the reach of it.
  void add(std::size_t id, const Eigen::Vector3d& a, const Eigen::Vector3d& b);
  /// The segments registered in the cubes holding any of the points: a superset of those
  /// within the reach of a point. Sorted, without repeats.
  std::vector<std::size_t> near(std::span<const Eigen::Vector3d> points) const;

 private:
  double bucket_, reach_;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> buckets_;
};

}  // namespace ontoplan::geometry::detail
