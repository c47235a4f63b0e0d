// Removal of the steps a valid plan does not need.
#include "redundant_steps.hpp"
#include "tolerances.hpp"

namespace ontoplan::planner::detail {

std::size_t removeRedundantSteps(const pddl::Domain& domain, const pddl::Problem& problem,
                                 pddl::Plan& plan, const pddl::ValidationOptions& options,
                                 std::size_t maxSteps) {
  if (plan.steps.size() > maxSteps) return 0;
  auto current = pddl::validate(domain, problem, plan, options);
  if (!current.valid) return 0;
  const bool minimize = !problem.metric || problem.metric->minimize;
  const auto noWorse = [&](const pddl::ValidationResult& r) {
    const double before = current.metric.value_or(current.makespan);
    const double after = r.metric.value_or(r.makespan);
    return minimize ? after <= before + tolerance::kRounding
                    : after >= before - tolerance::kRounding;
  };
  std::size_t removed = 0;
  for (std::size_t k = plan.steps.size(); k-- > 0;) {
    pddl::Plan without = plan;
    without.steps.erase(without.steps.begin() + static_cast<std::ptrdiff_t>(k));
    auto check = pddl::validate(domain, problem, without, options);
    if (!check.valid || !noWorse(check)) continue;
    plan = std::move(without);
    current = std::move(check);
    ++removed;
  }
  return removed;
}

}  // namespace ontoplan::planner::detail
