// Spatial hash of voxel centres.
#include "ontoplan/geometry/voxel_index.hpp"

#include <algorithm>
#include <cmath>

#include "grid_key.hpp"

namespace ontoplan::geometry {
using detail::gridCell;
using detail::gridField;
using detail::packGrid;

double distanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

VoxelIndex::VoxelIndex(double voxelSize, double bucketSize)
    : voxel_(voxelSize), bucket_(std::max(bucketSize, voxelSize)) {}

VoxelIndex::Key VoxelIndex::voxelKey(const Eigen::Vector3d& p) const {
  return packGrid(gridCell(p.x(), voxel_), gridCell(p.y(), voxel_), gridCell(p.z(), voxel_));
}

Eigen::Vector3d VoxelIndex::voxelCentre(Key k) const {
  return Eigen::Vector3d((static_cast<double>(gridField(k, 0)) + 0.5) * voxel_,
                         (static_cast<double>(gridField(k, 1)) + 0.5) * voxel_,
                         (static_cast<double>(gridField(k, 2)) + 0.5) * voxel_);
}

VoxelIndex::Key VoxelIndex::bucketKey(std::int64_t bx, std::int64_t by, std::int64_t bz) const {
  return packGrid(bx, by, bz);
}

VoxelIndex::Key VoxelIndex::bucketOf(Key voxel) const {
  const Eigen::Vector3d c = voxelCentre(voxel);
  return bucketKey(gridCell(c.x(), bucket_), gridCell(c.y(), bucket_), gridCell(c.z(), bucket_));
}

void VoxelIndex::insert(const Eigen::Vector3d& point) {
  const Key k = voxelKey(point);
  const Key b = bucketOf(k);
  if (buckets_[b].insert(k).second) ++size_;
}

void VoxelIndex::erase(const Eigen::Vector3d& point) {
  const Key k = voxelKey(point);
  const Key b = bucketOf(k);
  auto it = buckets_.find(b);
  if (it == buckets_.end()) return;
  if (it->second.erase(k)) --size_;
  if (it->second.empty()) buckets_.erase(it);
}

bool VoxelIndex::contains(const Eigen::Vector3d& point) const {
  const Key k = voxelKey(point);
  const Key b = bucketOf(k);
  auto it = buckets_.find(b);
  return it != buckets_.end() && it->second.count(k) > 0;
}

void VoxelIndex::clear() {
  buckets_.clear();
  size_ = 0;
}

bool VoxelIndex::anyWithin(const Eigen::Vector3d& p, double r) const {
  return anyNearSegment(p, p, r);
}

bool VoxelIndex::anyNearSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                double r) const {
  bool found = false;
  forEachNearSegment(a, b, r, [&](const Eigen::Vector3d&) {
    found = true;
    return false;
  });
  return found;
}

void VoxelIndex::forEachNearSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r,
                                    const std::function<bool(const Eigen::Vector3d&)>& f) const {
  if (buckets_.empty()) return;
  const Eigen::Vector3d lo = a.cwiseMin(b).array() - r;
  const Eigen::Vector3d hi = a.cwiseMax(b).array() + r;
  const double halfDiagonal = 0.5 * std::sqrt(3.0) * bucket_;
  const auto first = [&](double v) { return gridCell(v, bucket_); };
  for (std::int64_t bx = first(lo.x()); bx <= first(hi.x()); ++bx)
    for (std::int64_t by = first(lo.y()); by <= first(hi.y()); ++by)
      for (std::int64_t bz = first(lo.z()); bz <= first(hi.z()); ++bz) {
        const Eigen::Vector3d centre((static_cast<double>(bx) + 0.5) * bucket_,
                                     (static_cast<double>(by) + 0.5) * bucket_,
                                     (static_cast<double>(bz) + 0.5) * bucket_);
        if (distanceToSegment(centre, a, b) > r + halfDiagonal) continue;
        auto it = buckets_.find(bucketKey(bx, by, bz));
        if (it == buckets_.end()) continue;
        for (Key k : it->second) {
          const Eigen::Vector3d c = voxelCentre(k);
          if (distanceToSegment(c, a, b) < r && !f(c)) return;
        }
      }
}

void VoxelIndex::forEach(const std::function<void(const Eigen::Vector3d&)>& f) const {
  for (const auto& [bucket, keys] : buckets_)
    for (Key k : keys) f(voxelCentre(k));
}

}  // namespace ontoplan::geometry
