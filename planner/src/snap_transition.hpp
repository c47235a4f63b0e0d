#pragma once
// Applying one snap (a start, an end, an instantaneous action or a timed literal) to a state:
// whether it may happen, the state after it, and the footprint later steps are ordered by
// (internal to planner/).
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "ontoplan/planner/task.hpp"
#include "search_node.hpp"

namespace ontoplan::planner::detail {

/// The successor function of the search: applies one snap to a state and tells what the step
/// reads and changes (its footprint, shared among the steps that have the same one). Not for
/// use by two threads at once: it keeps a scratch footprint and the table of shared ones.
class SnapTransition {
 public:
  explicit SnapTransition(const Task& task);

  /// Fills `out` and `step` and returns true when the snap may happen in `state`: its
  /// conditions hold, its duration bounds are consistent (a start), and every invariant of the
  /// actions left open holds afterwards. For an end, `id` is the index in state.open.
  /// A start whose invariant another start could give is let in pending (OpenAction::pending):
  /// then only starts follow, at the same time (the scheduler's part), until none is pending.
  bool apply(const State& state, StepKind kind, std::uint32_t id, std::uint32_t depth, State& out,
             Step& step) const;

  bool holds(const ConditionSet& c, const State& s) const;
  bool goalReached(const State& s) const;

 private:
  void applyEffects(const EffectSet& e, const State& before, State& after, Footprint& fp,
                    double duration) const;
  void noteReads(const ConditionSet& c, Footprint& fp) const;
  /// Marks the facts of `overAll` that the snap reads only as the action's invariant.
  void noteInvariantReads(const ConditionSet& snapConditions, const ConditionSet& overAll,
                          Footprint& fp) const;
  /// The shared footprint equal to f (made on first use).
  std::shared_ptr<const Footprint> intern(const Footprint& f) const;
  /// Whether what action `id`'s invariant lacks after its start (`after`) could be given at
  /// the same time by the start of an action that can start in `before` but cannot keep its
  /// own invariant alone (standsAlone false): only then is the start let in pending.
  bool givenAtOnce(std::uint32_t id, const State& before, const State& after) const;
  /// Whether c's invariant holds just after its start in s, with nothing else happening.
  bool standsAlone(const GroundAction& c, const State& s) const;
  const Task& task_;
  std::vector<std::vector<std::uint32_t>> startAdders_, startDeleters_;  // per fact: starts
  /// Per action: on a cycle of starts that give each other's invariants (only such a start
  /// can need another at the same time).
  std::vector<char> mayBePending_;
  /// The footprints made so far, by hash; and the one apply() fills before it looks it up.
  mutable std::unordered_map<std::uint64_t, std::vector<std::shared_ptr<const Footprint>>>
      footprints_;
  mutable Footprint scratch_;
};

}  // namespace ontoplan::planner::detail
