#pragma once
// Goal triage: when no plan reaches all of a problem's goals, which of them a plan can reach
// one at a time (the rest are reported as unreachable, with the reason, and left out).
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ontoplan/pddl/ast.hpp"
#include "ontoplan/planner/planner.hpp"

namespace ontoplan::sim::detail {

/// One conjunct of the goal, as PDDL text, and whether a plan reaches it on its own.
struct GoalVerdict {
  std::string goal;
  bool reachable = false;
  /// Not reachable, and proved so (not merely out of budget).
  bool proved = false;
  std::string reason;  // why not, when not
};

/// The conjuncts of a problem's goal (one element for a goal that is not a conjunction).
std::vector<pddl::Condition> goalConjuncts(const pddl::Problem& problem);

/// Plans for each conjunct alone (first plan, within `limits`) and says which are reachable.
std::vector<GoalVerdict> triageGoals(const pddl::Domain& domain, const pddl::Problem& problem,
                                     const planner::StopConditions& limits);

/// The problem with only the goal conjuncts whose text is in `kept`.
pddl::Problem withGoals(pddl::Problem problem, const std::vector<std::string>& kept);

/// The problem without the goal conjuncts whose text is in `excluded`.
pddl::Problem withoutGoals(pddl::Problem problem, const std::vector<std::string>& excluded);

/// Goals proved unreachable, each with the reason and the roadmap (its version) it was proved
/// on: left out of every problem until the roadmap is another one.
class LeftOutGoals {
 public:
  struct Entry {
    std::string goal, reason;
    std::size_t roadmap = 0;
  };
  void add(std::string goal, std::string reason, std::size_t roadmap);
  /// Forgets and returns the goals proved on another roadmap than `roadmap` (to try again).
  std::vector<Entry> readmit(std::size_t roadmap);
  /// Why the goal on this object (an argument of the goal's atom) was left out, if it was.
  std::optional<std::string> reasonFor(const std::string& object) const;
  /// The goals left out, as PDDL text.
  std::vector<std::string> goals() const;
  bool empty() const { return entries_.empty(); }

 private:
  std::vector<Entry> entries_;
};

}  // namespace ontoplan::sim::detail
