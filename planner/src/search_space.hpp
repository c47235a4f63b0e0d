#pragma once
// The search space that every strategy of the planner works on: nodes, their evaluation by the
// temporal relaxed planning graph, their children and schedules, and the stop conditions
// (internal to planner/).
#include <chrono>
#include <cstdint>
#include <deque>
#include <unordered_map>

#include "goal_order.hpp"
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

/// A restart's draw: its seed and a number (a depth, an insertion count) mixed into 64 bits
/// (splitmix64's finalizer), the same for the same pair on every run.
inline std::uint64_t restartDraw(std::uint64_t seed, std::uint64_t n) {
  std::uint64_t x = seed * 0x9e3779b97f4a7c15ull + n;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

/// The nodes of the forward search over snap actions, stored parent-linked from the root (node
/// 0, the initial state), with what making, evaluating and storing them costs (the counters
/// and the memory estimate the stop conditions read). The strategies share one.
class SearchSpace {
 public:
  /// `callStarted`: when the planning call began (its time limit counts grounding too).
  SearchSpace(const Task& task, const PlannerOptions& options,
              std::chrono::steady_clock::time_point callStarted);

  const Task& task() const { return task_; }
  const SnapTransition& transition() const { return transition_; }
  std::deque<Node>& nodes() { return nodes_; }
  const std::deque<Node>& nodes() const { return nodes_; }
  PlannerStats& stats() { return stats_; }
  /// When the search began (the first plan's time counts from here).
  std::chrono::steady_clock::time_point started() const { return started_; }

  /// Stores the root and evaluates it.
  void begin();
  /// Sets node i's heuristic, estimate and helpful snaps (and relaxed plans, when kept).
  void evaluate(std::int64_t i);
  /// How evaluations extract relaxed plans: kept in the nodes (for lookaheads); the part that
  /// reaches the first goal first (toward the goals); and the restart whose seed varies which
  /// goal is first (0: none).
  struct EvaluationMode {
    bool keepRelaxedPlans = false, towardGoals = false;
    std::uint64_t restartSeed = 0;
    /// Which snap the relaxed plan takes as each fact's achiever (TemporalRpg).
    AchieverChoice achievers = AchieverChoice::Earliest;
  };
  void setEvaluationMode(const EvaluationMode& mode) { mode_ = mode; }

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
  /// Whether children end compression-safe actions at once (when the options allow it).
  void setCompression(bool on) { compress_ = on && options_.compressSafeActions; }
  bool compression() const { return compress_; }
  /// From now on, end at once only the actions whose ending so loses no plan, instead of
  /// those POPF's analysis allows (compression.hpp); the search starts again from the root,
  /// evaluated again. False, changing nothing, where the two sets are the same.
  bool tightenCompression();
  /// Stores a child made for the node being expanded (and the start it ends, if any).
  std::int64_t store(Node&& n);
  /// Counts a child made outside successors() (a lookahead's, a lazy search's).
  void countGenerated() { ++stats_.generated; }
  void countExpanded() { ++stats_.expanded; }
  /// Counts memory the search holds outside the nodes (a lazy search's open lists).
  void addBytes(std::size_t bytes) { bytes_ += bytes; }
  /// Drops every node but the root (evaluated already), for a new search from the start.
  void keepOnlyTheRoot();
  /// Makes the nodes a copy of `path` up to `depth` (a prefix of the best plan's path); the
  /// last node's index.
  std::int64_t restorePath(const std::vector<Node>& path, std::uint32_t depth);
  /// The schedule of node i (every step's time), rebuilt from the changes along its chain.
  void timesOf(std::int64_t i, std::vector<double>& out) const;
  /// Whether a stop condition holds now; when one does, stopStatus() and stopReason() say
  /// which.
  bool stop();
  PlanStatus stopStatus() const { return stopStatus_; }
  const std::string& stopReason() const { return stopReason_; }
  std::optional<PlanStatus> stoppedBy() const { return stoppedBy_; }

  /// How far state s is from the goals: the goal facts it lacks or that an open end will
  /// undo (goalsUndoneByOpenEnds), and for each numeric goal that does not hold the part of
  /// its gap in the initial state still open (at most 1).
  double goalDistance(const State& s) const;
  /// Whether a snap of the action open at index `self` of s (or of none: s.open.size())
  /// that adds goal fact f now would see it undone: another action open in s deletes f at
  /// its end and does not add it again.
  bool goalUndoneByAnotherEnd(const State& s, FactId f, std::size_t self) const;
  /// Whether stored node `a` (no action open) reaches every plan that `kid` (same facts, no
  /// action open) reaches: no step of a's frontier is later than kid's. With nothing open,
  /// the past bounds later steps only from below, so a's earlier frontier allows every
  /// schedule kid's does, timed literals included.
  bool frontierDominates(std::int64_t a, const Node& kid);

 private:
  /// What the search counts a stored node as holding (the memory limit's estimate).
  static std::size_t nodeBytes(const Node& n);
  /// How far numeric condition c is from holding with these values (0 when it holds).
  static double goalGap(const NumCondition& c, const std::vector<double>& values);
  /// When the last steps touching each fact, fluent and action happened: every lower bound
  /// the past puts on a later step comes from these (the last change of a fact, the latest
  /// read of it since, the last end of an action, likewise for fluents).
  struct Frontier {
    std::vector<double> factChange, factRead, fluentWrite, fluentRead, actionEnd;
  };
  /// The frontier after `last` (the step of a child being made, with the whole schedule
  /// `times`) and the steps of node `parent` and its ancestors.
  Frontier frontierOf(std::int64_t parent, const Step& last, const std::vector<double>& times,
                      const Node* via = nullptr) const;
  /// Stores n, whose parent's schedule is parentTimes.
  std::int64_t storeOne(Node&& n, const std::vector<double>& parentTimes);
  /// Per action: its end is applied at once after its start (compressionSafeActions: as
  /// POPF's analysis has it, until tightenCompression; then losesNoPlan_).
  std::vector<char> compressible_, losesNoPlan_;
  bool compress_ = false;
  GoalOrderDeadEnds goalOrder_;

  const Task& task_;
  const PlannerOptions& options_;
  SnapTransition transition_;
  Scheduler scheduler_;
  TemporalRpg rpg_;
  std::deque<Node> nodes_;
  EvaluationMode mode_;
  std::vector<double> initialGoalGaps_;  // goalGap of each numeric goal in the initial state
  std::vector<char> isGoal_;             // per fact: a positive goal
  // Scratch of goalDistance: the goals an open end undoes (goalsUndoneByOpenEnds).
  mutable std::vector<char> undoneMark_;
  mutable std::vector<FactId> undone_;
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
  PlannerStats stats_;
  std::optional<PlanStatus> stoppedBy_;
  std::string stopReason_;
  PlanStatus stopStatus_ = PlanStatus::TimeLimit;
};

}  // namespace ontoplan::planner::detail
