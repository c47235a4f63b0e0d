// Circle-fit accuracy on generated arcs: median and 95th-percentile centre and radius error over
// the radius, per arc angle, noise, radius and point count, for the hyper fit, the geometric
// (Levenberg-Marquardt) refinement and the known-radius centre fit; then the issue's targets.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>

#include "ontoplan/geometry/circle.hpp"
#include "ontoplan/geometry/slice_segmentation.hpp"
#include "synthetic.hpp"

using namespace ontoplan::geometry;

namespace {

struct Summary {
  double centreMedian = 0, centreP95 = 0, radiusMedian = 0, radiusP95 = 0;
  int failures = 0;  // no circle returned
  int wild = 0;      // a circle whose centre is off by more than the radius
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

enum class Method { Hyper, Geometric, KnownRadius };

Summary measure(Method method, double degrees, double noise, double radius, std::size_t points,
                int trials, std::mt19937& rng) {
  std::vector<double> centre, rad;
  Summary s;
  std::uniform_real_distribution<> start(-std::numbers::pi, std::numbers::pi), place(-20, 20);
  for (int t = 0; t < trials; ++t) {
    const Eigen::Vector2d c(place(rng), place(rng));
    const double span = degrees * std::numbers::pi / 180;
    // A full circle has no end points: spread over 360 * (n-1)/n degrees.
    const double spread = degrees >= 360 ? span * static_cast<double>(points - 1) / points : span;
    const auto pts = ontoplan::geometry::testing::arc(c, radius, start(rng), spread, points,
                                                      noise * radius, rng);
    std::optional<CircleFit> fit;
    if (method == Method::Hyper) {
      fit = hyperFit(pts);
    } else {
      CircleFitOptions options;
      if (method == Method::KnownRadius) options.knownRadius = radius;
      fit = fitCircle(pts, options);
    }
    if (!fit) {
      ++s.failures;
      continue;
    }
    if ((fit->centre - c).norm() > radius) ++s.wild;
    centre.push_back((fit->centre - c).norm() / radius);
    rad.push_back(std::abs(fit->radius - radius) / radius);
  }
  s.centreMedian = quantile(centre, 0.5);
  s.centreP95 = quantile(centre, 0.95);
  s.radiusMedian = quantile(rad, 0.5);
  s.radiusP95 = quantile(rad, 0.95);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const int trials = argc > 1 ? std::atoi(argv[1]) : 2000;
  std::mt19937 rng(2024);
  std::printf("circle fit accuracy, %d trials per row; errors are |error| / R\n", trials);
  std::printf(
      "'fail': no circle returned; 'wild': centre off by more than R (the sample fits\n"
      "another circle better; median and p95 include these)\n");
  std::printf("%-12s %5s %6s %5s %4s | %8s %8s | %8s %8s | %s %s\n", "method", "arc", "noise", "R",
              "n", "c med", "c p95", "r med", "r p95", "fail", "wild");
  const char* names[] = {"hyper", "geometric", "known-R"};
  bool ok = true;
  for (double degrees : {45.0, 90.0, 180.0, 360.0})
    for (double noise : {0.02, 0.05})
      for (double radius : {0.5, 5.0})
        for (std::size_t n : {15u, 40u})
          for (Method m : {Method::Hyper, Method::Geometric, Method::KnownRadius}) {
            const Summary s = measure(m, degrees, noise, radius, n, trials, rng);
            std::printf("%-12s %5.0f %5.0f%% %5.1f %4zu | %8.4f %8.4f | %8.4f %8.4f | %4d %4d\n",
                        names[static_cast<int>(m)], degrees, noise * 100, radius, n, s.centreMedian,
                        s.centreP95, s.radiusMedian, s.radiusP95, s.failures, s.wild);
            if (m == Method::Geometric && degrees >= 90 && s.failures > 0) {
              std::printf("  TARGET MISSED: failures on a %.0f-degree arc\n", degrees);
              ok = false;
            }
            if (m == Method::Geometric && noise == 0.05 && n == 40) {
              const double limit = degrees == 90 ? 0.07 : degrees == 180 ? 0.025 : 1e9;
              if (s.centreMedian >= limit) {
                std::printf("  TARGET MISSED: median %.4f >= %.3f\n", s.centreMedian, limit);
                ok = false;
              }
            }
          }

  // A clean slice with two pillars and a wall must give exactly two circles.
  std::vector<Eigen::Vector2d> slice;
  for (const auto& part : {ontoplan::geometry::testing::arc({-3, 6}, 0.5, -std::numbers::pi,
                                                            std::numbers::pi, 45, 0, rng),
                           ontoplan::geometry::testing::arc({2.5, 8}, 0.8, -std::numbers::pi,
                                                            std::numbers::pi, 60, 0, rng),
                           ontoplan::geometry::testing::wall({-8, 12}, {8, 12}, 0.1, 0, rng)})
    slice.insert(slice.end(), part.begin(), part.end());
  const auto circles = segmentCircles(slice);
  std::printf("clean slice, two pillars and a wall: %zu circles\n", circles.size());
  ok = ok && circles.size() == 2;
  std::printf("%s\n", ok ? "targets: all met" : "targets: MISSED");
  return ok ? 0 : 1;
}
