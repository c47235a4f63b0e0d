// Visibility and observation quality.
#include "ontoplan/geometry/visibility.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ontoplan::geometry {

double observationQuality(const Eigen::Vector3d& from, const InspectionTarget& target,
                          const ObservationModel& model) {
  const Eigen::Vector3d view = from - target.position;
  const double distance = view.norm();
  const double normalLength = target.normal.norm();
  if (!(distance > 0) || !(normalLength > 0) || distance > model.maxRange) return 0;
  const double cosine = view.dot(target.normal) / (distance * normalLength);
  if (cosine <= std::cos(model.maxIncidence * std::numbers::pi / 180)) return 0;
  double rangeFactor = 1;
  if (distance > model.idealRange && model.maxRange > model.idealRange)
    rangeFactor = (model.maxRange - distance) / (model.maxRange - model.idealRange);
  return std::clamp(cosine * rangeFactor, 0.0, 1.0);
}

std::vector<Sighting> computeSightings(const WorldModel& world,
                                       std::span<const Eigen::Vector3d> waypoints,
                                       std::span<const InspectionTarget> targets,
                                       const ObservationModel& model) {
  std::vector<Sighting> sightings;
  for (std::size_t w = 0; w < waypoints.size(); ++w)
    for (std::size_t t = 0; t < targets.size(); ++t) {
      const double quality = observationQuality(waypoints[w], targets[t], model);
      if (quality <= 0) continue;
      if (!world.isVisible(waypoints[w], targets[t].position, model.surfaceTolerance)) continue;
      sightings.push_back({w, t, quality});
    }
  return sightings;
}

}  // namespace ontoplan::geometry
