// The simulated vehicles' kinematics and faults.
#include "vehicle_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ontoplan::sim::detail {
namespace {

/// Speed over ground along the way from `from` to `to` of a vehicle moving at `speed` through
/// the water (the current adds its component along the way; never below a fifth of `speed`).
double groundSpeed(double speed, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                   const Eigen::Vector2d& current) {
  const Eigen::Vector2d way = (to - from).head<2>();
  const double along = way.norm() > 1e-9 ? current.dot(way.normalized()) : 0;
  return std::max(0.2 * speed, speed + along);
}

}  // namespace

ActionOutcome simulateAction(const pddl::ActionRole& role, double planned,
                             const Eigen::Vector3d& position, const Eigen::Vector3d& target,
                             double speed, double drift, const Scenario& scenario,
                             std::mt19937_64& rng) {
  using Kind = pddl::ActionRole::Kind;
  ActionOutcome outcome;
  std::bernoulli_distribution fails(scenario.actionFailureRate);
  outcome.success = !(fails(rng) && role.kind != Kind::Light);
  // Drawn only when stalls can happen, so that a scenario without them keeps its random
  // sequence.
  if (scenario.actionStallRate > 0 && role.kind != Kind::Light) {
    std::bernoulli_distribution stalls(scenario.actionStallRate);
    outcome.stalls = stalls(rng);
  }
  outcome.endPosition = position;
  const double distance = (target - position).norm();
  outcome.duration = planned;  // observations and lights
  if (role.kind == Kind::Move && role.ends == pddl::ActionRole::Ends::Near) {
    outcome.duration = distance / groundSpeed(speed, position, target, scenario.current);
    std::normal_distribution<double> scatter(0, drift);
    outcome.endPosition =
        target + Eigen::Vector3d(scatter(rng), scatter(rng), 0) +
        0.5 * outcome.duration * Eigen::Vector3d(scenario.current.x(), scenario.current.y(), 0);
  } else if (role.kind == Kind::Move) {
    outcome.duration = distance / groundSpeed(0.5 * speed, position, target, scenario.current);
    outcome.endPosition = target;
  } else if (role.kind == Kind::Correct) {
    outcome.duration =
        planned + distance / groundSpeed(0.5 * speed, position, target, scenario.current);
    outcome.endPosition = target;
  }
  if (!outcome.success && role.moves()) {  // aborted half way: back near where it came from
    outcome.duration *= 0.5;
    outcome.endPosition = position;
  }
  outcome.duration = std::max(outcome.duration, 0.1);
  return outcome;
}

bool obliqueLight(const Eigen::Vector3d& target, const Eigen::Vector3d& camera,
                  const Eigen::Vector3d& light) {
  constexpr double kMinDegrees = 20, kMaxDegrees = 160;
  const Eigen::Vector2d a = (camera - target).head<2>(), b = (light - target).head<2>();
  if (a.norm() < 1e-9 || b.norm() < 1e-9) return false;
  const double degrees =
      std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180 / std::numbers::pi;
  return degrees >= kMinDegrees && degrees <= kMaxDegrees;
}

Eigen::Vector3d positionDuring(const ActionOutcome& outcome, const Eigen::Vector3d& from,
                               double elapsed) {
  if (outcome.stalls) return from;  // a stalled vehicle holds where it was
  const double t = std::clamp(elapsed / outcome.duration, 0.0, 1.0);
  return from + t * (outcome.endPosition - from);
}

}  // namespace ontoplan::sim::detail
