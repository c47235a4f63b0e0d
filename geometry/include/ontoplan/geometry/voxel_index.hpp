#pragma once
// A spatial hash of voxel centres (the occupied cells of the world model, or the cells a map
// update changed) answering "is any voxel within r of this point / segment" quickly.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace ontoplan::geometry {

class VoxelIndex {
 public:
  /// voxelSize: the edge of a voxel (centres sit at (i + 0.5) * voxelSize); bucketSize: the
  /// edge of a hash bucket, a few voxels.
  explicit VoxelIndex(double voxelSize, double bucketSize = 1.0);

  /// Idempotent; the voxel containing `point` is the one inserted or erased.
  void insert(const Eigen::Vector3d& point);
  void erase(const Eigen::Vector3d& point);
  bool contains(const Eigen::Vector3d& point) const;
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  void clear();
  double voxelSize() const { return voxel_; }

  /// Any voxel centre closer than r to p.
  bool anyWithin(const Eigen::Vector3d& p, double r) const;
  /// Any voxel centre closer than r to the segment a-b.
  bool anyNearSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r) const;
  /// Calls f with every voxel centre closer than r to the segment a-b (stops when f is false).
  void forEachNearSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r,
                          const std::function<bool(const Eigen::Vector3d&)>& f) const;
  /// Calls f with every voxel centre.
  void forEach(const std::function<void(const Eigen::Vector3d&)>& f) const;

 private:
  using Key = std::int64_t;
  Key voxelKey(const Eigen::Vector3d& p) const;
  Eigen::Vector3d voxelCentre(Key k) const;
  Key bucketKey(std::int64_t bx, std::int64_t by, std::int64_t bz) const;
  /// The bucket holding a voxel.
  Key bucketOf(Key voxel) const;

  double voxel_, bucket_;
  std::size_t size_ = 0;
  std::unordered_map<Key, std::unordered_set<Key>> buckets_;
};

/// Distance from p to the segment a-b.
double distanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b);

}  // namespace ontoplan::geometry
