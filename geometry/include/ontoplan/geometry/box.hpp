#pragma once
// An axis-aligned box: the mission volume, a query region.
#include <Eigen/Core>

namespace ontoplan::geometry {

struct Box {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();

  bool contains(const Eigen::Vector3d& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
};

}  // namespace ontoplan::geometry
