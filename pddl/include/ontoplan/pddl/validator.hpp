#pragma once
// Checking a temporal plan against its domain and problem, with the semantics VAL uses.
#include <optional>
#include <string>
#include <vector>

#include "ontoplan/pddl/ast.hpp"
#include "ontoplan/pddl/plan.hpp"

namespace ontoplan::pddl {

struct ValidationOptions {
  /// Happenings closer than this (but not simultaneous) must not interfere, as in VAL's -t.
  /// POPF-family planners separate dependent happenings by 0.001. Durations may also differ
  /// from their constraints by this much (planners print them rounded).
  double tolerance = 0.001;
};

struct ValidationResult {
  bool valid = false;
  /// Why the plan fails: the time, the step (plan line), the condition and its value.
  std::string error;
  double makespan = 0;
  std::optional<double> metric;  // the metric's value in the final state, when valid
  std::size_t happenings = 0;
};

/// Runs the plan: happenings in time order (the starts and ends of durative actions, the
/// instantaneous actions, the timed initial literals); at each, the at-start, at-end and
/// instantaneous conditions against the state before it, then all its effects together
/// (numeric updates read the state before); over-all conditions of every action in progress
/// after each happening inside its interval; duration constraints against the state at the
/// start; no interference between the events of one happening, nor between happenings closer
/// than the tolerance; the goal in the final state; the metric with total-time = makespan.
ValidationResult validate(const Domain& domain, const Problem& problem, const Plan& plan,
                          const ValidationOptions& options = {});

}  // namespace ontoplan::pddl
