#pragma once
// Checks that tell a cylinder's outline in a sonar slice from the other shapes a circle can be
// fitted to: a straight run, a corner, a wall's end seen end-on, a circle wider than the view.
#include <Eigen/Core>
#include <span>

#include "ontoplan/geometry/circle.hpp"

namespace ontoplan::geometry::detail {

/// RMS distance of the points to their total-least-squares line.
double lineResidual(std::span<const Eigen::Vector2d> points);

/// RMS distance of the points to the best pair of lines that split them, in their order round
/// `centre`, into two runs of at least three points (a corner); infinity for fewer than six.
double cornerResidual(std::span<const Eigen::Vector2d> points, const Eigen::Vector2d& centre);

/// Whether the points could be the outline of this circle as a sensor at `origin` saw it: all on
/// the side it faces (a cylinder hides its back; a wall's end seen end-on wraps round it), and
/// spanning `fraction` of the bearings it covers (a circle wider than what was seen is not there).
bool consistentWithView(const CircleFit& fit, std::span<const Eigen::Vector2d> points,
                        const Eigen::Vector2d& origin, double fraction);

}  // namespace ontoplan::geometry::detail
