// Slice segmentation with CGAL's region growing; the only translation unit of the project that
// includes CGAL.
#include "ontoplan/geometry/slice_segmentation.hpp"

#include "outline_checks.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Shape_detection/Region_growing/Region_growing.h>
#include <CGAL/Shape_detection/Region_growing/Region_growing_on_point_set.h>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>
#include <utility>

namespace ontoplan::geometry {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;
using Vector = Kernel::Vector_2;
using PointWithNormal = std::pair<Point, Vector>;
using Input = std::vector<PointWithNormal>;
using PointMap = CGAL::First_of_pair_property_map<PointWithNormal>;
using NormalMap = CGAL::Second_of_pair_property_map<PointWithNormal>;
namespace sd = CGAL::Shape_detection::Point_set;
using KNeighbours = sd::K_neighbor_query<Kernel, Input, PointMap>;
using SphereNeighbours = sd::Sphere_neighbor_query<Kernel, Input, PointMap>;
using CircleRegion = sd::Least_squares_circle_fit_region<Kernel, Input, PointMap, NormalMap>;
using CircleSorting =
    sd::Least_squares_circle_fit_sorting<Kernel, Input, SphereNeighbours, PointMap>;
using RegionGrowing = CGAL::Shape_detection::Region_growing<Input, SphereNeighbours, CircleRegion,
                                                            typename CircleSorting::Seed_map>;

/// Each point with the normal of the line through its nearest neighbours.
Input withNormals(std::span<const Eigen::Vector2d> slice, std::size_t k) {
  Input input;
  input.reserve(slice.size());
  for (const auto& p : slice) input.emplace_back(Point(p.x(), p.y()), Vector(0, 0));
  KNeighbours query(input, std::max<std::size_t>(3, std::min(k, slice.size())));
  std::vector<std::size_t> neighbours;
  for (std::size_t i = 0; i < input.size(); ++i) {
    neighbours.clear();
    query(i, neighbours);
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (auto j : neighbours) mean += slice[j];
    mean /= static_cast<double>(neighbours.size());
    Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
    for (auto j : neighbours) scatter += (slice[j] - mean) * (slice[j] - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(scatter);
    const Eigen::Vector2d normal = eigen.eigenvectors().col(0);
    input[i].second = Vector(normal.x(), normal.y());
  }
  return input;
}

}  // namespace

std::vector<CircleCandidate> segmentCircles(std::span<const Eigen::Vector2d> slice,
                                            const SegmentationOptions& options) {
  std::vector<CircleCandidate> result;
  std::vector<std::size_t> finitePoints;
  for (std::size_t i = 0; i < slice.size(); ++i)
    if (std::isfinite(slice[i].x()) && std::isfinite(slice[i].y())) finitePoints.push_back(i);
  if (finitePoints.size() < std::max<std::size_t>(options.minPoints, 6)) return result;
  std::vector<Eigen::Vector2d> points;
  points.reserve(finitePoints.size());
  for (auto i : finitePoints) points.push_back(slice[i]);

  Input input = withNormals(points, options.normalNeighbours);
  SphereNeighbours neighbours(input, options.neighbourRadius);
  CircleRegion region(input, options.distanceThreshold, options.angleThreshold,
                      std::max<std::size_t>(options.minPoints, 6), options.minRadius,
                      options.maxRadius);
  CircleSorting sorting(input, neighbours);
  sorting.sort();
  RegionGrowing growing(input, neighbours, region, sorting.seed_map());
  std::vector<std::vector<std::size_t>> regions;
  growing.detect(std::back_inserter(regions));

  std::vector<bool> taken(points.size(), false);
  for (const auto& indices : regions) {
    Points2 members;
    for (auto i : indices) members.push_back(points[i]);
    auto fit = fitCircle(members);
    if (!fit || fit->radius < options.minRadius || fit->radius > options.maxRadius) continue;
    // Widen: region growing leaves out some points of a noisy arc; take back every free point
    // within the threshold of the refitted circle that faces it, then refit once more.
    std::vector<std::size_t> widened;
    members.clear();
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (taken[i]) continue;
      const Eigen::Vector2d d = points[i] - fit->centre;
      if (std::abs(d.norm() - fit->radius) > options.distanceThreshold) continue;
      widened.push_back(i);
      members.push_back(points[i]);
    }
    if (widened.size() < options.minPoints) continue;
    fit = fitCircle(members);
    if (!fit || fit->radius < options.minRadius || fit->radius > options.maxRadius) continue;
    if (fit->arcAngle < options.minArcAngle) continue;
    if (detail::lineResidual(members) < options.lineLikeFactor * fit->rmsResidual) continue;
    // Two straight runs that fit better than the circle: a corner (a wall's end and side).
    if (detail::cornerResidual(members, fit->centre) < options.cornerFactor * fit->rmsResidual)
      continue;
    // Free-standing: few returns just outside the circle (a wall's face goes on from its end).
    std::size_t surrounding = 0;
    const double inner = fit->radius + 3 * options.distanceThreshold;
    const double outer = fit->radius + options.isolationMargin;
    for (const auto& p : points) {
      const double d = (p - fit->centre).norm();
      if (d > inner && d < outer) ++surrounding;
    }
    if (static_cast<double>(surrounding) >
        options.maxSurroundingFraction * static_cast<double>(widened.size()))
      continue;
    if (options.origin &&
        !detail::consistentWithView(*fit, members, *options.origin, options.minSilhouetteFraction))
      continue;
    CircleCandidate candidate;
    for (auto i : widened) {
      taken[i] = true;
      candidate.indices.push_back(finitePoints[i]);
    }
    candidate.fit = *fit;
    result.push_back(std::move(candidate));
  }
  return result;
}

}  // namespace ontoplan::geometry
