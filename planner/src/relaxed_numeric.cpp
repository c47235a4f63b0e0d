// The numeric part of the relaxed planning graph: how far a condition is from holding, what
// an update contributes, and which updates a relaxed plan needs (repeated if need be).
#include <algorithm>
#include <cmath>
#include <tuple>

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
  cover(c, deficit(c, state.values), state, true);
}

void TemporalRpg::cover(std::uint32_t c, double missing, const State& state, bool repeat) {
  // Of the contributions the graph reached, the one reached first that covers what is still
  // missing, or else the largest (the one reached first among equals), until the deficit is
  // covered; then the best one that can be repeated (not a one-shot action's) as often as
  // still needed. Each contribution is a snap the plan must make: an inspection point needing
  // 1 is best seen from one view giving 0.714 and one giving 0.3, where the first four the
  // graph reaches give 0.3 each, and a climb that followed relaxed plans of those four made
  // four observations (PANDORA flex p4 pillars, 583.6 then; see the README's AUV figures).
  double best = 0;
  std::uint32_t bestSnap = 0;
  std::vector<std::pair<double, std::uint32_t>> offers;
  for (auto [f, coef] : linear_[c]->terms)
    for (auto [snap, amount] : fluentContributors_[f]) {
      double b = benefit(c, f, amount);
      if (b <= tolerance::kNegligibleBenefit) continue;
      if (b > best && !oneShot_[snap / 2]) {
        best = b;
        bestSnap = snap;
      }
      offers.emplace_back(b, snap);
    }
  // A contribution taken is marked by a benefit of 0 (every one offered is above it).
  while (missing > tolerance::kRounding) {
    std::size_t pick = offers.size(), largest = offers.size();
    for (std::size_t i = 0; i < offers.size(); ++i) {
      if (offers[i].first <= 0) continue;
      if (offers[i].first >= missing - tolerance::kRounding) {
        pick = i;
        break;
      }
      if (largest == offers.size() || offers[i].first > offers[largest].first) largest = i;
    }
    if (pick == offers.size()) pick = largest;
    if (pick == offers.size()) break;
    missing -= offers[pick].first;
    offers[pick].first = 0;
    addToPlan(offers[pick].second, state);
  }
  if (repeat && missing > tolerance::kRounding && best > 0) {
    addToPlan(bestSnap, state);
    repeats_ += static_cast<std::size_t>(std::ceil(missing / best - tolerance::kRounding));
  }
}

std::optional<TemporalRpg::Bound> TemporalRpg::boundOf(std::uint32_t c) const {
  if (!linear_[c] || linear_[c]->terms.size() != 1) return std::nullopt;
  const auto [f, coef] = linear_[c]->terms[0];
  if (std::abs(coef) < tolerance::kNegligibleBenefit) return std::nullopt;
  const double k = linear_[c]->constant;
  switch (task_.numConditions[c].op) {
    case pddl::Comparison::GreaterEqual:
    case pddl::Comparison::Greater:  // coef f + k >= 0: f >= -k/coef, or -f >= k/coef
      return coef > 0 ? Bound{f, 1, -k / coef} : Bound{f, -1, k / coef};
    case pddl::Comparison::LessEqual:
    case pddl::Comparison::Less:  // coef f + k <= 0: -f >= k/coef, or f >= -k/coef
      return coef > 0 ? Bound{f, -1, k / coef} : Bound{f, 1, -k / coef};
    case pddl::Comparison::Equal:
      break;
  }
  return std::nullopt;
}

void TemporalRpg::coverConsumption(const State& state) {
  // The bounds the relaxed plan's snaps need, per action.
  struct Need {
    Bound bound;
    std::uint32_t condition, action;
  };
  std::vector<Need> needs;
  for (auto s : plan_)
    for (auto c : numPre(s))
      if (const auto& b = bound_[c]) needs.push_back({*b, c, s / 2});
  if (needs.empty()) return;
  std::sort(needs.begin(), needs.end(), [](const Need& x, const Need& y) {
    return std::tie(x.bound.fluent, x.bound.direction) <
           std::tie(y.bound.fluent, y.bound.direction);
  });
  struct Shortfall {
    std::uint32_t condition;
    double missing;
  };
  std::vector<Shortfall> shortfalls;
  std::vector<std::pair<std::uint32_t, double>> harmOf;  // per action of the plan
  for (std::size_t i = 0; i < needs.size();) {
    const FluentId f = needs[i].bound.fluent;
    const int d = needs[i].bound.direction;
    std::size_t j = i;
    while (j < needs.size() && needs[j].bound.fluent == f && needs[j].bound.direction == d) ++j;
    // What the plan's snaps take from the fluent in the direction the bound needs.
    harmOf.clear();
    double total = 0;
    for (auto [snap, amount] : fluentContributors_[f]) {
      if (!inPlan_[snap] || d * amount >= 0) continue;
      total -= d * amount;
      harmOf.emplace_back(snap / 2, -d * amount);
    }
    if (total > tolerance::kRounding) {
      // Whichever of the needing actions comes last, all the others' takings come first:
      // it needs total - its own taking + its bound.
      double least = kInfinity;
      std::uint32_t which = needs[i].condition;
      for (std::size_t k = i; k < j; ++k) {
        double own = 0;
        for (auto [a, h] : harmOf)
          if (a == needs[k].action) own += h;
        const double need = total - own + needs[k].bound.threshold;
        if (need < least) {
          least = need;
          which = needs[k].condition;
        }
      }
      const double missing = least - d * state.values[f];
      if (missing > tolerance::kRounding) shortfalls.push_back({which, missing});
    }
    i = j;
  }
  // Not repeated: an update's amount is read in the state (a refuel to capacity gives what
  // the tank lacks now, little when it is nearly full), and counting it again for each
  // shortfall it seems to leave would turn the estimate into noise. Left out when an update
  // that helps is under way or has its at-start conditions in the state: a plane refuels
  // wherever it lands, whenever, and the relaxed plan, which heaps every flight on the plane
  // that arrives first, would make shortfalls of what is only a question of when; a rover
  // away from the sun must go back.
  for (auto [c, missing] : shortfalls)
    if (!canStartNow(c, state)) cover(c, missing, state, false);
}

bool TemporalRpg::canStartNow(std::uint32_t c, const State& state) const {
  for (auto [f, coef] : linear_[c]->terms)
    for (auto [snap, amount] : fluentContributors_[f]) {
      if (benefit(c, f, amount) <= tolerance::kNegligibleBenefit) continue;
      const std::uint32_t start = snap % 2 == 1 ? snap - 1 : snap;
      if (snap % 2 == 1 && isOpen_[snap / 2]) return true;  // under way
      bool now = true;
      for (auto p : snaps_[start].plainPre)
        if (!state.facts.test(p)) now = false;
      // (Not its conditions on the fluent itself: a full tank is refuelled once it is not.)
      for (auto k : snaps_[start].plainNumPre) {
        bool onF = false;
        if (linear_[k])
          for (auto [g, kc] : linear_[k]->terms) onF = onF || g == f;
        if (now && !onF) now = holds(task_.numConditions[k], state.values);
      }
      if (now) return true;
    }
  return false;
}

}  // namespace ontoplan::planner::detail
