#pragma once
// Search states and plan steps of the forward partial-order search (internal to planner/).
#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "ontoplan/planner/task.hpp"

namespace ontoplan::planner::detail {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// A 64-bit hash built up from words, as State::hash and Footprint::hash build theirs.
struct HashMix {
  std::uint64_t h = 1469598103934665603ull;
  void add(std::uint64_t x) { h ^= x + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2); }
};

/// A set of facts as bits.
struct FactSet {
  std::vector<std::uint64_t> words;
  explicit FactSet(std::size_t n = 0) : words((n + 63) / 64, 0) {}
  bool test(FactId f) const { return (words[f >> 6] >> (f & 63)) & 1u; }
  void set(FactId f) { words[f >> 6] |= std::uint64_t{1} << (f & 63); }
  void reset(FactId f) { words[f >> 6] &= ~(std::uint64_t{1} << (f & 63)); }
  /// Keeps only the facts that are in `o` too (a set over the same facts).
  void intersectWith(const FactSet& o) {
    for (std::size_t x = 0; x < words.size(); ++x) words[x] &= o.words[x];
  }
  /// Adds the facts of `o` (a set over the same facts).
  void uniteWith(const FactSet& o) {
    for (std::size_t x = 0; x < words.size(); ++x) words[x] |= o.words[x];
  }
  bool any() const {
    return std::any_of(words.begin(), words.end(), [](auto w) { return w != 0; });
  }
  bool operator==(const FactSet&) const = default;
};

/// A durative action that has started and not yet ended.
struct OpenAction {
  std::uint32_t action = 0;
  std::uint32_t startStep = 0;  // depth of its start step
  double minDuration = 0, maxDuration = kInfinity;
  /// Its invariant does not hold yet: a start at the same time is to give it (two starts can
  /// give each other's invariant, which no order of the two gives alone).
  bool pending = false;
  bool operator==(const OpenAction&) const = default;
};

constexpr std::uint32_t kNoGroup = 0xFFFFFFFFu;

/// The world after a sequence of snaps: facts, fluent values, open actions, timed literals
/// already past.
struct State {
  FactSet facts;
  std::vector<double> values;
  std::vector<OpenAction> open;  // in start order
  std::uint32_t timedLiteralsDone = 0;
  /// While some open action's invariant is pending: the step of the first start of the
  /// happening that is to give it (the next steps are starts at that same time), else
  /// kNoGroup.
  std::uint32_t groupAnchor = kNoGroup;
  std::uint64_t hash() const;
  /// Equal as a planning state: same facts, values, set of open actions (by action) and
  /// timed literals. Where actions started does not count. A state inside a happening is
  /// equal to none.
  bool sameAs(const State& o) const;
  /// Whether the state's future does not depend on when its past steps happened: no action
  /// open with a longest duration and no timed literal to come (every constraint the past
  /// puts on later steps is then a lower bound, and a schedule can always start later). Two
  /// such states with the same facts reach the same plans; others may not.
  bool timeIndependent(std::size_t timedLiterals) const;
};

/// The task's initial state: its initial facts and fluent values, nothing open.
inline State initialState(const Task& task) {
  State s;
  s.facts = FactSet(task.facts.size());
  for (auto f : task.initialFacts) s.facts.set(f);
  s.values = task.initialValues;
  return s;
}

/// What a new step is: the start or end of a durative action, an instantaneous action, or a
/// timed initial literal.
enum class StepKind : std::uint8_t { Start, End, Instant, TimedLiteral };

/// What a step reads and changes, which orders it against other steps. It depends only on
/// the snap and on which of its effects change the state, so the steps of one snap share a
/// few footprints (interned by SnapTransition) instead of each node holding its own lists.
struct Footprint {
  /// Facts whose value the step reads (conditions, invariants, effects that change nothing)
  /// and facts whose value it changes.
  std::vector<FactId> reads, changes;
  /// Of `reads`, the facts of effects that change nothing (an add of a true fact): they need
  /// no support, but must not happen together with a step that reads the fact, PDDL2.1's
  /// "no moving targets" (an effect on a fact interferes with a condition on it).
  std::vector<FactId> touches;
  /// Of `reads`, the facts read only as an invariant of the action (its over-all condition,
  /// not a condition or an effect of this snap): PDDL2.1 asks it to hold on the open interval
  /// between the snaps, so the step that achieves it may happen with the start, and the one
  /// that ends it with the end.
  std::vector<FactId> invariantReads;
  /// Fluents it reads; fluents it updates, additively (increase/decrease) or not.
  std::vector<FluentId> fluentReads, additiveWrites, otherWrites;
  bool operator==(const Footprint&) const = default;
  std::uint64_t hash() const;
};

/// One step of a plan, with what later steps must be ordered after.
struct Step {
  StepKind kind = StepKind::Instant;
  std::uint32_t action = 0;                         // or the timed literal's index
  std::uint32_t startStep = 0;                      // End: the depth of its start
  double minDuration = 0, maxDuration = kInfinity;  // End
  /// Shared with the other steps of the same footprint; none (empty) at the root.
  std::shared_ptr<const Footprint> footprint;
  const Footprint& uses() const { return footprint ? *footprint : kNoFootprint; }
  const std::vector<FactId>& reads() const { return uses().reads; }
  const std::vector<FactId>& changes() const { return uses().changes; }
  const std::vector<FactId>& touches() const { return uses().touches; }
  const std::vector<FactId>& invariantReads() const { return uses().invariantReads; }
  const std::vector<FluentId>& fluentReads() const { return uses().fluentReads; }
  const std::vector<FluentId>& additiveWrites() const { return uses().additiveWrites; }
  const std::vector<FluentId>& otherWrites() const { return uses().otherWrites; }
  /// Ordering: this step at least `gap` after step `from` (depth).
  std::vector<std::pair<std::uint32_t, double>> after;
  /// This step must precede the (future) end of an action open when it happened, so that
  /// action's start is at least `weight` after it: (start depth, separation - max duration).
  std::vector<std::pair<std::uint32_t, double>> beforeEndOf;

 private:
  static const Footprint kNoFootprint;
};

/// A snap the relaxed plan starts from a state: worth trying first.
struct HelpfulSnap {
  std::uint32_t action = 0;
  bool end = false;
};

/// A node of the search: the state after its step, and the times of every step so far.
struct Node {
  std::int64_t parent = -1;
  std::uint32_t depth = 0;  // number of steps
  Step step;                // the last step (none at the root)
  State state;
  /// Earliest times of the steps that differ from the parent's (always the new step's):
  /// times are rebuilt along the chain, so a node does not copy the whole schedule.
  std::vector<std::pair<std::uint32_t, double>> timeChanges;
  std::vector<double> times;  // the whole schedule, only while a child is being made
  double makespan = 0;
  double h = kInfinity;  // relaxed plan size
  double estimate = 0;   // lower bound on the makespan of a plan through here
  std::vector<HelpfulSnap> helpful;
  std::vector<HelpfulSnap> relaxedPlan;    // kept only while hill-climbing
  std::vector<HelpfulSnap> firstGoalPlan;  // likewise: the part reaching the first goal
  bool closed = false;                     // expanded (or found a dead end)
  /// A child not yet stored whose step ends a compression-safe action at once: the node of
  /// its start, stored before it (SearchSpace::store).
  std::shared_ptr<Node> via;
};

}  // namespace ontoplan::planner::detail
