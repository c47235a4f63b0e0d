// Fusion of circle fits across slices and pings.
#include "ontoplan/geometry/circle_merger.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "synthetic.hpp"

namespace ontoplan::geometry {
namespace {

using std::numbers::pi;
using testing::arc;

TEST(CircleMerger, ArcsFromSeveralSidesTightenOneEstimate) {
  std::mt19937 rng(21);
  const Eigen::Vector2d centre(4, -2);
  CircleMerger merger;
  double firstSpread = 0, firstArc = 0;
  // Four pings from four sides, each a 70-degree arc, at two depths.
  for (int side = 0; side < 4; ++side) {
    const auto points = arc(centre, 0.6, side * pi / 2, 70 * pi / 180, 30, 0.03, rng);
    auto fit = fitCircle(points);
    ASSERT_TRUE(fit);
    EXPECT_EQ(merger.add(*fit, points, side % 2 ? -3.0 : -5.0), 0u);
    if (side == 0) {
      firstSpread = merger.tracks()[0].estimate.covariance.trace();
      firstArc = merger.tracks()[0].estimate.arcAngle;
    }
  }
  ASSERT_EQ(merger.tracks().size(), 1u);
  const auto& track = merger.tracks()[0];
  EXPECT_EQ(track.observations, 4u);
  EXPECT_EQ(track.minDepth, -5.0);
  EXPECT_EQ(track.maxDepth, -3.0);
  EXPECT_GT(track.estimate.arcAngle, firstArc + pi);
  const double finalError = (track.estimate.centre - centre).norm();
  EXPECT_LT(finalError, 0.02);
  EXPECT_LT(track.estimate.covariance.trace(), 0.25 * firstSpread);
  EXPECT_NEAR(track.estimate.radius, 0.6, 0.02);
}

TEST(CircleMerger, DistinctPillarsKeepDistinctTracks) {
  std::mt19937 rng(22);
  CircleMerger merger;
  const Eigen::Vector2d a(0, 0), b(1.3, 0);  // 0.2 m apart at the surfaces
  for (int i = 0; i < 3; ++i) {
    for (const auto& c : {a, b}) {
      const auto points = arc(c, 0.55, -pi / 2 - 0.6 + i * 0.3, pi / 2, 25, 0.01, rng);
      auto fit = fitCircle(points);
      ASSERT_TRUE(fit);
      merger.add(*fit, points, -4);
    }
  }
  ASSERT_EQ(merger.tracks().size(), 2u);
  EXPECT_LT((merger.tracks()[0].estimate.centre - a).norm(), 0.05);
  EXPECT_LT((merger.tracks()[1].estimate.centre - b).norm(), 0.05);
  EXPECT_EQ(merger.tracks()[0].observations, 3u);
  EXPECT_EQ(merger.find(1)->id, 1u);
  EXPECT_EQ(merger.find(2), nullptr);
}

TEST(CircleMerger, TracksThatTurnOutToBeOneStructureMerge) {
  std::mt19937 rng(24);
  CircleMerger merger;
  const Eigen::Vector2d centre(2, 2);
  // A poor fit (its estimate off by more than the gate) opens a second track; once that
  // track's own refit lands on the first structure, the two merge into one.
  const auto good = arc(centre, 0.8, 0, std::numbers::pi, 40, 0.005, rng);
  merger.add(*fitCircle(good), good, -5);
  CircleFit poor;
  poor.centre = centre + Eigen::Vector2d(0, -0.75);
  poor.radius = 0.2;
  const auto few = arc(centre, 0.8, -std::numbers::pi / 2 - 0.05, 0.1, 6, 0, rng);
  ASSERT_EQ(merger.add(poor, few, -5), 1u);
  const auto rest = arc(centre, 0.8, -std::numbers::pi, std::numbers::pi, 40, 0.005, rng);
  const auto joined = merger.add(*fitCircle(rest), rest, -4);
  std::size_t alive = 0;
  for (const auto& t : merger.tracks()) alive += t.alive;
  EXPECT_EQ(alive, 1u);
  EXPECT_TRUE(merger.tracks()[joined].alive);
  EXPECT_LT((merger.tracks()[joined].estimate.centre - centre).norm(), 0.01);
  EXPECT_GT(merger.tracks()[joined].estimate.arcAngle, 1.9 * std::numbers::pi);
}

TEST(CircleMerger, MemoryIsBoundedPerSector) {
  std::mt19937 rng(23);
  CircleMergerOptions options;
  options.pointsPerSector = 4;
  options.knownRadius = 1.0;
  CircleMerger merger(options);
  for (int ping = 0; ping < 50; ++ping) {
    const auto points = arc({0, 0}, 1.0, 0, pi, 100, 0.01, rng);
    auto fit = fitCircle(points);
    ASSERT_TRUE(fit);
    merger.add(*fit, points, 0);
  }
  const auto& estimate = merger.tracks()[0].estimate;
  EXPECT_LE(estimate.pointCount, 72u * 4u);
  EXPECT_TRUE(estimate.radiusFixed);
  EXPECT_LT(estimate.centre.norm(), 0.01);
}

}  // namespace
}  // namespace ontoplan::geometry
