#pragma once
// Visibility of inspection targets from waypoints and the quality of an observation: the
// paper's `cansee` and `obs`.
#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

#include "ontoplan/geometry/world_model.hpp"

namespace ontoplan::geometry {

/// A surface point to inspect, with its outward normal.
struct InspectionTarget {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();
};

struct ObservationModel {
  /// Quality is full up to this distance and falls linearly to zero at maxRange.
  double idealRange = 2;
  double maxRange = 8;
  /// Views more oblique than this (degrees from the normal) see nothing.
  double maxIncidence = 75;
  /// Occupied cells this close to the target are its own surface, not an occlusion.
  double surfaceTolerance = 0.25;
};

/// Quality in [0, 1] of observing the target from `from`, ignoring occlusion: the cosine of the
/// incidence angle times the range factor; 0 behind the surface, beyond range or too oblique.
double observationQuality(const Eigen::Vector3d& from, const InspectionTarget& target,
                          const ObservationModel& model);

/// A waypoint from which a target can be seen, and how well.
struct Sighting {
  std::size_t waypoint = 0, target = 0;
  double quality = 0;
};

/// Every (waypoint, target) pair with positive quality and a clear line of sight in the world
/// model, ordered by waypoint then target.
std::vector<Sighting> computeSightings(const WorldModel& world,
                                       std::span<const Eigen::Vector3d> waypoints,
                                       std::span<const InspectionTarget> targets,
                                       const ObservationModel& model);

}  // namespace ontoplan::geometry
