// The outline checks that tell a pillar's arc from a corner or a wall's end.
#include "../../geometry/src/outline_checks.hpp"

#include <gtest/gtest.h>

#include "synthetic.hpp"

namespace ontoplan::geometry {
namespace {

using testing::arc;
using testing::wall;

TEST(OutlineChecks, ACornerIsTwoLinesAndAnArcIsNot) {
  std::mt19937 rng(3);
  auto corner = wall({0, 0}, {0, 1}, 0.05, 0, rng);
  for (auto p : wall({0.05, 1}, {0.6, 1}, 0.05, 0, rng)) corner.push_back(p);
  EXPECT_LT(detail::cornerResidual(corner, {0.3, 0.7}), 1e-9);
  EXPECT_GT(detail::lineResidual(corner), 0.1);
  // A 120-degree arc of radius 0.6 is no pair of lines: its chords' sagitta is 0.08 m.
  const auto outline = arc({0, 0}, 0.6, 2.5, 2.1, 60, 0, rng);  // straddles the angle's wrap
  EXPECT_GT(detail::cornerResidual(outline, {0, 0}), 0.02);
  EXPECT_TRUE(std::isinf(detail::cornerResidual(std::vector<Eigen::Vector2d>(5), {0, 0})));
}

TEST(OutlineChecks, ACircleMustLookAsItWouldFromTheSensor) {
  std::mt19937 rng(4);
  CircleFit fit;
  fit.centre = {10, 0};
  fit.radius = 1;
  const Eigen::Vector2d origin(0, 0);
  // The side facing the sensor, tangent to tangent (acos(1/10) either side of the axis).
  const double half = std::acos(0.1);
  const auto front = arc(fit.centre, 1, M_PI - half, 2 * half, 100, 0, rng);
  EXPECT_TRUE(detail::consistentWithView(fit, front, origin, 0.85));
  // Points on its back could not have been seen.
  const auto wrapped = arc(fit.centre, 1, M_PI - 2, 4, 100, 0, rng);
  EXPECT_FALSE(detail::consistentWithView(fit, wrapped, origin, 0.85));
  // A narrow patch of the front: the circle is wider than what was seen.
  const auto patch = arc(fit.centre, 1, M_PI - 0.3, 0.6, 30, 0, rng);
  EXPECT_FALSE(detail::consistentWithView(fit, patch, origin, 0.85));
  EXPECT_FALSE(detail::consistentWithView(fit, front, {10.5, 0}, 0.85));  // sensor inside
}

}  // namespace
}  // namespace ontoplan::geometry
