#pragma once
// Grounding: from a checked PDDL domain and problem to the numbered task the planner searches.
#include <optional>

#include "ontoplan/pddl/ast.hpp"
#include "ontoplan/planner/planner.hpp"
#include "ontoplan/planner/task.hpp"

namespace ontoplan::planner {

/// Why a task cannot be solved, found while grounding (a goal no action can reach).
struct GroundingResult {
  Task task;
  /// Non-empty when grounding already proved the problem unsolvable.
  std::string unsolvableReason;
  /// Ground actions left out because they read a fluent that has no value (they could never
  /// be applied: PDDL leaves such a fluent undefined), and one of them as an example.
  std::size_t actionsWithUndefinedFluents = 0;
  std::string undefinedExample;
  /// Grounding was stopped by a stop condition (time, memory, cancellation): which and why;
  /// the task is then incomplete and must not be searched.
  std::optional<PlanStatus> stopped;
  std::string stopReason;
};

/// Instantiates the actions reachable from the initial state (relaxed: deletes and numbers
/// ignored), folds static predicates and fluents into constants, expands quantifiers and
/// splits disjunctive conditions into one ground action per disjunct. A feature the planner
/// does not support (conditional effects, a duration that feeds a numeric effect, a
/// disjunctive goal) is rejected by name with its position: throws base::InputError.
/// `stop` bounds it (its time limit counted from the call, its memory limit, cancellation):
/// a big problem under a small limit stops with GroundingResult::stopped set.
GroundingResult ground(const pddl::Domain& domain, const pddl::Problem& problem,
                       const StopConditions& stop);
/// The same with no time limit (the memory limit's default holds).
GroundingResult ground(const pddl::Domain& domain, const pddl::Problem& problem);

}  // namespace ontoplan::planner
