#pragma once
// Temporal plans in the text format POPF, OPTIC and VAL use: `time: (action args) [duration]`.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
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
/// blank lines are skipped. Throws base::InputError listing every malformed line.
Plan parsePlan(std::string_view text, std::string_view file = "<plan>");
Plan parsePlanFile(const std::string& path);

/// The plans in a planner's log (POPF, OPTIC and `ontoplan plan` print one per improvement):
/// runs of step lines, comments and blank lines allowed between them, each ended by a line that
/// announces the next plan ("; plan: ...", "; Plan found ...") or by other text; their line
/// ranges [begin, end).
std::vector<std::pair<std::size_t, std::size_t>> planBlocksInLog(std::string_view log);
/// Plan `n` of the log (1 the first; 0 the last). Line numbers stay those of the log. Throws
/// base::InputError when the log holds no plan, or fewer than n.
Plan parsePlanInLog(std::string_view log, std::string_view file, std::size_t n);
/// The last plan in a planner's log.
Plan parseLastPlanInLog(std::string_view log, std::string_view file = "<log>");

/// Writes a plan, steps in the given order, times and durations with at least three decimals
/// and as many more as they need to read back exactly.
std::string writePlan(const Plan& plan);
std::string formatTime(double t);

}  // namespace ontoplan::pddl
