#pragma once
// Plan post-processing: steps a valid plan does not need (a light nothing is observed under, a
// move there and back) are removed while the plan stays valid and its metric no worse.
#include "ontoplan/pddl/ast.hpp"
#include "ontoplan/pddl/plan.hpp"
#include "ontoplan/pddl/validator.hpp"

namespace ontoplan::planner::detail {

/// Removes, latest first, each step without which the plan still validates with a metric at
/// least as good (the others keep their times). Returns the number of steps removed. Plans
/// longer than `maxSteps` are left as they are (each removal is one validation of the plan).
std::size_t removeRedundantSteps(const pddl::Domain& domain, const pddl::Problem& problem,
                                 pddl::Plan& plan, const pddl::ValidationOptions& options,
                                 std::size_t maxSteps = 300);

}  // namespace ontoplan::planner::detail
