#pragma once
// The planner's search as a pipeline of strategies (internal to planner/).
#include <chrono>

#include "hill_climbing.hpp"
#include "incumbent.hpp"
#include "ontoplan/planner/planner.hpp"
#include "search_space.hpp"

namespace ontoplan::planner::detail {

/// The search the planner runs, composed of its strategies as PlannerOptions asks: by
/// default enforced hill-climbing toward the goals for a first plan (on the heuristic alone
/// when that gives up), climbs again under the best makespan while they improve it, then
/// rounds while time remains of restarts of the climb that found a plan, the climb on the
/// heuristic alone and a slice of lazy best-first search twice as long as the last; with
/// PlannerOptions::hillClimbing false, lazy best-first search alone. An exact search follows
/// a search without a plan that merged states by their facts, so that "unsolvable" is a
/// proof. One search space and one incumbent serve every phase.
class SearchPipeline {
 public:
  /// `callStarted`: when the planning call began (its time limit counts grounding too).
  SearchPipeline(const Task& task, const pddl::Domain& domain, const pddl::Problem& problem,
                 const PlannerOptions& options, std::chrono::steady_clock::time_point callStarted)
      : task_(task),
        options_(options),
        space_(task, options, callStarted),
        incumbent_(task, domain, problem, options) {}
  PlanResult run();

 private:
  /// Runs hill climbing toward the goals and, when it gives up before any climb toward the
  /// goals found a plan, on the heuristic alone.
  Outcome climbBoth(HillClimbing::PlateauOrder order);
  /// The climb on the heuristic alone by these achievers.
  Outcome climbAlone(HillClimbing::PlateauOrder order, AchieverChoice achievers);
  /// The plateau at which a climb on the heuristic alone by these achievers gives up.
  static std::size_t plateauLimit(AchieverChoice achievers) {
    return achievers == AchieverChoice::Cheapest ? kCheapestPlateauLimit : 0;
  }
  /// The result: the incumbent's plan (status Solved; `reason`, if any, is what ended the
  /// search for a better one), or no plan with status `noPlan` and `reason`.
  PlanResult finish(PlanStatus noPlan, const std::string& reason);
  /// The result when a stop condition ended the search.
  PlanResult stopped() { return finish(space_.stopStatus(), space_.stopReason()); }
  /// Logs (at debug) that a phase ended.
  void phase(const char* what);

  const Task& task_;
  const PlannerOptions& options_;
  SearchSpace space_;
  Incumbent incumbent_;
  bool goalsFoundAPlan_ = false;  // the climb toward the goals suits this problem
  /// The climb on the heuristic alone found a plan where the climb toward the goals found none.
  bool aloneFoundAPlan_ = false;
  /// The achievers of the climb on the heuristic alone that found the first plan: the climbs
  /// that improve it and their restarts take them too.
  AchieverChoice aloneAchievers_ = AchieverChoice::Earliest;
  /// The number of the next restart toward the goals (it seeds which goal comes first).
  std::uint64_t restartSeed_ = 1;
  static constexpr std::uint64_t kRestartMisses = 30;
  /// Nodes of the first slice of lazy best-first search between rounds of restarts (each next
  /// slice twice as many): small, since on large problems the restarts are what improves.
  static constexpr std::size_t kFirstSlice = 5000;
  /// Evaluations at which the climb on the heuristic alone by the cheapest achievers gives up
  /// a plateau (elevators-2011 5, 6, 8: none of theirs took 2,000).
  static constexpr std::size_t kCheapestPlateauLimit = 4000;
};

}  // namespace ontoplan::planner::detail
