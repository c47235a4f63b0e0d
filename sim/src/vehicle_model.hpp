#pragma once
// How a simulated vehicle carries out one action of the domain: how long it really takes (its
// own kinematics and the current, not the plan's estimate), where it ends, whether it fails or
// stalls.
#include <Eigen/Core>
#include <random>
#include <string>

#include "ontoplan/compiler/action_role.hpp"
#include "ontoplan/sim/scenario.hpp"

namespace ontoplan::sim::detail {

struct ActionOutcome {
  double duration = 0;  // seconds until it ends by itself (when it does not stall)
  Eigen::Vector3d endPosition;
  bool success = true;
  /// It hangs and never ends by itself; only a cancellation stops it (where it then is).
  bool stalls = false;
};

/// The outcome of an action of `role`, planned to take `planned` seconds, by a vehicle of
/// `speed` (m/s of a fast hover) and `drift` (m) at `position`, whose target (a waypoint, or
/// where it observes from) is at `target`. A move that ends near its target is a fast hover
/// (full speed, drifting), one that ends at it a controlled hover (half speed, precise); a
/// correction takes its planned time and the way back at half speed; any other action stays
/// where it is for its planned time. Lights never fail or stall.
ActionOutcome simulateAction(const pddl::ActionRole& role, double planned,
                             const Eigen::Vector3d& position, const Eigen::Vector3d& target,
                             double speed, double drift, const Scenario& scenario,
                             std::mt19937_64& rng);

/// Where a vehicle is `elapsed` seconds into an action that started at `from`.
Eigen::Vector3d positionDuring(const ActionOutcome& outcome, const Eigen::Vector3d& from,
                               double elapsed);

/// Whether a light at `light` shines on `target` obliquely for a camera at `camera`: seen from
/// the target, in the horizontal plane, they are 20 to 160 degrees apart (nearer, the light's
/// backscatter blinds the camera; further, the camera sees the unlit side). The ontology's
/// auv:obliqueMaxCosine says the same of waypoints.
bool obliqueLight(const Eigen::Vector3d& target, const Eigen::Vector3d& camera,
                  const Eigen::Vector3d& light);

}  // namespace ontoplan::sim::detail
