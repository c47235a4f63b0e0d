// Enforced hill-climbing on helpful snaps: a lookahead toward the nearest goal and along the
// whole relaxed plan, and a best-first search out of each plateau.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <queue>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

#include "search.hpp"
#include "tolerances.hpp"

namespace ontoplan::planner::detail {

std::int64_t Search::lookahead(std::int64_t from, const std::vector<HelpfulSnap>& plan) {
  std::vector<char> used(plan.size(), 0);
  std::int64_t cur = from;
  for (bool progress = true; progress;) {
    progress = false;
    for (std::size_t i = 0; i < plan.size(); ++i) {
      if (used[i]) continue;
      const auto& s = plan[i];
      StepKind kind;
      std::uint32_t id = s.action;
      if (s.end) {
        const auto& open = nodes_[cur].state.open;
        auto it = std::find_if(open.begin(), open.end(),
                               [&](const OpenAction& o) { return o.action == s.action; });
        if (it == open.end()) continue;
        kind = StepKind::End;
        id = static_cast<std::uint32_t>(it - open.begin());
      } else {
        kind = task_.actions[s.action].durative ? StepKind::Start : StepKind::Instant;
      }
      prepareExpansion(cur);
      Node child;
      if (!makeChild(cur, kind, id, child)) continue;
      ++result_.stats.generated;
      used[i] = 1;
      cur = store(std::move(child));
      progress = true;
    }
  }
  return cur == from ? -1 : cur;
}

double Search::goalGap(const NumCondition& c, const std::vector<double>& values) {
  double l = planner::evaluate(c.lhs, values), r = planner::evaluate(c.rhs, values);
  if (std::isnan(l) || std::isnan(r)) return kInfinity;
  switch (c.op) {
    case pddl::Comparison::Greater:
    case pddl::Comparison::GreaterEqual:
      return std::max(0.0, r - l);
    case pddl::Comparison::Less:
    case pddl::Comparison::LessEqual:
      return std::max(0.0, l - r);
    case pddl::Comparison::Equal:
      return std::abs(l - r);
  }
  return 0.0;
}

double Search::goalDistance(const State& s) const {
  // A numeric goal counts by the part of its initial gap still open: one observation of two
  // that an inspection point needs is progress.
  double d = 0;
  for (auto f : task_.goal.positive)
    if (!s.facts.test(f)) d += 1;
  for (std::size_t k = 0; k < task_.goal.numeric.size(); ++k) {
    const auto& nc = task_.numConditions[task_.goal.numeric[k]];
    if (holds(nc, s.values)) continue;
    const double initial = initialGoalGaps_[k], now = goalGap(nc, s.values);
    d += initial > 0 && !std::isinf(initial) && !std::isinf(now) ? std::min(1.0, now / initial)
                                                                 : 1.0;
  }
  return d;
}

std::int64_t Search::plateauSearch(std::int64_t current, PlateauOrder order, bool towardGoals) {
  const bool traceChildren = plannerLog().enabled(base::LogLevel::Trace);
  // Lowest heuristic first; among equals (PlateauOrder::Newest) the newest first, so that on a
  // plateau the search follows one line of snaps (a vehicle's route to its next observation)
  // to its end before it tries every order of the other vehicles' snaps, as breadth-first
  // would; or (PlateauOrder::Estimate) the earliest relaxed end first, then the newest.
  using Entry = std::tuple<double, double, std::uint64_t, std::int64_t>;
  auto second = [&](const Node& n) { return order == PlateauOrder::Estimate ? n.estimate : 0.0; };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  std::uint64_t newest = ~std::uint64_t{0};
  queue.emplace(nodes_[current].h, 0.0, newest--, current);
  std::unordered_multimap<std::uint64_t, std::int64_t> seen;
  const double distance = goalDistance(nodes_[current].state);
  const std::size_t evaluatedBefore = result_.stats.evaluated;
  seen.emplace(nodes_[current].state.hash(), current);
  while (!queue.empty()) {
    std::int64_t u = std::get<3>(queue.top());
    queue.pop();
    for (auto& kid : successors(u, true)) {
      if (stop()) return kStopped;
      if (towardGoals && result_.stats.evaluated - evaluatedBefore >= kGoalPlateauLimit)
        return kGaveUp;
      auto h = kid.state.hash();
      bool dup = false;
      for (auto [it, end] = seen.equal_range(h); it != end; ++it)
        if (nodes_[it->second].state.sameAs(kid.state)) dup = true;
      if (dup) continue;
      std::int64_t k = store(std::move(kid));
      seen.emplace(h, k);
      evaluate(k);
      if (traceChildren)  // every child
        plannerLog().trace(
            base::formatted("  from depth %u: %s%s h %g", nodes_[u].depth,
                            nodes_[k].step.kind == StepKind::End ? "end " : "",
                            nodes_[k].step.kind == StepKind::TimedLiteral
                                ? "timed literal"
                                : task_.actions[nodes_[k].step.action].text().c_str(),
                            nodes_[k].h));
      if (std::isinf(nodes_[k].h) || nodes_[k].estimate >= bound_ - tolerance::kBoundMargin)
        continue;
      if (nodes_[k].h < nodes_[current].h || transition_.goalReached(nodes_[k].state)) return k;
      // Toward the goals, as good a heuristic and nearer the goals (an observation made, its
      // vehicle now needing to correct its position: the relaxed plan is no shorter) is
      // progress too.
      if (towardGoals && nodes_[k].h <= nodes_[current].h &&
          goalDistance(nodes_[k].state) < distance - tolerance::kRounding)
        return k;
      queue.emplace(nodes_[k].h, second(nodes_[k]), newest--, k);
    }
  }
  return -1;
}

Search::Outcome Search::hillClimb(PlateauOrder order, bool towardGoals, std::int64_t from) {
  std::int64_t current = from;
  keepRelaxedPlans_ = true;
  towardGoals_ = towardGoals;
  struct Reset {
    bool &keep, &toward;
    ~Reset() { keep = toward = false; }
  } reset{keepRelaxedPlans_, towardGoals_};
  evaluate(current);
  std::size_t improvements = 0;
  // States the goal lookahead moved to: it may raise the heuristic, so it must not return to
  // one (every other move lowers the heuristic, or keeps it and comes nearer the goals).
  std::unordered_set<std::uint64_t> visited{nodes_[current].state.hash()};
  const bool trace = plannerLog().enabled(base::LogLevel::Debug);
  auto usable = [&](std::int64_t k) {
    return !std::isinf(nodes_[k].h) && nodes_[k].estimate < bound_ - tolerance::kBoundMargin;
  };
  auto moveTo = [&](std::int64_t k, const char* how) {  // how: nullptr, not traced
    if (trace && how)
      plannerLog().debug(base::formatted("%s: h %g -> %g, depth %u -> %u", how, nodes_[current].h,
                                         nodes_[k].h, nodes_[current].depth, nodes_[k].depth));
    nodes_[current].relaxedPlan.clear();
    nodes_[current].firstGoalPlan.clear();
    current = k;
  };
  while (true) {
    if (transition_.goalReached(nodes_[current].state)) {
      return accept(current) ? Outcome::Found : Outcome::Exhausted;
    }
    if (stop()) return Outcome::Stopped;
    // Goal lookahead: apply the part of the relaxed plan that reaches the goal the relaxed
    // graph reaches first (a vehicle's way to the nearest inspection point and the
    // observation), and keep it when it comes nearer the goals, even if the heuristic rises
    // (the relaxed plan then needs the way back to what is left behind).
    const double distance = goalDistance(nodes_[current].state);
    const auto part = nodes_[current].firstGoalPlan;
    if (std::int64_t la = towardGoals ? lookahead(current, part) : -1; la >= 0) {
      evaluate(la);
      if (usable(la) &&
          (nodes_[la].h < nodes_[current].h || transition_.goalReached(nodes_[la].state) ||
           (goalDistance(nodes_[la].state) < distance - tolerance::kRounding &&
            visited.insert(nodes_[la].state.hash()).second))) {
        moveTo(la, "goal lookahead");
        continue;
      }
    }
    // Then along the whole relaxed plan, when that lowers the heuristic.
    const auto whole = nodes_[current].relaxedPlan;
    if (std::int64_t la = lookahead(current, whole); la >= 0) {
      evaluate(la);
      if (usable(la) &&
          (nodes_[la].h < nodes_[current].h || transition_.goalReached(nodes_[la].state))) {
        moveTo(la, "lookahead");
        continue;
      }
    }
    ++improvements;
    if (plannerLog().enabled(base::LogLevel::Trace)) {
      std::string line =
          base::formatted("plateau search from h %g, depth %u; relaxed plan:", nodes_[current].h,
                          nodes_[current].depth);
      for (const auto& r : nodes_[current].relaxedPlan)
        line += std::string(" ") + (r.end ? "end " : "") + task_.actions[r.action].text();
      plannerLog().trace(line);
    }
    // Toward the goals, a long plateau means that the goal taken first was the wrong one:
    // give up, for the climb on the heuristic alone.
    std::int64_t better = plateauSearch(current, order, towardGoals);
    if (better == kStopped) return Outcome::Stopped;
    if (better == kGaveUp) {
      if (trace)
        plannerLog().debug(base::formatted("giving up the climb toward the goals at h %g, depth %u",
                                           nodes_[current].h, nodes_[current].depth));
      return Outcome::Exhausted;
    }
    if (better < 0) return Outcome::Exhausted;
    if (trace && improvements % 50 == 0)
      plannerLog().debug(base::formatted("hill-climbing: h %g, depth %u, %zu evaluated",
                                         nodes_[better].h, nodes_[better].depth,
                                         result_.stats.evaluated));
    moveTo(better, nullptr);
  }
}

}  // namespace ontoplan::planner::detail
