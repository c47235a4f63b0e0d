#include "ontoplan/planner/planner.hpp"

#include <chrono>

#include "ontoplan/planner/grounder.hpp"
#include "search_pipeline.hpp"

namespace ontoplan::planner {

const char* toString(PlanStatus s) {
  switch (s) {
    case PlanStatus::Solved:
      return "solved";
    case PlanStatus::Unsolvable:
      return "unsolvable";
    case PlanStatus::TimeLimit:
      return "time limit";
    case PlanStatus::NodeBudget:
      return "node budget";
    case PlanStatus::MemoryLimit:
      return "memory limit";
    case PlanStatus::Cancelled:
      return "cancelled";
  }
  return "?";
}

PlanResult plan(const pddl::Domain& domain, const pddl::Problem& problem,
                const PlannerOptions& options) {
  auto t0 = std::chrono::steady_clock::now();
  GroundingResult g = ground(domain, problem, options.stop);
  double grounding = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  PlanResult r;
  if (g.stopped) {
    r.status = *g.stopped;
    r.stoppedBy = g.stopped;
    r.reason = g.stopReason;
  } else if (!g.unsolvableReason.empty()) {
    r.status = PlanStatus::Unsolvable;
    r.reason = g.unsolvableReason;
  } else {
    r = detail::SearchPipeline(g.task, domain, problem, options, t0).run();
  }
  if (g.actionsWithUndefinedFluents > 0) {
    r.warnings.push_back(
        base::warning(std::to_string(g.actionsWithUndefinedFluents) +
                      " ground action(s) left out because they read fluents with no value, e.g. " +
                      g.undefinedExample));
    if (r.status == PlanStatus::Unsolvable) r.reason += " (" + r.warnings.back().message + ")";
  }
  r.stats.facts = g.task.facts.size();
  r.stats.fluents = g.task.fluents.size();
  r.stats.groundActions = g.task.actions.size();
  r.stats.groundingSeconds = grounding;
  if (r.stats.firstPlanSeconds >= 0) r.stats.firstPlanSeconds += grounding;
  r.stats.totalSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace ontoplan::planner
