// Circle fits on exact and noisy arcs with known answers.
#include "ontoplan/geometry/circle.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "synthetic.hpp"

namespace ontoplan::geometry {
namespace {

using std::numbers::pi;
using testing::arc;

TEST(CircleFit, ExactArcsGiveTheCircle) {
  std::mt19937 rng(1);
  for (double span : {0.3, pi / 2, pi, 2 * pi * 0.99}) {
    const Eigen::Vector2d centre(3.5, -1.25);
    const auto points = arc(centre, 0.75, 0.4, span, 12, 0, rng);
    auto hyper = hyperFit(points);
    ASSERT_TRUE(hyper) << span;
    EXPECT_NEAR((hyper->centre - centre).norm(), 0, 1e-9) << span;
    EXPECT_NEAR(hyper->radius, 0.75, 1e-9);
    auto fit = fitCircle(points);
    ASSERT_TRUE(fit);
    EXPECT_NEAR((fit->centre - centre).norm(), 0, 1e-9);
    EXPECT_NEAR(fit->radius, 0.75, 1e-9);
    EXPECT_LT(fit->rmsResidual, 1e-9);
    // Covered: all but the largest gap, between neighbours (span / 11) or across the ends.
    EXPECT_NEAR(fit->arcAngle, 2 * pi - std::max(span / 11, 2 * pi - span), 1e-9);
    EXPECT_EQ(fit->pointCount, 12u);
  }
}

TEST(CircleFit, ThreePointsDetermineACircle) {
  const std::vector<Eigen::Vector2d> points = {{1, 0}, {0, 1}, {-1, 0}};
  auto fit = fitCircle(points);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->centre.norm(), 0, 1e-12);
  EXPECT_NEAR(fit->radius, 1, 1e-12);
}

TEST(CircleFit, DegenerateInputHasNoCircle) {
  const std::vector<Eigen::Vector2d> line = {{0, 0}, {1, 1}, {2, 2}, {3, 3}};
  EXPECT_FALSE(fitCircle(line));
  EXPECT_FALSE(hyperFit(line));
  const std::vector<Eigen::Vector2d> two = {{0, 0}, {1, 0}};
  EXPECT_FALSE(fitCircle(two));
  const std::vector<Eigen::Vector2d> same = {{1, 1}, {1, 1}, {1, 1}};
  EXPECT_FALSE(fitCircle(same));
  const std::vector<Eigen::Vector2d> nan = {{0, 0}, {1, std::nan("")}, {2, 0}};
  EXPECT_FALSE(fitCircle(nan));
  EXPECT_FALSE(fitCircle(std::vector<Eigen::Vector2d>{}));
  CircleFitOptions zero;
  zero.knownRadius = 0;
  EXPECT_FALSE(fitCircle(std::vector<Eigen::Vector2d>{{0, 0}, {1, 0}, {0, 1}}, zero));
}

TEST(CircleFit, KnownRadiusFitsTheCentreAlone) {
  std::mt19937 rng(2);
  const Eigen::Vector2d centre(-2, 4);
  const auto points = arc(centre, 0.5, 1.0, pi / 2, 40, 0.025, rng);
  CircleFitOptions options;
  options.knownRadius = 0.5;
  auto fit = fitCircle(points, options);
  ASSERT_TRUE(fit);
  EXPECT_TRUE(fit->radiusFixed);
  EXPECT_EQ(fit->radius, 0.5);
  EXPECT_LT((fit->centre - centre).norm(), 0.05 * 0.5);
  EXPECT_EQ(fit->covariance(2, 2), 0);
  EXPECT_GT(fit->covariance(0, 0), 0);
  // Even a straight-looking run of two points lands on the right side only by chance; it must
  // still return a circle of that radius through them.
  const std::vector<Eigen::Vector2d> pair = {{0, 0}, {0.2, 0}};
  auto two = fitCircle(pair, options);
  ASSERT_TRUE(two);
  EXPECT_NEAR(two->centre.norm(), 0.5, 1e-6);
}

// Median centre error over many noisy 90- and 180-degree arcs is within the accuracy the
// hyper fit is known for (Al-Sharadqah and Chernov), and every fit succeeds.
TEST(CircleFit, NoisyArcsAreAccurate) {
  std::mt19937 rng(3);
  for (double span : {pi / 2, pi}) {
    std::vector<double> errors;
    for (int trial = 0; trial < 400; ++trial) {
      const Eigen::Vector2d centre(std::uniform_real_distribution<>(-10, 10)(rng), 2);
      const double from = std::uniform_real_distribution<>(-pi, pi)(rng);
      const auto points = arc(centre, 0.5, from, span, 40, 0.05 * 0.5, rng);
      auto fit = fitCircle(points);
      ASSERT_TRUE(fit);
      errors.push_back((fit->centre - centre).norm() / 0.5);
    }
    std::nth_element(errors.begin(), errors.begin() + 200, errors.end());
    EXPECT_LT(errors[200], span < 2 ? 0.07 : 0.025) << span;
  }
}

// The covariance predicts the scatter of the estimates: over repeated noisy fits, the standard
// deviation of the centre's x matches the mean predicted one within 30%.
TEST(CircleFit, CovarianceMatchesTheScatter) {
  std::mt19937 rng(4);
  double sum = 0, sum2 = 0, predicted = 0;
  const int trials = 500;
  for (int i = 0; i < trials; ++i) {
    const auto points = arc({0, 0}, 1.0, 0, pi, 60, 0.02, rng);
    auto fit = fitCircle(points);
    ASSERT_TRUE(fit);
    sum += fit->centre.x();
    sum2 += fit->centre.x() * fit->centre.x();
    predicted += std::sqrt(fit->covariance(0, 0));
  }
  const double mean = sum / trials;
  const double observed = std::sqrt(sum2 / trials - mean * mean);
  EXPECT_NEAR(observed / (predicted / trials), 1.0, 0.3);
}

TEST(ArcCoverage, LargestGapDecides) {
  const std::vector<Eigen::Vector2d> quarter = {{1, 0}, {std::sqrt(0.5), std::sqrt(0.5)}, {0, 1}};
  EXPECT_NEAR(arcCoverage(quarter, {0, 0}), pi / 2, 1e-12);
  const std::vector<Eigen::Vector2d> opposite = {{1, 0}, {-1, 0}};
  EXPECT_NEAR(arcCoverage(opposite, {0, 0}), pi, 1e-12);
  // Across the +-pi cut.
  const std::vector<Eigen::Vector2d> wrap = {{-1, 0.1}, {-1, -0.1}};
  EXPECT_NEAR(arcCoverage(wrap, {0, 0}), 2 * std::atan2(0.1, 1), 1e-12);
  EXPECT_EQ(arcCoverage(std::vector<Eigen::Vector2d>{{1, 0}}, {0, 0}), 0);
}

}  // namespace
}  // namespace ontoplan::geometry
