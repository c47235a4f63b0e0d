#pragma once
// Pairs of facts that are never true together, from "at most one of these" invariants whose
// members may share their owner in any argument (internal to planner/).
#include <cstdint>
#include <vector>

#include "ontoplan/planner/task.hpp"

namespace ontoplan::planner::detail {

/// Invariants of the ground task of the form "for each owner, at most one of these facts is
/// true", where a member names its owner in one of its arguments: a tile is clear, or has a
/// robot on it, or is painted ("clear ?t", "robot-at ?r ?t", "painted ?t ?c"), the owner
/// being the tile in the first, second and first place. A candidate links two argument places
/// of two predicates when an action deletes at its start a fact it requires there and adds
/// one sharing that argument; it is kept when every ground action adds, per owner, no more
/// members than it deletes at its start of members its start requires (a running action holds
/// the one it took until its end gives one back), no timed literal adds one, and the initial
/// state holds at most one per owner. Counting runs over snap sequences, so the invariant
/// holds in every state of the search, with actions open or not.
class FactMutexes {
 public:
  explicit FactMutexes(const Task& task);

  /// Whether facts a and b (different) are never true together.
  bool mutex(FactId a, FactId b) const;
  /// Every fact never true together with f.
  std::vector<FactId> mutexWith(FactId f) const;

 private:
  std::vector<std::vector<std::uint32_t>> instancesOf_;  // per fact, sorted
  std::vector<std::vector<FactId>> members_;             // per instance
};

}  // namespace ontoplan::planner::detail
