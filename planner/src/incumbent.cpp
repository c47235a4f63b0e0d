// The incumbent: acceptance of the plans every strategy finds, and the bound they give.
#include "incumbent.hpp"

#include <algorithm>
#include <cmath>

#include "ontoplan/pddl/validator.hpp"
#include "redundant_steps.hpp"
#include "search_space.hpp"

namespace ontoplan::planner::detail {

bool Incumbent::accept(SearchSpace& space, std::int64_t goal) {
  const auto& nodes = space.nodes();
  PlannerStats& stats = space.stats();
  const Node& g = nodes[goal];
  std::vector<double> times;
  space.timesOf(goal, times);
  std::vector<const Node*> chain(g.depth, nullptr);
  for (std::int64_t k = goal; k >= 0 && nodes[k].depth > 0; k = nodes[k].parent)
    chain[nodes[k].depth - 1] = &nodes[k];
  pddl::Plan plan;
  std::vector<std::size_t> stepOfDepth(g.depth, 0);
  for (std::uint32_t d = 0; d < g.depth; ++d) {
    const Step& s = chain[d]->step;
    if (s.kind == StepKind::TimedLiteral) continue;
    if (s.kind == StepKind::End) {
      auto& ps = plan.steps[stepOfDepth[s.startStep]];
      ps.duration = times[d] - times[s.startStep];
      continue;
    }
    const auto& a = task_.actions[s.action];
    pddl::PlanStep ps;
    ps.time = times[d];
    ps.action = a.name;
    ps.args = a.args;
    if (s.kind == StepKind::Start) ps.duration = 0;
    stepOfDepth[d] = plan.steps.size();
    if (plannerLog().enabled(base::LogLevel::Trace)) {
      std::string line =
          base::formatted("  step %u %s at %g after:", d, a.text().c_str(), times[d]);
      for (auto [from, gap] : s.after) line += base::formatted(" %u+%g", from, gap);
      plannerLog().trace(line);
    }
    plan.steps.push_back(std::move(ps));
  }
  std::stable_sort(plan.steps.begin(), plan.steps.end(),
                   [](const auto& a, const auto& b) { return a.time < b.time; });
  double metric = g.makespan;
  if (task_.metric) {
    auto values = g.state.values;
    values.push_back(g.makespan);
    metric = planner::evaluate(*task_.metric, values);
  }
  if (plan_ && metric >= metric_ - tolerance::kRounding) return false;
  pddl::ValidationOptions vo;
  vo.tolerance = options_.separation;
  // Times to the microsecond read better than 13.001999999999999; keep them when the plan
  // stays valid so (a duration with more decimals may not allow it).
  pddl::Plan rounded = plan;
  auto micro = [](double x) { return std::round(x * 1e6) / 1e6; };
  for (auto& ps : rounded.steps) {
    if (ps.duration) ps.duration = micro(micro(ps.time + *ps.duration) - micro(ps.time));
    ps.time = micro(ps.time);
  }
  auto check = pddl::validate(domain_, problem_, rounded, vo);
  const bool isRounded = check.valid;
  if (check.valid) {
    plan = std::move(rounded);
  } else {
    check = pddl::validate(domain_, problem_, plan, vo);
  }
  if (!check.valid) {
    if (stats.invalidPlans++ == 0) invalidPlan_ = check.error + "\n" + pddl::writePlan(plan);
    return false;
  }
  stats.redundantSteps += detail::removeRedundantSteps(domain_, problem_, plan, vo);
  double makespan = 0;
  for (const auto& ps : plan.steps)
    makespan = std::max(makespan, ps.time + ps.duration.value_or(0));
  if (isRounded) makespan = micro(makespan);
  if (task_.metricIsTotalTime) metric = makespan;
  plan_ = std::move(plan);
  makespan_ = makespan;
  metric_ = metric;
  ++stats.plansFound;
  if (stats.firstPlanSeconds < 0)
    stats.firstPlanSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - space.started()).count();
  if (task_.metricIsTotalTime) bound_ = g.makespan;
  path_.clear();
  path_.resize(g.depth + 1);
  for (std::int64_t k = goal; k >= 0; k = nodes[k].parent) {
    Node& copy = path_[nodes[k].depth];
    copy = nodes[k];
    copy.parent = static_cast<std::int64_t>(copy.depth) - 1;
    copy.helpful.clear();
    copy.relaxedPlan.clear();
    copy.firstGoalPlan.clear();
  }
  if (options_.onPlan) options_.onPlan(*plan_, makespan_, metric_);
  return true;
}

}  // namespace ontoplan::planner::detail
