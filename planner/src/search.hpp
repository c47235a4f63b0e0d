#pragma once
// The search: enforced hill-climbing on helpful snaps for a first plan, greedy best-first
// search when it fails, then anytime weighted A* on makespan bounded by the best plan
// (internal to planner/).
#include <chrono>
#include <deque>
#include <unordered_map>

#include "ontoplan/base/log.hpp"
#include "ontoplan/planner/planner.hpp"
#include "schedule.hpp"
#include "snap_transition.hpp"
#include "stop_check.hpp"
#include "temporal_rpg.hpp"

namespace ontoplan::planner::detail {

/// The planner's log channel ("planner"): debug shows the search's phases and moves, trace
/// every plateau, child and scheduled step.
inline const base::LogChannel& plannerLog() {
  static const base::LogChannel& channel = base::logChannel("planner");
  return channel;
}

class Search {
 public:
  /// `callStarted`: when the planning call began (its time limit counts grounding too).
  Search(const Task& task, const pddl::Domain& domain, const pddl::Problem& problem,
         const PlannerOptions& options, std::chrono::steady_clock::time_point callStarted);
  PlanResult run();

 private:
  enum class Outcome { Found, Exhausted, Stopped, Paused };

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
  /// What the search counts a stored node as holding (the memory limit's estimate).
  static std::size_t nodeBytes(const Node& n);
  /// Drops every node but the root (evaluated already), for a new search from the start.
  void keepOnlyTheRoot();
  /// The schedule of node i (every step's time), rebuilt from the changes along its chain.
  void timesOf(std::int64_t i, std::vector<double>& out) const;
  bool stop();

  /// How the plateau search orders states of equal heuristic.
  enum class PlateauOrder { Newest, Estimate };
  /// From the initial state, improving the heuristic step by step; with a plan already found
  /// (the bound), only through states that can still beat it. `towardGoals`: first try the
  /// goal lookahead (the relaxed plan's way to the goal it reaches first, kept when it comes
  /// nearer the goals even if the heuristic rises), count coming nearer the goals at an equal
  /// heuristic as progress, and give up at a plateau that takes more than kGoalPlateauLimit
  /// evaluations.
  Outcome hillClimb(PlateauOrder order, bool towardGoals, std::int64_t from = 0);
  static constexpr std::size_t kGoalPlateauLimit = 1000;
  /// Searches helpful snaps from node `current`, lowest heuristic first, for a state with a
  /// lower heuristic than it (or, `towardGoals`, as low and nearer the goals; or a goal
  /// state): that node, -1 when there is none, kStopped when a stop condition ended the
  /// search, or (`towardGoals`) kGaveUp after kGoalPlateauLimit evaluations.
  std::int64_t plateauSearch(std::int64_t current, PlateauOrder order, bool towardGoals);
  static constexpr std::int64_t kStopped = -2, kGaveUp = -3;
  /// Applies as much of `plan` (node i's relaxed plan, or its part that reaches the first
  /// goal) as can be applied, in its order (a lookahead as in YAHSP); the last node reached,
  /// or -1 when nothing applied.
  std::int64_t lookahead(std::int64_t i, const std::vector<HelpfulSnap>& plan);
  /// How far state s is from the goals: the goal facts it lacks, and for each numeric goal
  /// that does not hold the part of its gap in the initial state still open (at most 1).
  double goalDistance(const State& s) const;
  /// How far numeric condition c is from holding with these values (0 when it holds).
  static double goalGap(const NumCondition& c, const std::vector<double>& values);
  std::vector<double> initialGoalGaps_;  // goalGap of each numeric goal in the initial state
  bool keepRelaxedPlans_ = false;
  bool towardGoals_ = false;       // evaluations extract the first goal's part first
  std::uint64_t restartSeed_ = 0;  // > 0: a restart, which varies the first goal
  static constexpr std::uint64_t kRestartMisses = 30;
  /// Nodes of the first slice of lazy best-first search between rounds of restarts (each next
  /// slice twice as many): small, since on large problems the restarts are what improves.
  static constexpr std::size_t kFirstSlice = 5000;
  /// The nodes from the root to the goal node of the best plan (their relaxed plans dropped):
  /// a restart keeps a prefix of them and climbs again from its end.
  std::vector<Node> incumbent_;
  /// Makes nodes_ the first `depth` steps of the best plan; its last node's index.
  std::int64_t restoreIncumbentPrefix(std::uint32_t depth);
  /// Lazy greedy best-first search with preferred snaps; with `anytime`, after each plan it
  /// goes on, pruning states that cannot beat the best makespan, until the space is exhausted.
  /// States with the same facts are merged, unless `exact` where their futures may differ.
  /// With a `slice`, it pauses (Outcome::Paused) once it has generated that many nodes.
  Outcome lazyBestFirst(bool anytime, bool exact = false, std::size_t slice = 0);
  /// A search merged states whose futures may differ: its exhaustion is no proof.
  bool mergedTimedStates_ = false;
  /// When the last steps touching each fact, fluent and action happened: every lower bound
  /// the past puts on a later step comes from these (the last change of a fact, the latest
  /// read of it since, the last end of an action, likewise for fluents).
  struct Frontier {
    std::vector<double> factChange, factRead, fluentWrite, fluentRead, actionEnd;
  };
  /// The frontier after `last` (the step of a child being made, with the whole schedule
  /// `times`) and the steps of node `parent` and its ancestors.
  Frontier frontierOf(std::int64_t parent, const Step& last,
                      const std::vector<double>& times) const;
  /// Whether stored node `a` (no action open) reaches every plan that `kid` (same facts, no
  /// action open) reaches: no step of a's frontier is later than kid's. With nothing open,
  /// the past bounds later steps only from below, so a's earlier frontier allows every
  /// schedule kid's does, timed literals included.
  bool frontierDominates(std::int64_t a, const Node& kid);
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
  std::size_t bytes_ = 0;  // what the stored nodes hold, by nodeBytes
  StopCheck stopCheck_;
  PlanResult result_;
  double bound_ = kInfinity;
  std::string stopReason_;
  PlanStatus stopStatus_ = PlanStatus::TimeLimit;
};

}  // namespace ontoplan::planner::detail
