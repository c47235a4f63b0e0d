#pragma once
// Temporal plans in the text format POPF, OPTIC and VAL use: `time: (action args) [duration]`.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ontoplan::pddl {

/// One step: when it starts, the action and its arguments (lower-cased), and its duration
/// (absent for an instantaneous action).
struct PlanStep {
  double time = 0;
  std::string action;
  std::vector<std::string> args;
  std::optional<double> duration;
  unsigned line = 0;  // in the plan file
};

struct Plan {
  std::vector<PlanStep> steps;
};

/// Reads a plan. Lines: `0.000: (do_hover_fast auv1 wp1 wp2) [7.170]`; `;` starts a comment;
/// blank lines are skipped. Throws kb::InputError listing every malformed line.
Plan parsePlan(std::string_view text, std::string_view file = "<plan>");
Plan parsePlanFile(const std::string& path);

/// The last plan in a planner's log (POPF and OPTIC print search progress and one plan per
/// improvement): the last run of step lines, comments and blank lines allowed between them.
/// Line numbers stay those of the log. Throws kb::InputError when the log holds no step.
Plan parseLastPlanInLog(std::string_view log, std::string_view file = "<log>");

/// Writes a plan, steps in the given order, times and durations with at least three decimals
/// and as many more as they need to read back exactly.
std::string writePlan(const Plan& plan);
std::string formatTime(double t);

}  // namespace ontoplan::pddl
