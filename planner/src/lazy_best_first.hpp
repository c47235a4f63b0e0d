#pragma once
// Lazy greedy best-first search with preferred snaps (internal to planner/).
#include <cstddef>

#include "incumbent.hpp"
#include "search_space.hpp"
#include "search_strategy.hpp"

namespace ontoplan::planner::detail {

/// Lazy greedy best-first search from the root, as in Fast Downward: an open entry is a
/// parent and a snap valued by the parent's heuristic, its child made and evaluated only when
/// taken; every snap in one open list, the preferred ones (the relaxed plan's first) in
/// another taken more often while they make progress.
class LazyBestFirst final : public SearchStrategy {
 public:
  struct Settings {
    /// After each plan, go on, pruning states that cannot beat the incumbent, until the space
    /// is exhausted.
    bool anytime = false;
    /// Keep apart states with the same facts whose futures may differ (actions open with a
    /// longest duration, timed literals to come): slower, but its exhaustion is a proof.
    bool exact = false;
    /// > 0: pause (Outcome::Paused) once it has generated that many nodes.
    std::size_t slice = 0;
  };
  LazyBestFirst(SearchSpace& space, Incumbent& incumbent, Settings settings)
      : space_(space), incumbent_(incumbent), settings_(settings) {}
  Outcome step() override;
  /// It merged states whose futures may differ: its exhaustion is no proof.
  bool mergedTimedStates() const { return mergedTimedStates_; }

 private:
  SearchSpace& space_;
  Incumbent& incumbent_;
  Settings settings_;
  bool mergedTimedStates_ = false;
};

}  // namespace ontoplan::planner::detail
