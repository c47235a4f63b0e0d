#pragma once
// Segmentation of a horizontal sonar slice (2D points: arcs of pillars, runs of walls, noise)
// into circle candidates, each refitted with fitCircle.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "ontoplan/geometry/circle.hpp"

namespace ontoplan::geometry {

struct SegmentationOptions {
  /// Points closer than this are neighbours while a region grows (about 3x the point spacing).
  double neighbourRadius = 0.3;
  /// Largest distance of a point from its region's circle.
  double distanceThreshold = 0.08;
  /// Largest angle (degrees) between a point's normal and the circle's radius through it.
  double angleThreshold = 30;
  /// Neighbours used to estimate each point's normal.
  std::size_t normalNeighbours = 7;
  /// Candidates with fewer points are too small to be structure.
  std::size_t minPoints = 10;
  double minRadius = 0.1;
  double maxRadius = 10;
  /// Arcs shorter than this (radians) cannot be told from a straight run.
  double minArcAngle = 0.35;
  /// A candidate is line-like when a straight line fits its points with an RMS residual less
  /// than this factor times the circle's.
  double lineLikeFactor = 1.5;
  /// A candidate is a corner when two straight runs fit it with an RMS residual less than this
  /// factor times the circle's.
  double cornerFactor = 0.9;
  /// A pillar stands free: slice returns between 3 distance thresholds and this far (m) outside
  /// its circle are the rest of a larger structure (a wall's face running on from its end).
  double isolationMargin = 0.6;
  /// At most this many such returns, as a fraction of the candidate's own points.
  double maxSurroundingFraction = 0.15;
  /// Where the sensor was. Given, a candidate must look as wide from there as its circle would:
  /// the bearings of its points must span this fraction of the circle's tangent cone (a wall's
  /// end seen end-on fits a circle wider than the end).
  std::optional<Eigen::Vector2d> origin;
  double minSilhouetteFraction = 0.85;
};

/// A circle candidate: the indices of its points in the slice and the fit to them.
struct CircleCandidate {
  std::vector<std::size_t> indices;
  CircleFit fit;
};

/// Region growing (CGAL Shape_detection, least-squares circle regions) separates the points;
/// each region is refitted (hyper + geometric), widened to the slice points within the distance
/// threshold of the refitted circle, and kept unless it is line-like, too small, out of the
/// radius range, not facing its centre or not free-standing. Deterministic for a given input
/// order.
std::vector<CircleCandidate> segmentCircles(std::span<const Eigen::Vector2d> slice,
                                            const SegmentationOptions& options = {});

}  // namespace ontoplan::geometry
