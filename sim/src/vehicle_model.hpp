#pragma once
// How a simulated vehicle carries out one action of the domain: how long it really takes (its
// own kinematics and the current, not the plan's estimate), where it ends, whether it fails or
// stalls.
#include <Eigen/Core>
#include <random>
#include <string>

#include "ontoplan/sim/scenario.hpp"

namespace ontoplan::sim::detail {

struct ActionOutcome {
  double duration = 0;  // seconds until it ends by itself (when it does not stall)
  Eigen::Vector3d endPosition;
  bool success = true;
  /// It hangs and never ends by itself; only a cancellation stops it (where it then is).
  bool stalls = false;
};

/// The outcome of `action` by a vehicle of `speed` (m/s of a fast hover) and `drift` (m) at
/// `position`, whose target (a waypoint, or what it observes) is at `target`.
ActionOutcome simulateAction(const std::string& action, const Eigen::Vector3d& position,
                             const Eigen::Vector3d& target, double speed, double drift,
                             const Scenario& scenario, std::mt19937_64& rng);

/// Where a vehicle is `elapsed` seconds into an action that started at `from`.
Eigen::Vector3d positionDuring(const ActionOutcome& outcome, const Eigen::Vector3d& from,
                               double elapsed);

bool isMove(const std::string& action);

/// Whether a light at `light` shines on `target` obliquely for a camera at `camera`: seen from
/// the target, in the horizontal plane, they are 20 to 160 degrees apart (nearer, the light's
/// backscatter blinds the camera; further, the camera sees the unlit side). The ontology's
/// auv:obliqueMaxCosine says the same of waypoints.
bool obliqueLight(const Eigen::Vector3d& target, const Eigen::Vector3d& camera,
                  const Eigen::Vector3d& light);

}  // namespace ontoplan::sim::detail
