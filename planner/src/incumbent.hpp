#pragma once
// The best plan found so far, and the bound it puts on the rest of the search (internal to
// planner/).
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ontoplan/pddl/ast.hpp"
#include "ontoplan/pddl/plan.hpp"
#include "ontoplan/planner/planner.hpp"
#include "search_node.hpp"
#include "tolerances.hpp"

namespace ontoplan::planner::detail {

class SearchSpace;

/// The incumbent of the anytime search: every strategy offers its goal nodes here, which
/// extracts the plan, validates it (times rounded to the microsecond when that stays valid),
/// drops redundant steps and keeps it when its metric is better; and every strategy prunes
/// with the bound it gives (the best makespan, when the metric is total time).
class Incumbent {
 public:
  Incumbent(const Task& task, const pddl::Domain& domain, const pddl::Problem& problem,
            const PlannerOptions& options)
      : task_(task), domain_(domain), problem_(problem), options_(options) {}

  /// A goal node of `space`: true when its plan is valid and better, and is now the best.
  bool accept(SearchSpace& space, std::int64_t goal);

  /// Whether a state whose makespan (or estimate) is `x` can no longer beat the best plan.
  bool cannotBeat(double x) const { return x >= bound_ - tolerance::kBoundMargin; }
  /// Whether it still can (the same test, as the strategies write it for a usable state).
  bool canBeat(double x) const { return x < bound_ - tolerance::kBoundMargin; }

  bool hasPlan() const { return plan_.has_value(); }
  const std::optional<pddl::Plan>& plan() const { return plan_; }
  double makespan() const { return makespan_; }
  double metric() const { return metric_; }
  /// The first plan that failed validation, with why (a planner bug); empty when none did.
  const std::string& invalidPlan() const { return invalidPlan_; }
  /// The nodes from the root to the goal node of the best plan, parents by depth, their
  /// relaxed plans dropped: a restart keeps a prefix of them.
  const std::vector<Node>& path() const { return path_; }

 private:
  const Task& task_;
  const pddl::Domain& domain_;
  const pddl::Problem& problem_;
  const PlannerOptions& options_;
  std::optional<pddl::Plan> plan_;
  double makespan_ = 0, metric_ = 0;
  double bound_ = kInfinity;
  std::string invalidPlan_;
  std::vector<Node> path_;
};

}  // namespace ontoplan::planner::detail
