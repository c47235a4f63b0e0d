#pragma once
// The partial-order schedule of a plan: a new step is ordered only after the steps it depends
// on (the last change of each fact and fluent it reads, the reads a change of it would
// threaten, its own start), and a Simple Temporal Network over all steps gives the earliest
// time of each (internal to planner/).
#include <cstdint>
#include <deque>

#include "search_node.hpp"

namespace ontoplan::planner::detail {

class Scheduler {
 public:
  Scheduler(const Task& task, double separation);

  /// Orders child.step (to happen after the steps of node `parent`) and computes child.times
  /// and child.makespan. False when the network has no solution (a duration or a timed
  /// literal cannot be met): the child is temporally impossible.
  bool schedule(const std::deque<Node>& nodes, const std::vector<double>& parentTimes,
                std::int64_t parent, Node& child) const;

 private:
  void orderAfterDependencies(const std::deque<Node>& nodes, std::int64_t parent, Step& step) const;
  bool propagate(const std::deque<Node>& nodes, std::int64_t parent, Node& child,
                 std::uint32_t from) const;
  /// Whether step s must come before the end of action a (the end would be ordered after it).
  bool precedesEndOf(const Step& s, std::uint32_t action) const;
  /// Whether action a, open, must end before action o ends: o's end would break an invariant
  /// of a.
  bool mustEndBefore(std::uint32_t a, std::uint32_t o) const;

  /// Per action, what its end snap reads and may change.
  struct EndFootprint {
    std::vector<FactId> reads, effects, adds, deletes, invariants, negativeInvariants;
    std::vector<FluentId> fluentReads, fluentWrites, additiveWrites;
  };
  const Task& task_;
  double eps_;
  std::vector<EndFootprint> ends_;
};

}  // namespace ontoplan::planner::detail
