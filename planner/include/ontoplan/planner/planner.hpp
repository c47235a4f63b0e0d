#pragma once
// The integrated temporal planner: forward search over snap actions with a partial-order
// schedule (POPF family), a temporal relaxed planning graph heuristic, anytime improvement.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/pddl/ast.hpp"
#include "ontoplan/pddl/plan.hpp"

namespace ontoplan::planner {

enum class PlanStatus {
  Solved,      // a plan was found (maybe not proved optimal)
  Unsolvable,  // proved: no plan exists
  TimeLimit,   // stopped with no plan
  NodeBudget,
  MemoryLimit,
  Cancelled,
};
const char* toString(PlanStatus s);

/// Why a planning call was told to stop: the status it ends with and a sentence for the user.
struct StopReason {
  PlanStatus status = PlanStatus::Cancelled;
  std::string message;
};

/// A condition to stop on, asked every millisecond or so during grounding and search, possibly
/// about state another thread or a signal handler sets: why to stop now, or nothing. Conditions
/// compose (StopConditions::orWhen) as OMPL's PlannerTerminationCondition does.
using StopCondition = std::function<std::optional<StopReason>()>;

/// Stops, as Cancelled with `message`, once `flag` is set (it must outlive the planning call).
StopCondition whenSet(const std::atomic<bool>& flag,
                      std::string message = "cancelled by the caller");

/// Stops, as Cancelled, once `revision()` differs from what it returned when the condition was
/// made: the knowledge the plan is made from has changed under it (`what` names it).
StopCondition whenChanged(std::function<std::uint64_t()> revision, std::string what);

/// When grounding and search stop; any of them may end it. Zero means no limit.
struct StopConditions {
  double timeLimitSeconds = 10;
  std::size_t nodeBudget = 0;
  std::size_t memoryLimitMB = 2048;  // resident memory of the process (Linux), else estimated
  /// Further conditions (cancellation, changed knowledge); the first that holds stops.
  std::vector<StopCondition> conditions;
  /// Adds a condition: `stop.orWhen(whenSet(cancel)).orWhen(whenChanged(...))`.
  StopConditions& orWhen(StopCondition c) {
    conditions.push_back(std::move(c));
    return *this;
  }
};

struct PlannerOptions {
  StopConditions stop;
  /// Return the first plan instead of improving it until a stop condition.
  bool firstPlanOnly = false;
  /// Begin with hill climbing (the default pipeline: climbs, restarts and slices of lazy
  /// best-first search); false: lazy best-first search alone, systematic from the start.
  bool hillClimbing = true;
  /// Apply the end of each compression-safe action right after its start, the schedule
  /// still placing it a duration later (planner/src/compression.hpp): no other action can
  /// use the time between them, so the search need not choose when they end. Exhausting the
  /// space then proves that no better plan has these ends at once.
  bool compressSafeActions = true;
  /// Count in the heuristic the goals that hold but that its relaxed plan takes away (a
  /// driver at his goal boards the truck it drives off): each is given again by the first
  /// snap the relaxed graph saw adding it anew, with what that snap needs. Off by default
  /// until it is measured on the whole IPC suites (README, the planner's heuristic).
  bool repairDeletedGoals = false;
  /// Separation between dependent happenings (VAL's tolerance; POPF uses 0.001).
  double separation = 0.001;
  /// Called with each better plan as soon as it is found (validated already), its makespan
  /// and its metric value.
  std::function<void(const pddl::Plan&, double makespan, double metric)> onPlan;
};

struct PlannerStats {
  std::size_t facts = 0, fluents = 0, groundActions = 0;
  std::size_t expanded = 0, generated = 0, evaluated = 0, plansFound = 0;
  /// States found dead ends by the order in which goals nothing deletes must be reached,
  /// before the relaxed planning graph was built for them.
  std::size_t goalOrderDeadEnds = 0;
  /// Plans the search produced that failed validation (a planner bug when not zero).
  std::size_t invalidPlans = 0;
  /// Steps removed from the plans found because the plans were valid, and no worse, without.
  std::size_t redundantSteps = 0;
  double groundingSeconds = 0, firstPlanSeconds = -1, totalSeconds = 0;
  double initialHeuristic = 0;
  std::size_t peakMemoryMB = 0;
};

struct PlanResult {
  PlanStatus status = PlanStatus::TimeLimit;
  /// Why there is no plan; with a plan, what stopped the search for a better one (empty when
  /// the search space was exhausted or only the first plan was asked for).
  std::string reason;
  /// The stop condition that ended the search (with or without a plan), if one did.
  std::optional<PlanStatus> stoppedBy;
  std::optional<pddl::Plan> plan;
  double makespan = 0;
  double metric = 0;
  /// The search space was exhausted after the last plan: no better makespan exists (with the
  /// planner's partial-order schedule, and with compression-safe actions ended at once where
  /// PlannerOptions::compressSafeActions).
  bool exhausted = false;
  /// The first plan that failed validation, with why (stats.invalidPlans counts them all):
  /// a planner bug to report; empty when there was none.
  std::string invalidPlan;
  /// What the user should know about the input (actions left out, and why).
  std::vector<base::Diagnostic> warnings;
  PlannerStats stats;
};

/// Plans for a checked domain and problem. Every plan it returns or reports has passed
/// pddl::validate; one that does not is a planner bug: it is discarded, counted
/// (stats.invalidPlans) and the first is kept in PlanResult::invalidPlan.
/// Throws base::InputError for a feature the planner does not support, naming it.
PlanResult plan(const pddl::Domain& domain, const pddl::Problem& problem,
                const PlannerOptions& options = {});

}  // namespace ontoplan::planner
