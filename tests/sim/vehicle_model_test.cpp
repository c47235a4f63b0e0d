// The simulated vehicles: time from their own kinematics and the current, stalls, and which
// lights are oblique.
#include "../../sim/src/vehicle_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ontoplan::sim::detail {
namespace {

pddl::ActionRole move(pddl::ActionRole::Ends ends) {
  pddl::ActionRole role;
  role.kind = pddl::ActionRole::Kind::Move;
  role.ends = ends;
  return role;
}
const pddl::ActionRole kControlled = move(pddl::ActionRole::Ends::At);
const pddl::ActionRole kFast = move(pddl::ActionRole::Ends::Near);

Eigen::Vector3d at(double degrees, double r) {
  const double t = degrees * M_PI / 180;
  return {r * std::cos(t), r * std::sin(t), -5};
}

TEST(VehicleModel, OnlyALightFromTheSideIsOblique) {
  const Eigen::Vector3d pillar(0, 0, -5);
  EXPECT_FALSE(obliqueLight(pillar, at(0, 4), at(10, 6)));  // beside the camera: backscatter
  EXPECT_TRUE(obliqueLight(pillar, at(0, 4), at(45, 6)));
  EXPECT_TRUE(obliqueLight(pillar, at(0, 4), at(-90, 3)));
  EXPECT_FALSE(obliqueLight(pillar, at(0, 4), at(175, 6)));  // behind the pillar
  EXPECT_FALSE(obliqueLight(pillar, pillar, at(90, 6)));
}

TEST(VehicleModel, TheCurrentSlowsAMoveAgainstItAndSpeedsOneWithIt) {
  Scenario calm;
  Scenario flowing;
  flowing.current = {0.2, 0};
  const Eigen::Vector3d a(0, 0, -5), b(10, 0, -5);
  std::mt19937_64 rng(1);
  const double still = simulateAction(kControlled, 20, a, b, 0.5, 0.3, calm, rng).duration;
  EXPECT_NEAR(still, 10 / 0.25, 1e-9);
  EXPECT_NEAR(simulateAction(kControlled, 20, a, b, 0.5, 0.3, flowing, rng).duration, 10 / 0.45,
              1e-9);
  // Against a current stronger than the vehicle it still makes a fifth of its speed.
  EXPECT_NEAR(simulateAction(kControlled, 20, b, a, 0.5, 0.3, flowing, rng).duration, 10 / 0.05,
              1e-9);
}

TEST(VehicleModel, AStalledVehicleStaysWhereItWas) {
  Scenario s;
  s.actionStallRate = 0.9;
  std::mt19937_64 rng(2);
  const Eigen::Vector3d a(0, 0, -5), b(10, 0, -5);
  std::size_t stalled = 0;
  for (int i = 0; i < 50; ++i) {
    const auto outcome = simulateAction(kFast, 20, a, b, 0.5, 0.3, s, rng);
    if (!outcome.stalls) {
      EXPECT_NEAR((positionDuring(outcome, a, outcome.duration / 2) - a).norm(),
                  0.5 * (outcome.endPosition - a).norm(), 1e-9);
      continue;
    }
    ++stalled;
    EXPECT_EQ(positionDuring(outcome, a, 100), a);
  }
  EXPECT_GT(stalled, 35u);
  EXPECT_LT(stalled, 50u);
}

TEST(VehicleModel, ObservationsAndLightsTakeThePlannedTimeWhereTheyAre) {
  Scenario s;
  s.actionFailureRate = 1;  // every action fails, but a light
  std::mt19937_64 rng(3);
  const Eigen::Vector3d a(0, 0, -5), b(10, 0, -5);
  pddl::ActionRole light;
  light.kind = pddl::ActionRole::Kind::Light;
  pddl::ActionRole observe;
  observe.kind = pddl::ActionRole::Kind::Observe;
  const auto lit = simulateAction(light, 42, a, b, 0.5, 0.3, s, rng);
  EXPECT_TRUE(lit.success);
  EXPECT_DOUBLE_EQ(lit.duration, 42);
  EXPECT_EQ(lit.endPosition, a);
  const auto seen = simulateAction(observe, 7, a, b, 0.5, 0.3, s, rng);
  EXPECT_FALSE(seen.success);
  EXPECT_DOUBLE_EQ(seen.duration, 7);
  // A correction takes its planned time and the way back at half speed.
  pddl::ActionRole correct;
  correct.kind = pddl::ActionRole::Kind::Correct;
  s.actionFailureRate = 0;
  EXPECT_NEAR(
      simulateAction(correct, 3, a + Eigen::Vector3d(0, 1, 0), a, 0.5, 0.3, s, rng).duration,
      3 + 1 / 0.25, 1e-9);
}

}  // namespace
}  // namespace ontoplan::sim::detail
