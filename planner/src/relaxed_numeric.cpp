// The numeric part of the relaxed planning graph: how far a condition is from holding, what
// an update contributes, and which updates a relaxed plan needs (repeated if need be).
#include <cmath>

#include "temporal_rpg.hpp"
#include "tolerances.hpp"

namespace ontoplan::planner::detail {

double TemporalRpg::deficit(std::uint32_t c, const std::vector<double>& values) const {
  const auto& l = *linear_[c];
  double e = l.constant;
  for (auto [f, coef] : l.terms) e += coef * values[f];
  switch (task_.numConditions[c].op) {
    case pddl::Comparison::GreaterEqual:
    case pddl::Comparison::Greater:
      return -e;
    case pddl::Comparison::LessEqual:
    case pddl::Comparison::Less:
      return e;
    case pddl::Comparison::Equal:
      return std::abs(e);
  }
  return 0;
}

double TemporalRpg::benefit(std::uint32_t c, FluentId f, double amount) const {
  double coef = 0;
  for (auto [g, k] : linear_[c]->terms)
    if (g == f) coef = k;
  double change = coef * amount;
  switch (task_.numConditions[c].op) {
    case pddl::Comparison::GreaterEqual:
    case pddl::Comparison::Greater:
      return change;
    case pddl::Comparison::LessEqual:
    case pddl::Comparison::Less:
      return -change;
    case pddl::Comparison::Equal:
      return std::abs(change);
  }
  return 0;
}

bool TemporalRpg::satisfiableByRepeating(std::uint32_t c) const {
  if (!linear_[c]) return false;
  for (auto [f, coef] : linear_[c]->terms)
    for (auto [snap, amount] : fluentContributors_[f])
      if (!oneShot_[snap / 2] && benefit(c, f, amount) > tolerance::kNegligibleBenefit) return true;
  return false;
}

void TemporalRpg::needCondition(std::uint32_t c, const State& state) {
  const auto& nc = task_.numConditions[c];
  if (holds(nc, state.values)) return;
  if (!linear_[c]) {
    for (auto s : conditionAchievers_[c]) addToPlan(s, state);
    return;
  }
  // Contributions in the order the graph reached them, until the deficit is covered; then
  // the best one that can be repeated (not a one-shot action's) as often as still needed.
  double missing = deficit(c, state.values);
  double best = 0;
  std::uint32_t bestSnap = 0;
  for (auto [f, coef] : linear_[c]->terms)
    for (auto [snap, amount] : fluentContributors_[f]) {
      double b = benefit(c, f, amount);
      if (b <= tolerance::kNegligibleBenefit) continue;
      if (b > best && !oneShot_[snap / 2]) {
        best = b;
        bestSnap = snap;
      }
      if (missing > tolerance::kRounding) {
        missing -= b;
        addToPlan(snap, state);
      }
    }
  if (missing > tolerance::kRounding && best > 0) {
    addToPlan(bestSnap, state);
    repeats_ += static_cast<std::size_t>(std::ceil(missing / best - tolerance::kRounding));
  }
}

}  // namespace ontoplan::planner::detail
