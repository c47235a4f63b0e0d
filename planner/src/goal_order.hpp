#pragma once
// Dead ends the relaxed planning graph cannot see, found from the order in which goals that
// nothing deletes can be reached (internal to planner/).
#include <cstdint>
#include <vector>

#include "fact_mutexes.hpp"
#include "search_node.hpp"

namespace ontoplan::planner::detail {

/// Orderings forced on the goals that no action deletes (a painted tile stays painted), and
/// the states where they contradict each other. If every way an unreached goal g can first
/// become true needs a condition that is never true together with goal g' (FactMutexes), g
/// must come before g' (once g' holds it holds for ever); a way whose condition rules out a
/// g' that must come before g is then no way at all. A goal left with no way, or two goals
/// that must each come before the other, make the state a dead end. In floor-tile, a tile
/// painted under an unpainted one is such a state: the tile above can then only be painted
/// from the one above it, which must itself be painted later from below, and so on to the top
/// row, which nothing paints from above; the relaxation paints each tile from the other.
/// The way an action makes g true is checked on the conditions of the snap that adds g; where
/// the search ends a compression-safe action right after its start, on all its conditions.
class GoalOrderDeadEnds {
 public:
  GoalOrderDeadEnds() = default;
  /// `compressible`: per action, whether it is compression-safe (compressionSafeActions).
  GoalOrderDeadEnds(const Task& task, const std::vector<char>& compressible);

  /// Whether any state could be found a dead end (false: nothing to check).
  bool active() const { return active_; }
  /// Whether no plan reaches the goals from s; `compressed`: the search ends each
  /// compression-safe action right after its start.
  bool provesDeadEnd(const State& s, bool compressed) const;
  /// The goals it reasons about: those nothing deletes.
  const std::vector<FactId>& goals() const { return goals_; }

 private:
  /// A way for a goal to become true first: one snap of one action, with the true facts that
  /// rule it out (facts nothing deletes, never true together with one of its conditions) and
  /// the goals that must still be false when it happens (bits over indices into goals_).
  struct Way {
    std::vector<FactId> blockers;
    FactSet before;
  };
  std::vector<FactId> goals_;
  /// Per goal, its ways by starting an action: [0] when each snap is its own step, [1] when
  /// compression-safe actions end at once.
  std::vector<std::vector<Way>> ways_[2];
  /// Per action: the ways its end, while it is open, gives goals (goal index, way).
  std::vector<std::vector<std::pair<std::uint32_t, Way>>> ending_;
  bool active_ = false;
};

}  // namespace ontoplan::planner::detail
