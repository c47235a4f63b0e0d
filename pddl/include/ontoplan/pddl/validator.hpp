#pragma once
// Checking a temporal plan against its domain and problem: PDDL2.1's semantics, as VAL reads
// them.
#include <optional>
#include <string>
#include <vector>

#include "ontoplan/pddl/ast.hpp"
#include "ontoplan/pddl/plan.hpp"

namespace ontoplan::pddl {

struct ValidationOptions {
  /// VAL's -t: events less than a tenth of it apart are one happening (and must not
  /// interfere); durations may miss their constraints by less than it (planners print them
  /// rounded). POPF-family planners separate dependent happenings by 0.001; VAL's default of
  /// 0.01 would merge them, so ours is 0.001.
  double tolerance = 0.001;
};

/// What kind of check a plan failed (the executor replans differently for each).
enum class ValidationFailure {
  None,          // the plan is valid
  Plan,          // a step does not fit the domain: unknown action, arity, object, type, duration
  Duration,      // a duration misses its constraint
  Condition,     // a condition of a snap or an action does not hold when it happens
  Invariant,     // an over-all condition breaks while its action runs
  Interference,  // two events of one happening interfere (mutex)
  Evaluation,    // an expression cannot be evaluated (an undefined fluent, a division by zero)
  Goal,          // the plan runs, but the goal does not hold at its end
  Metric,        // the metric cannot be evaluated in the final state
};

struct ValidationResult {
  bool valid = false;
  /// Why the plan fails: the time, the step (plan line), the condition and its value.
  std::string error;
  ValidationFailure failure = ValidationFailure::None;
  double makespan = 0;
  std::optional<double> metric;  // the metric's value in the final state, when valid
  std::size_t happenings = 0;
};

/// Runs the plan with PDDL2.1's semantics (Fox and Long 2003) as VAL implements them. A durative
/// action is a start snap (its at-start conditions and effects), an end snap (its at-end ones)
/// and an invariant (its over-all conditions) that must hold on the open interval between them.
/// Happenings in time order (the snaps, instantaneous actions and timed initial literals; events
/// within tolerance/10 of a happening's first event belong to it): at each, the conditions of
/// its snaps against the state before it, no interference between two of its snaps (one
/// changes what the other reads or changes the other way; increases and decreases of one fluent
/// commute), then all its effects together (numeric updates read the state before); after it,
/// the invariants of the actions open across it; duration constraints against the state at the
/// start; the goal in the final state; the metric with total-time = makespan (the last start,
/// end or instantaneous action; timed literals do not count).
/// Numeric >=, <= and = hold within 0.0001 (VAL's evaluateAtPointError); unlike VAL, > and <
/// are strict.
ValidationResult validate(const Domain& domain, const Problem& problem, const Plan& plan,
                          const ValidationOptions& options = {});

}  // namespace ontoplan::pddl
