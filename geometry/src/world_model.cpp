// The world model over OctoMap; the only translation unit that includes OctoMap.
#include "ontoplan/geometry/world_model.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ontoplan::geometry {
namespace {

octomap::point3d toOcto(const Eigen::Vector3d& p) {
  return octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()),
                          static_cast<float>(p.z()));
}

/// Whether the segment a-b meets the axis-aligned cube (slab test).
bool segmentMeetsCube(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                      const Eigen::Vector3d& centre, double half) {
  const Eigen::Vector3d d = b - a;
  double t0 = 0, t1 = 1;
  for (int i = 0; i < 3; ++i) {
    const double lo = centre(i) - half - a(i), hi = centre(i) + half - a(i);
    if (std::abs(d(i)) < 1e-15) {
      if (lo > 0 || hi < 0) return false;
      continue;
    }
    double ta = lo / d(i), tb = hi / d(i);
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

struct WorldModel::Tree {
  explicit Tree(double resolution) : octree(resolution) {}
  octomap::OcTree octree;
};

WorldModel::WorldModel(WorldModelOptions options)
    : options_(options),
      tree_(std::make_unique<Tree>(options.resolution)),
      occupied_(options.resolution, 1.0) {}
WorldModel::~WorldModel() = default;
WorldModel::WorldModel(WorldModel&&) noexcept = default;
WorldModel& WorldModel::operator=(WorldModel&&) noexcept = default;

void WorldModel::insertScan(const Eigen::Vector3d& origin, std::span<const Eigen::Vector3d> hits,
                            std::span<const Eigen::Vector3d> misses) {
  if (!origin.allFinite()) return;
  octomap::Pointcloud cloud;
  cloud.reserve(hits.size() + misses.size());
  std::vector<Eigen::Vector3d> ends;  // where each ray's free part ends
  ends.reserve(hits.size() + misses.size());
  const double range = options_.maxRange;
  for (const auto& h : hits) {
    if (!h.allFinite()) continue;
    cloud.push_back(toOcto(h));
    const Eigen::Vector3d d = h - origin;
    ends.push_back(d.norm() > range ? Eigen::Vector3d(origin + d * (range / d.norm())) : h);
  }
  // A miss ends beyond the range so that only its free part is inserted.
  const double beyond = range + 2 * options_.resolution;
  for (const auto& m : misses) {
    if (!m.allFinite() || !(m.norm() > 0)) continue;
    cloud.push_back(toOcto(origin + beyond * m.normalized()));
    ends.push_back(origin + range * m.normalized());
  }
  // Inner nodes are not kept up to date (no query reads them); writeBinary() updates them.
  tree_->octree.insertPointCloud(cloud, toOcto(origin), range, /*lazy_eval=*/true,
                                 /*discretize=*/true);
  // Cells whose blocking may have changed: the hits, and the occupied cells the rays crossed.
  std::vector<Eigen::Vector3d> candidates(hits.begin(), hits.end());
  const double reach = 0.5 * std::sqrt(3.0) * options_.resolution;
  for (const auto& end : ends)
    occupied_.forEachNearSegment(origin, end, reach, [&](const Eigen::Vector3d& c) {
      candidates.push_back(c);
      return true;
    });
  refresh(candidates);
}

void WorldModel::refresh(std::span<const Eigen::Vector3d> cells) {
  auto& tree = tree_->octree;
  for (const auto& p : cells) {
    octomap::OcTreeKey key;
    if (!p.allFinite() || !tree.coordToKeyChecked(toOcto(p), key)) continue;
    const octomap::point3d c = tree.keyToCoord(key);
    const Eigen::Vector3d centre(c.x(), c.y(), c.z());
    // Only a change of blocking matters to the queries: unknown and free both let a vehicle
    // pass, so a cell that became known free is not a change unless it was occupied.
    const octomap::OcTreeNode* node = tree.search(key);
    const bool occupied = node && tree.isNodeOccupied(node);
    if (occupied == occupied_.contains(centre)) continue;
    if (occupied)
      occupied_.insert(centre);
    else
      occupied_.erase(centre);
    pendingChanges_.push_back(centre);
  }
}

Occupancy WorldModel::at(const Eigen::Vector3d& p) const {
  const octomap::OcTreeNode* node = tree_->octree.search(toOcto(p));
  if (!node) return Occupancy::Unknown;
  return tree_->octree.isNodeOccupied(node) ? Occupancy::Occupied : Occupancy::Free;
}

double WorldModel::blockingRadius(double radius) const {
  return radius + 0.5 * std::sqrt(3.0) * options_.resolution;
}

bool WorldModel::isSphereFree(const Eigen::Vector3d& p, double radius) const {
  return !occupied_.anyWithin(p, blockingRadius(radius));
}

bool WorldModel::isEdgeFree(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            double radius) const {
  return !occupied_.anyNearSegment(a, b, blockingRadius(radius));
}

bool WorldModel::isRingFree(const Eigen::Vector2d& centre, double inner, double outer,
                            double z) const {
  const double half = 0.5 * (outer - inner), middle = 0.5 * (inner + outer);
  if (!(half > 0) || !(middle > 0)) return true;
  const auto count = static_cast<std::size_t>(std::ceil(2 * std::numbers::pi * middle / half));
  for (std::size_t i = 0; i < count; ++i) {
    const double angle = 2 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(count);
    const Eigen::Vector3d p(centre.x() + middle * std::cos(angle),
                            centre.y() + middle * std::sin(angle), z);
    if (!isSphereFree(p, half)) return false;
  }
  return true;
}

bool WorldModel::isVisible(const Eigen::Vector3d& from, const Eigen::Vector3d& target,
                           double targetTolerance) const {
  const double half = 0.5 * options_.resolution;
  bool blocked = false;
  // Candidates: cells whose circumscribed sphere meets the line; then the exact cube test.
  occupied_.forEachNearSegment(from, target, blockingRadius(0), [&](const Eigen::Vector3d& c) {
    if ((c - target).norm() <= targetTolerance) return true;
    if (segmentMeetsCube(from, target, c, half)) blocked = true;
    return !blocked;
  });
  return !blocked;
}

std::vector<Eigen::Vector3d> WorldModel::frontier(const Box& box, double spacing) const {
  std::vector<Eigen::Vector3d> result;
  if (!(spacing > 0)) return result;
  static const Eigen::Vector3d steps[6] = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(),
                                           Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitY(),
                                           Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()};
  for (double x = box.min.x(); x <= box.max.x() + 1e-9; x += spacing)
    for (double y = box.min.y(); y <= box.max.y() + 1e-9; y += spacing)
      for (double z = box.min.z(); z <= box.max.z() + 1e-9; z += spacing) {
        const Eigen::Vector3d p(x, y, z);
        if (at(p) != Occupancy::Unknown) continue;
        for (const auto& s : steps)
          if (at(p + spacing * s) == Occupancy::Free) {
            result.push_back(p);
            break;
          }
      }
  return result;
}

double WorldModel::unknownFraction(const Box& box, double spacing) const {
  if (!(spacing > 0)) return 0;
  std::size_t total = 0, unknown = 0;
  for (double x = box.min.x(); x <= box.max.x() + 1e-9; x += spacing)
    for (double y = box.min.y(); y <= box.max.y() + 1e-9; y += spacing)
      for (double z = box.min.z(); z <= box.max.z() + 1e-9; z += spacing) {
        ++total;
        if (at(Eigen::Vector3d(x, y, z)) == Occupancy::Unknown) ++unknown;
      }
  return total ? static_cast<double>(unknown) / static_cast<double>(total) : 0;
}

void WorldModel::confirmPillar(const Eigen::Vector2d& centre, double radius, double zMin,
                               double zMax, double margin) {
  auto& tree = tree_->octree;
  const double res = options_.resolution;
  const float occupiedValue = tree.getClampingThresMaxLog();
  const float freeValue = tree.getClampingThresMinLog();
  const double reach = radius + std::max(margin, 0.0);
  const auto cell = [&](double v) { return (std::floor(v / res) + 0.5) * res; };
  std::vector<Eigen::Vector3d> touched;
  for (double x = cell(centre.x() - reach); x <= centre.x() + reach; x += res)
    for (double y = cell(centre.y() - reach); y <= centre.y() + reach; y += res) {
      const double d = std::hypot(x - centre.x(), y - centre.y());
      if (d > reach) continue;
      for (double z = cell(zMin); z <= zMax; z += res) {
        const Eigen::Vector3d p(x, y, z);
        if (d <= radius) {
          tree.setNodeValue(toOcto(p), occupiedValue, /*lazy_eval=*/true);
          touched.push_back(p);
        } else if (d > radius + res && occupied_.contains(p)) {
          tree.setNodeValue(toOcto(p), freeValue, /*lazy_eval=*/true);
          touched.push_back(p);
        }
      }
    }
  refresh(touched);
}

std::size_t WorldModel::removeSpeckles() {
  std::vector<Eigen::Vector3d> lonely;
  const double res = options_.resolution;
  occupied_.forEach([&](const Eigen::Vector3d& c) {
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
          if ((dx || dy || dz) && occupied_.contains(c + res * Eigen::Vector3d(dx, dy, dz))) return;
    lonely.push_back(c);
  });
  auto& tree = tree_->octree;
  for (const auto& c : lonely) tree.setNodeValue(toOcto(c), tree.getClampingThresMinLog(), true);
  refresh(lonely);
  return lonely.size();
}

MapChanges WorldModel::takeChanges() {
  MapChanges changes;
  changes.cellSize = options_.resolution;
  changes.cells.swap(pendingChanges_);
  return changes;
}

void WorldModel::forEachOccupied(const std::function<void(const Eigen::Vector3d&)>& f) const {
  // Walks the octree itself (not the index), so tests can check the index against it.
  const auto& tree = tree_->octree;
  const double res = options_.resolution;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const double size = it.getSize();
    const octomap::point3d c = it.getCoordinate();
    if (size <= res * 1.5) {
      f(Eigen::Vector3d(c.x(), c.y(), c.z()));
      continue;
    }
    // A pruned node: every finest cell inside it.
    const int n = static_cast<int>(std::lround(size / res));
    const Eigen::Vector3d corner =
        Eigen::Vector3d(c.x(), c.y(), c.z()).array() - 0.5 * size + 0.5 * res;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) f(corner + res * Eigen::Vector3d(i, j, k));
  }
}

bool WorldModel::writeBinary(const std::string& path) const {
  tree_->octree.updateInnerOccupancy();
  return tree_->octree.writeBinaryConst(path);
}

}  // namespace ontoplan::geometry
