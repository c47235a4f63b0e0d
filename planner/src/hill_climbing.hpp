#pragma once
// Enforced hill-climbing on helpful snaps (internal to planner/).
#include <cstdint>
#include <vector>

#include "incumbent.hpp"
#include "search_space.hpp"
#include "search_strategy.hpp"

namespace ontoplan::planner::detail {

/// Enforced hill-climbing: from a node, improving the heuristic step by step through helpful
/// snaps (YAHSP's lookaheads along the relaxed plan first, a best-first search out of each
/// plateau), to a goal state offered to the incumbent; with a plan already found, only
/// through states that can still beat it.
class HillClimbing final : public SearchStrategy {
 public:
  /// How the plateau search orders states of equal heuristic.
  enum class PlateauOrder { Newest, Estimate };
  struct Settings {
    PlateauOrder order = PlateauOrder::Newest;
    /// First try the goal lookahead (the relaxed plan's way to the goal it reaches first,
    /// kept when it comes nearer the goals even if the heuristic rises), count coming nearer
    /// the goals at an equal heuristic as progress, and give up at a plateau that takes more
    /// than kGoalPlateauLimit evaluations.
    bool towardGoals = false;
    /// The node to climb from (0: the root).
    std::int64_t from = 0;
    /// > 0: a restart, whose evaluations now and then take another goal first (toward the
    /// goals) or whose plateau searches order states of equal heuristic by it (otherwise).
    std::uint64_t restartSeed = 0;
    /// Which achievers the evaluations take (SearchSpace::EvaluationMode).
    AchieverChoice achievers = AchieverChoice::Earliest;
    /// On the heuristic alone, give up at a plateau that takes more than this many
    /// evaluations (0: never).
    std::size_t plateauLimit = 0;
  };
  HillClimbing(SearchSpace& space, Incumbent& incumbent, Settings settings)
      : space_(space), incumbent_(incumbent), settings_(settings) {}
  /// Found when it reached a goal with a better plan; Exhausted when no plateau search finds
  /// a way on (or, toward the goals, one gives up); Stopped.
  Outcome step() override;

  static constexpr std::size_t kGoalPlateauLimit = 1000;

 private:
  /// Searches helpful snaps from node `current`, lowest heuristic first, for a state with a
  /// lower heuristic than it (or, toward the goals, as low and nearer the goals; or a goal
  /// state): that node, -1 when there is none, kStopped when a stop condition ended the
  /// search, or kGaveUp after kGoalPlateauLimit evaluations toward the goals (plateauLimit
  /// otherwise).
  std::int64_t plateauSearch(std::int64_t current);
  static constexpr std::int64_t kStopped = -2, kGaveUp = -3;
  /// Applies as much of `plan` (node i's relaxed plan, or its part that reaches the first
  /// goal) as can be applied, in its order (a lookahead as in YAHSP); the last node reached,
  /// or -1 when nothing applied.
  std::int64_t lookahead(std::int64_t i, const std::vector<HelpfulSnap>& plan);

  SearchSpace& space_;
  Incumbent& incumbent_;
  Settings settings_;
};

}  // namespace ontoplan::planner::detail
