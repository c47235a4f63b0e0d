// Segmentation of synthetic sonar slices into circle candidates.
#include "ontoplan/geometry/slice_segmentation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "synthetic.hpp"

namespace ontoplan::geometry {
namespace {

using std::numbers::pi;
using testing::arc;
using testing::wall;

void append(std::vector<Eigen::Vector2d>& to, const std::vector<Eigen::Vector2d>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

/// The candidate whose centre is nearest to `centre`.
const CircleCandidate* nearest(const std::vector<CircleCandidate>& found,
                               const Eigen::Vector2d& centre) {
  const CircleCandidate* best = nullptr;
  for (const auto& c : found)
    if (!best || (c.fit.centre - centre).norm() < (best->fit.centre - centre).norm()) best = &c;
  return best;
}

TEST(SliceSegmentation, TwoPillarsAndAWallGiveExactlyTwoCircles) {
  std::mt19937 rng(7);
  // The sensor is at the origin looking along +y: it sees the near half of each pillar.
  std::vector<Eigen::Vector2d> slice;
  append(slice, arc({-3, 6}, 0.5, -pi, pi, 45, 0.0, rng));
  append(slice, arc({2.5, 8}, 0.8, -pi, pi, 60, 0.0, rng));
  append(slice, wall({-8, 12}, {8, 12}, 0.1, 0.0, rng));
  auto found = segmentCircles(slice);
  ASSERT_EQ(found.size(), 2u);
  const auto* first = nearest(found, {-3, 6});
  const auto* second = nearest(found, {2.5, 8});
  ASSERT_NE(first, second);
  EXPECT_LT((first->fit.centre - Eigen::Vector2d(-3, 6)).norm(), 1e-6);
  EXPECT_NEAR(first->fit.radius, 0.5, 1e-6);
  EXPECT_LT((second->fit.centre - Eigen::Vector2d(2.5, 8)).norm(), 1e-6);
  EXPECT_NEAR(second->fit.radius, 0.8, 1e-6);
  EXPECT_EQ(first->indices.size(), 45u);  // every arc point, none of the wall's
  EXPECT_EQ(second->indices.size(), 60u);
  for (const auto& c : found)
    for (auto i : c.indices) EXPECT_LT(i, 105u) << "a wall point joined a circle";
}

TEST(SliceSegmentation, NoisySliceStillGivesTheTwoPillars) {
  std::mt19937 rng(8);
  std::vector<Eigen::Vector2d> slice;
  append(slice, arc({-3, 6}, 0.5, -pi, pi, 45, 0.02 * 0.5, rng));
  append(slice, arc({2.5, 8}, 0.8, -pi * 0.9, pi * 0.8, 60, 0.02 * 0.8, rng));
  append(slice, wall({-8, 12}, {8, 12}, 0.1, 0.01, rng));
  // Scattered speckle across the scene.
  std::uniform_real_distribution<> x(-8, 8), y(1, 12);
  for (int i = 0; i < 30; ++i) slice.emplace_back(x(rng), y(rng));
  auto found = segmentCircles(slice);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_LT((nearest(found, {-3, 6})->fit.centre - Eigen::Vector2d(-3, 6)).norm(), 0.05);
  EXPECT_LT((nearest(found, {2.5, 8})->fit.centre - Eigen::Vector2d(2.5, 8)).norm(), 0.08);
}

TEST(SliceSegmentation, WallsAndCornersAreNotCircles) {
  std::mt19937 rng(9);
  std::vector<Eigen::Vector2d> slice;
  append(slice, wall({-5, 5}, {5, 5}, 0.1, 0.01, rng));
  append(slice, wall({5, 5}, {5, -5}, 0.1, 0.01, rng));
  EXPECT_TRUE(segmentCircles(slice).empty());
}

TEST(SliceSegmentation, TooSmallAndEmptySlicesGiveNothing) {
  std::mt19937 rng(10);
  EXPECT_TRUE(segmentCircles(std::vector<Eigen::Vector2d>{}).empty());
  const auto few = arc({0, 3}, 0.5, -pi, pi, 6, 0, rng);
  EXPECT_TRUE(segmentCircles(few).empty());
  std::vector<Eigen::Vector2d> bad = {{std::nan(""), 0},
                                      {1, std::numeric_limits<double>::infinity()}};
  EXPECT_TRUE(segmentCircles(bad).empty());
}

TEST(SliceSegmentation, ALargePillarIsFound) {
  std::mt19937 rng(11);
  const auto slice = arc({0, 12}, 5, -pi * 0.85, pi * 0.7, 120, 0.02, rng);  // 2 cm sonar noise
  auto found = segmentCircles(slice);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_LT((found[0].fit.centre - Eigen::Vector2d(0, 12)).norm(), 0.05 * 5);
  EXPECT_NEAR(found[0].fit.radius, 5, 0.05 * 5);
}

}  // namespace
}  // namespace ontoplan::geometry
