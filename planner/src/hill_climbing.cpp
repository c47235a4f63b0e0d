// Enforced hill-climbing on helpful snaps, with a lookahead along the relaxed plan and a
// best-first search out of each plateau.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <queue>
#include <tuple>
#include <unordered_map>

#include "search.hpp"

namespace ontoplan::planner::detail {

std::int64_t Search::lookahead(std::int64_t from) {
  const auto plan = nodes_[from].relaxedPlan;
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

std::int64_t Search::plateauSearch(std::int64_t current, PlateauOrder order) {
  const bool trace = std::getenv("ONTOPLAN_PLANNER_TRACE") != nullptr;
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
  seen.emplace(nodes_[current].state.hash(), current);
  while (!queue.empty()) {
    std::int64_t u = std::get<3>(queue.top());
    queue.pop();
    for (auto& kid : successors(u, true)) {
      if (stop()) return kStopped;
      auto h = kid.state.hash();
      bool dup = false;
      for (auto [it, end] = seen.equal_range(h); it != end; ++it)
        if (nodes_[it->second].state.sameAs(kid.state)) dup = true;
      if (dup) continue;
      std::int64_t k = store(std::move(kid));
      seen.emplace(h, k);
      evaluate(k);
      if (trace && std::getenv("ONTOPLAN_PLANNER_TRACE")[0] == '3')  // every child
        std::fprintf(stderr, "[planner]   from depth %u: %s%s h %g\n", nodes_[u].depth,
                     nodes_[k].step.kind == StepKind::End ? "end " : "",
                     nodes_[k].step.kind == StepKind::TimedLiteral
                         ? "timed literal"
                         : task_.actions[nodes_[k].step.action].text().c_str(),
                     nodes_[k].h);
      if (std::isinf(nodes_[k].h) || nodes_[k].estimate >= bound_ - 1e-6) continue;
      if (nodes_[k].h < nodes_[current].h || transition_.goalReached(nodes_[k].state)) return k;
      queue.emplace(nodes_[k].h, second(nodes_[k]), newest--, k);
    }
  }
  return -1;
}

Search::Outcome Search::hillClimb(PlateauOrder order) {
  std::int64_t current = 0;
  keepRelaxedPlans_ = true;
  struct Reset {
    bool& flag;
    ~Reset() { flag = false; }
  } reset{keepRelaxedPlans_};
  evaluate(0);
  std::size_t improvements = 0;
  const bool trace = std::getenv("ONTOPLAN_PLANNER_TRACE") != nullptr;
  while (true) {
    if (transition_.goalReached(nodes_[current].state)) {
      return accept(current) ? Outcome::Found : Outcome::Exhausted;
    }
    if (stop()) return Outcome::Stopped;
    // Lookahead first: jump along the relaxed plan when that improves the heuristic.
    if (std::int64_t la = lookahead(current); la >= 0) {
      evaluate(la);
      if (!std::isinf(nodes_[la].h) && nodes_[la].estimate < bound_ - 1e-6 &&
          (nodes_[la].h < nodes_[current].h || transition_.goalReached(nodes_[la].state))) {
        nodes_[current].relaxedPlan.clear();
        if (std::getenv("ONTOPLAN_PLANNER_TRACE"))
          std::fprintf(stderr, "[planner] lookahead: h %g -> %g, depth %u -> %u\n",
                       nodes_[current].h, nodes_[la].h, nodes_[current].depth, nodes_[la].depth);
        current = la;
        continue;
      }
    }
    ++improvements;
    if (trace && std::getenv("ONTOPLAN_PLANNER_TRACE")[0] == '2') {
      std::fprintf(stderr,
                   "[planner] plateau search from h %g, depth %u; relaxed plan:", nodes_[current].h,
                   nodes_[current].depth);
      for (const auto& r : nodes_[current].relaxedPlan)
        std::fprintf(stderr, " %s%s", r.end ? "end " : "", task_.actions[r.action].text().c_str());
      std::fprintf(stderr, "\n");
    }
    std::int64_t better = plateauSearch(current, order);
    if (better == kStopped) return Outcome::Stopped;
    if (better < 0) return Outcome::Exhausted;
    if (trace && improvements % 50 == 0)
      std::fprintf(stderr, "[planner] hill-climbing: h %g, depth %u, %zu evaluated\n",
                   nodes_[better].h, nodes_[better].depth, result_.stats.evaluated);
    current = better;
  }
}

}  // namespace ontoplan::planner::detail
