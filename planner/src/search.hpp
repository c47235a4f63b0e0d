#pragma once
// The search: enforced hill-climbing on helpful snaps for a first plan, greedy best-first
// search when it fails, then anytime weighted A* on makespan bounded by the best plan
// (internal to planner/).
#include <chrono>
#include <deque>
#include <unordered_map>

#include "ontoplan/planner/planner.hpp"
#include "schedule.hpp"
#include "snap_transition.hpp"
#include "temporal_rpg.hpp"

namespace ontoplan::planner::detail {

class Search {
 public:
  Search(const Task& task, const pddl::Domain& domain, const pddl::Problem& problem,
         const PlannerOptions& options);
  PlanResult run();

 private:
  enum class Outcome { Found, Exhausted, Stopped };

  void evaluate(std::int64_t i);
  /// A snap that may be applicable in a node: an end (id = index in open), a timed literal,
  /// or an action's start (or the instantaneous action).
  struct Candidate {
    StepKind kind;
    std::uint32_t id;
  };
  std::vector<Candidate> candidates(std::int64_t i, bool helpfulOnly) const;
  /// Makes node i the parent of the children made next (its schedule at hand).
  void prepareExpansion(std::int64_t i);
  /// Children of node `i`; only the helpful snaps of its relaxed plan when `helpfulOnly`.
  std::vector<Node> successors(std::int64_t i, bool helpfulOnly);
  bool makeChild(std::int64_t parent, StepKind kind, std::uint32_t id, Node& child);
  std::int64_t store(Node&& n);
  /// The schedule of node i (every step's time), rebuilt from the changes along its chain.
  void timesOf(std::int64_t i, std::vector<double>& out) const;
  bool stop();

  /// How the plateau search orders states of equal heuristic.
  enum class PlateauOrder { Newest, Estimate };
  /// From the initial state, improving the heuristic step by step; with a plan already found
  /// (the bound), only through states that can still beat it.
  Outcome hillClimb(PlateauOrder order);
  /// Searches helpful snaps from node `current`, lowest heuristic first, for a state with a
  /// lower heuristic than it (or a goal state): that node, -1 when there is none, or
  /// kStopped when a stop condition ended the search.
  std::int64_t plateauSearch(std::int64_t current, PlateauOrder order);
  static constexpr std::int64_t kStopped = -2;
  /// Applies as much of node i's relaxed plan as can be applied, in its order (a lookahead
  /// as in YAHSP); the last node reached, or -1 when nothing applied.
  std::int64_t lookahead(std::int64_t i);
  bool keepRelaxedPlans_ = false;
  /// Lazy greedy best-first search with preferred snaps; with `anytime`, after each plan it
  /// goes on, pruning states that cannot beat the best makespan, until the space is exhausted.
  Outcome lazyBestFirst(bool anytime);
  static constexpr double kEvaluatePending = -1;
  /// A goal node: extract, validate and report its plan; true when it is a better one.
  bool accept(std::int64_t goal);

  const Task& task_;
  const pddl::Domain& domain_;
  const pddl::Problem& problem_;
  const PlannerOptions& options_;
  SnapTransition transition_;
  Scheduler scheduler_;
  TemporalRpg rpg_;
  std::deque<Node> nodes_;
  std::vector<std::vector<std::uint32_t>> startsByAnchor_;
  std::vector<std::uint32_t> unanchored_;
  std::vector<double> factTimes_;
  std::int64_t expandedNode_ = -1;  // the node whose children are being made
  std::vector<double> expandedTimes_, evalTimes_;
  std::vector<std::uint32_t> factStamp_;
  std::uint32_t stamp_ = 0;
  std::chrono::steady_clock::time_point started_;
  std::size_t bytes_ = 0, residentBytes_ = 0, memoryChecks_ = 0;
  PlanResult result_;
  double bound_ = kInfinity;
  std::string stopReason_;
  PlanStatus stopStatus_ = PlanStatus::TimeLimit;
};

}  // namespace ontoplan::planner::detail
