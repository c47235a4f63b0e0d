// Goal triage by planning for each goal alone.
#include "goal_triage.hpp"

#include <algorithm>

#include "ontoplan/pddl/writer.hpp"

namespace ontoplan::sim::detail {
namespace {

/// The problem whose goal is the conjunction of the conjuncts listed in `texts` (or, with
/// `listed` false, of those not listed).
pddl::Problem keepingGoals(pddl::Problem problem, const std::vector<std::string>& texts,
                           bool listed) {
  pddl::Condition goal;  // a conjunction
  for (const auto& c : goalConjuncts(problem))
    if ((std::find(texts.begin(), texts.end(), pddl::toString(c)) != texts.end()) == listed)
      goal.children.push_back(c);
  problem.goal = std::move(goal);
  return problem;
}

}  // namespace

std::vector<pddl::Condition> goalConjuncts(const pddl::Problem& problem) {
  if (!problem.goal) return {};
  if (problem.goal->kind == pddl::Condition::Kind::And) return problem.goal->children;
  return {*problem.goal};
}

std::vector<GoalVerdict> triageGoals(const pddl::Domain& domain, const pddl::Problem& problem,
                                     const planner::StopConditions& limits) {
  std::vector<GoalVerdict> verdicts;
  planner::PlannerOptions options;
  options.stop = limits;
  options.firstPlanOnly = true;
  for (const auto& goal : goalConjuncts(problem)) {
    pddl::Problem alone = problem;
    alone.goal = goal;
    GoalVerdict verdict;
    verdict.goal = pddl::toString(goal);
    const auto result = planner::plan(domain, alone, options);
    verdict.reachable = result.plan.has_value();
    verdict.proved = result.status == planner::PlanStatus::Unsolvable;
    if (!verdict.reachable)
      verdict.reason = result.status == planner::PlanStatus::Unsolvable
                           ? "no plan reaches it (proved: " + result.reason + ")"
                           : "no plan reaches it even alone (" + result.reason + ")";
    verdicts.push_back(std::move(verdict));
  }
  return verdicts;
}

pddl::Problem withGoals(pddl::Problem problem, const std::vector<std::string>& kept) {
  return keepingGoals(std::move(problem), kept, true);
}

pddl::Problem withoutGoals(pddl::Problem problem, const std::vector<std::string>& excluded) {
  if (!problem.goal || excluded.empty()) return problem;
  return keepingGoals(std::move(problem), excluded, false);
}

void LeftOutGoals::add(std::string goal, std::string reason, std::size_t roadmap) {
  entries_.push_back({std::move(goal), std::move(reason), roadmap});
}

std::vector<LeftOutGoals::Entry> LeftOutGoals::readmit(std::size_t roadmap) {
  std::vector<Entry> readmitted;
  std::erase_if(entries_, [&](Entry& e) {
    if (e.roadmap == roadmap) return false;
    readmitted.push_back(std::move(e));
    return true;
  });
  return readmitted;
}

std::optional<std::string> LeftOutGoals::reasonFor(const std::string& object) const {
  for (const auto& e : entries_)
    if (e.goal.find(" " + object + ")") != std::string::npos) return e.reason;
  return std::nullopt;
}

std::vector<std::string> LeftOutGoals::goals() const {
  std::vector<std::string> texts;
  for (const auto& e : entries_) texts.push_back(e.goal);
  return texts;
}

}  // namespace ontoplan::sim::detail
