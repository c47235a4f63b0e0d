// Spatial hash of segments by the coarse cubes they pass near.
#include "segment_buckets.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "grid_key.hpp"
#include "ontoplan/geometry/voxel_index.hpp"

namespace ontoplan::geometry::detail {

void SegmentBuckets::add(std::size_t id, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d lo = a.cwiseMin(b).array() - reach_;
  const Eigen::Vector3d hi = a.cwiseMax(b).array() + reach_;
  // A point of a cube is within the reach of the segment only if the cube's centre is within
  // the reach plus half the cube's diagonal.
  const double limit = reach_ + 0.5 * std::sqrt(3.0) * bucket_;
  for (auto x = gridCell(lo.x(), bucket_); x <= gridCell(hi.x(), bucket_); ++x)
    for (auto y = gridCell(lo.y(), bucket_); y <= gridCell(hi.y(), bucket_); ++y)
      for (auto z = gridCell(lo.z(), bucket_); z <= gridCell(hi.z(), bucket_); ++z) {
        const Eigen::Vector3d centre =
            (Eigen::Vector3d(static_cast<double>(x), static_cast<double>(y), static_cast<double>(z))
                 .array() +
             0.5) *
            bucket_;
        if (distanceToSegment(centre, a, b) <= limit) buckets_[packGrid(x, y, z)].push_back(id);
      }
}

std::vector<std::size_t> SegmentBuckets::near(std::span<const Eigen::Vector3d> points) const {
  std::unordered_set<std::int64_t> cubes;
  for (const auto& p : points)
    cubes.insert(
        packGrid(gridCell(p.x(), bucket_), gridCell(p.y(), bucket_), gridCell(p.z(), bucket_)));
  std::vector<std::size_t> ids;
  for (auto key : cubes)
    if (auto it = buckets_.find(key); it != buckets_.end())
      ids.insert(ids.end(), it->second.begin(), it->second.end());
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

}  // namespace ontoplan::geometry::detail
