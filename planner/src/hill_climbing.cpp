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

#include "hill_climbing.hpp"
#include "tolerances.hpp"

namespace ontoplan::planner::detail {

std::int64_t HillClimbing::lookahead(std::int64_t from, const std::vector<HelpfulSnap>& plan) {
  auto& nodes = space_.nodes();
  std::vector<char> used(plan.size(), 0);
  std::int64_t cur = from;
  // The relaxed plan's order ignores deletes: a snap that would add a goal which the end of
  // another open action then deletes waits, while anything else applies, until that end has
  // come (Cushing: target2 given at 4.001 and taken at 5 by the end of the action that
  // enabled it, where giving it after that end is the shortest plan); where nothing else
  // applies, it goes as the plan has it.
  auto undoesAGoal = [&](const HelpfulSnap& s, std::size_t self) {
    const auto& a = space_.task().actions[s.action];
    for (auto f : (s.end ? a.endEffects : a.startEffects).add)
      if (space_.goalUndoneByAnotherEnd(nodes[cur].state, f, self)) return true;
    return false;
  };
  bool wait = true;
  for (bool progress = true; progress || wait;) {
    if (!progress) wait = false;  // nothing applied but the waiting snaps: apply them
    progress = false;
    for (std::size_t i = 0; i < plan.size(); ++i) {
      if (used[i]) continue;
      const auto& s = plan[i];
      StepKind kind;
      std::uint32_t id = s.action;
      const auto& open = nodes[cur].state.open;
      if (s.end) {
        auto it = std::find_if(open.begin(), open.end(),
                               [&](const OpenAction& o) { return o.action == s.action; });
        if (it == open.end()) continue;
        kind = StepKind::End;
        id = static_cast<std::uint32_t>(it - open.begin());
      } else {
        kind = space_.task().actions[s.action].durative ? StepKind::Start : StepKind::Instant;
      }
      if (wait && undoesAGoal(s, s.end ? id : open.size())) continue;
      space_.prepareExpansion(cur);
      Node child;
      if (!space_.makeChild(cur, kind, id, child)) continue;
      space_.countGenerated();
      used[i] = 1;
      cur = space_.store(std::move(child));
      progress = true;
    }
  }
  return cur == from ? -1 : cur;
}

std::int64_t HillClimbing::plateauSearch(std::int64_t current) {
  const PlateauOrder order = settings_.order;
  const bool towardGoals = settings_.towardGoals;
  auto& nodes = space_.nodes();
  const bool traceChildren = plannerLog().enabled(base::LogLevel::Trace);
  // Lowest heuristic first; among equals (PlateauOrder::Newest) the newest first, so that on a
  // plateau the search follows one line of snaps (a vehicle's route to its next observation)
  // to its end before it tries every order of the other vehicles' snaps, as breadth-first
  // would; or (PlateauOrder::Estimate) the earliest relaxed end first, then the newest.
  using Entry = std::tuple<double, double, std::uint64_t, std::int64_t>;
  auto second = [&](const Node& n) { return order == PlateauOrder::Estimate ? n.estimate : 0.0; };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  std::uint64_t newest = ~std::uint64_t{0};
  // A restart on the heuristic alone has no other goal to take first: its seed orders the
  // states of equal heuristic and estimate instead (deterministic).
  const std::uint64_t shuffle = towardGoals ? 0 : settings_.restartSeed;
  auto tieBreak = [shuffle](std::uint64_t n) { return shuffle == 0 ? n : restartDraw(shuffle, n); };
  queue.emplace(nodes[current].h, 0.0, newest--, current);
  std::unordered_multimap<std::uint64_t, std::int64_t> seen;
  const double distance = space_.goalDistance(nodes[current].state);
  const std::size_t evaluatedBefore = space_.stats().evaluated;
  const std::size_t limit = towardGoals ? kGoalPlateauLimit : settings_.plateauLimit;
  seen.emplace(nodes[current].state.hash(), current);
  while (!queue.empty()) {
    std::int64_t u = std::get<3>(queue.top());
    queue.pop();
    for (auto& kid : space_.successors(u, true)) {
      if (space_.stop()) return kStopped;
      if (limit > 0 && space_.stats().evaluated - evaluatedBefore >= limit) return kGaveUp;
      auto h = kid.state.hash();
      bool dup = false;
      for (auto [it, end] = seen.equal_range(h); it != end; ++it)
        if (nodes[it->second].state.sameAs(kid.state)) dup = true;
      if (dup) continue;
      std::int64_t k = space_.store(std::move(kid));
      seen.emplace(h, k);
      space_.evaluate(k);
      if (traceChildren)  // every child
        plannerLog().trace(
            base::formatted("  from depth %u: %s%s h %g", nodes[u].depth,
                            nodes[k].step.kind == StepKind::End ? "end " : "",
                            nodes[k].step.kind == StepKind::TimedLiteral
                                ? "timed literal"
                                : space_.task().actions[nodes[k].step.action].text().c_str(),
                            nodes[k].h));
      if (std::isinf(nodes[k].h) || incumbent_.cannotBeat(nodes[k].estimate)) continue;
      if (nodes[k].h < nodes[current].h || space_.transition().goalReached(nodes[k].state))
        return k;
      // Toward the goals, as good a heuristic and nearer the goals (an observation made, its
      // vehicle now needing to correct its position: the relaxed plan is no shorter) is
      // progress too.
      if (towardGoals && nodes[k].h <= nodes[current].h &&
          space_.goalDistance(nodes[k].state) < distance - tolerance::kRounding)
        return k;
      queue.emplace(nodes[k].h, second(nodes[k]), tieBreak(newest--), k);
    }
  }
  return -1;
}

Outcome HillClimbing::step() {
  const bool towardGoals = settings_.towardGoals;
  auto& nodes = space_.nodes();
  std::int64_t current = settings_.from;
  space_.setEvaluationMode({true, towardGoals, settings_.restartSeed, settings_.achievers});
  struct Reset {
    SearchSpace& space;
    ~Reset() { space.setEvaluationMode({}); }
  } reset{space_};
  space_.evaluate(current);
  std::size_t improvements = 0;
  // States the goal lookahead moved to: it may raise the heuristic, so it must not return to
  // one (every other move lowers the heuristic, or keeps it and comes nearer the goals).
  std::unordered_set<std::uint64_t> visited{nodes[current].state.hash()};
  const bool trace = plannerLog().enabled(base::LogLevel::Debug);
  auto usable = [&](std::int64_t k) {
    return !std::isinf(nodes[k].h) && incumbent_.canBeat(nodes[k].estimate);
  };
  auto moveTo = [&](std::int64_t k, const char* how) {  // how: nullptr, not traced
    if (trace && how)
      plannerLog().debug(base::formatted("%s: h %g -> %g, depth %u -> %u", how, nodes[current].h,
                                         nodes[k].h, nodes[current].depth, nodes[k].depth));
    nodes[current].relaxedPlan.clear();
    nodes[current].firstGoalPlan.clear();
    current = k;
  };
  while (true) {
    if (space_.transition().goalReached(nodes[current].state)) {
      return incumbent_.accept(space_, current) ? Outcome::Found : Outcome::Exhausted;
    }
    if (space_.stop()) return Outcome::Stopped;
    // Goal lookahead: apply the part of the relaxed plan that reaches the goal the relaxed
    // graph reaches first (a vehicle's way to the nearest inspection point and the
    // observation), and keep it when it comes nearer the goals, even if the heuristic rises
    // (the relaxed plan then needs the way back to what is left behind).
    const double distance = space_.goalDistance(nodes[current].state);
    const auto part = nodes[current].firstGoalPlan;
    if (std::int64_t la = towardGoals ? lookahead(current, part) : -1; la >= 0) {
      space_.evaluate(la);
      if (usable(la) &&
          (nodes[la].h < nodes[current].h || space_.transition().goalReached(nodes[la].state) ||
           (space_.goalDistance(nodes[la].state) < distance - tolerance::kRounding &&
            visited.insert(nodes[la].state.hash()).second))) {
        moveTo(la, "goal lookahead");
        continue;
      }
    }
    // Then along the whole relaxed plan, when that lowers the heuristic.
    const auto whole = nodes[current].relaxedPlan;
    if (std::int64_t la = lookahead(current, whole); la >= 0) {
      space_.evaluate(la);
      if (usable(la) &&
          (nodes[la].h < nodes[current].h || space_.transition().goalReached(nodes[la].state))) {
        moveTo(la, "lookahead");
        continue;
      }
    }
    ++improvements;
    if (plannerLog().enabled(base::LogLevel::Trace)) {
      std::string line =
          base::formatted("plateau search from h %g, depth %u; relaxed plan:", nodes[current].h,
                          nodes[current].depth);
      for (const auto& r : nodes[current].relaxedPlan)
        line += std::string(" ") + (r.end ? "end " : "") + space_.task().actions[r.action].text();
      plannerLog().trace(line);
    }
    // Toward the goals, a long plateau means that the goal taken first was the wrong one:
    // give up, for the climb on the heuristic alone (which gives up only with a plateauLimit).
    std::int64_t better = plateauSearch(current);
    if (better == kStopped) return Outcome::Stopped;
    if (better == kGaveUp) {
      if (trace)
        plannerLog().debug(base::formatted("giving up the climb at a plateau at h %g, depth %u",
                                           nodes[current].h, nodes[current].depth));
      return Outcome::Exhausted;
    }
    if (better < 0) return Outcome::Exhausted;
    if (trace && improvements % 50 == 0)
      plannerLog().debug(base::formatted("hill-climbing: h %g, depth %u, %zu evaluated",
                                         nodes[better].h, nodes[better].depth,
                                         space_.stats().evaluated));
    moveTo(better, nullptr);
  }
}

}  // namespace ontoplan::planner::detail
