// Lazy greedy best-first search with preferred snaps; the anytime search after a first plan.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <queue>
#include <unordered_map>

#include "lazy_best_first.hpp"
#include "tolerances.hpp"

namespace ontoplan::planner::detail {

Outcome LazyBestFirst::step() {
  const bool anytime = settings_.anytime, exact = settings_.exact;
  const std::size_t slice = settings_.slice;
  auto& nodes = space_.nodes();
  const auto& task = space_.task();
  space_.keepOnlyTheRoot();
  const std::size_t generatedBefore = space_.stats().generated;
  // Lazy greedy search as in Fast Downward: an open entry is a parent and a snap, valued by the
  // parent's heuristic; the child is made and evaluated only when taken. Two open lists: every
  // snap, and the snaps the parent's relaxed plan starts with (preferred), taken more often
  // while they make progress.
  struct Entry {
    double h, makespan;
    std::uint64_t seq;
    std::int64_t parent;
    SearchSpace::Candidate snap;
    bool operator>(const Entry& o) const {
      if (h != o.h) return h > o.h;
      if (makespan != o.makespan) return makespan > o.makespan;
      return seq > o.seq;
    }
  };
  using Queue = std::priority_queue<Entry, std::vector<Entry>, std::greater<>>;
  Queue all, preferred;
  std::unordered_multimap<std::uint64_t, std::int64_t> best;
  std::uint64_t seq = 0, pops = 0;
  int boost = 0;
  double bestH = nodes[0].h;
  best.emplace(nodes[0].state.hash(), 0);
  auto expand = [&](std::int64_t u) {
    space_.countExpanded();
    space_.prepareExpansion(u);
    const Node& n = nodes[u];
    for (auto c : space_.candidates(u, false)) {
      // The child is made to know whether it is possible and its makespan (the tie-break),
      // then dropped: it is made again if its entry is taken.
      Node kid;
      if (!space_.makeChild(u, c.kind, c.id, kid)) continue;
      space_.countGenerated();
      if (incumbent_.cannotBeat(kid.makespan)) continue;
      space_.addBytes(2 * sizeof(Entry));
      bool isPreferred = c.kind == StepKind::End;
      if (c.kind == StepKind::Start || c.kind == StepKind::Instant)
        for (const auto& hs : n.helpful)
          if (!hs.end && hs.action == c.id) isPreferred = true;
      all.push({n.h, kid.makespan, seq++, u, c});
      if (isPreferred) preferred.push({n.h, kid.makespan, seq++, u, c});
    }
    nodes[u].helpful.clear();
    nodes[u].helpful.shrink_to_fit();
  };
  expand(0);
  while (!all.empty() || !preferred.empty()) {
    if (space_.stop()) return Outcome::Stopped;
    if (slice > 0 && space_.stats().generated - generatedBefore >= slice) return Outcome::Paused;
    ++pops;
    bool fromPreferred = !preferred.empty() && (boost > 0 || all.empty() || pops % 2 == 0);
    Queue& q = fromPreferred ? preferred : all;
    Entry top = q.top();
    q.pop();
    if (fromPreferred && boost > 0) --boost;
    if (incumbent_.cannotBeat(nodes[top.parent].makespan)) continue;
    if (incumbent_.cannotBeat(top.makespan)) continue;
    space_.prepareExpansion(top.parent);
    Node kid;
    if (!space_.makeChild(top.parent, top.snap.kind, top.snap.id, kid)) continue;
    auto h = kid.state.hash();
    std::int64_t same = -1;
    bool dominated = false;
    for (auto [it, end] = best.equal_range(h); it != end; ++it)
      if (nodes[it->second].state.sameAs(kid.state)) {
        same = it->second;
        dominated = nodes[same].makespan <= kid.makespan + tolerance::kRounding;
      }
    // Merging states whose futures may differ (actions open with a longest duration, timed
    // literals to come: see State::timeIndependent) loses completeness: an exact search does
    // not, and any other remembers that it did (its exhaustion then proves nothing).
    if (dominated && !kid.state.timeIndependent(task.timedLiterals.size())) {
      if (!exact)
        mergedTimedStates_ = true;
      else
        dominated = kid.state.open.empty() && space_.frontierDominates(same, kid);
    }
    if (dominated) continue;
    std::int64_t k = space_.store(std::move(kid));
    if (same >= 0) {
      for (auto [it, end] = best.equal_range(h); it != end; ++it)
        if (it->second == same) it->second = k;
    } else {
      best.emplace(h, k);
    }
    space_.evaluate(k);
    const Node& n = nodes[k];
    if (std::isinf(n.h) || incumbent_.cannotBeat(n.estimate)) continue;
    if (n.h < bestH) {
      bestH = n.h;
      boost += 1000;
      if (plannerLog().enabled(base::LogLevel::Debug))
        plannerLog().debug(base::formatted("best-first: h %g at depth %u, %zu evaluated", n.h,
                                           n.depth, space_.stats().evaluated));
    }
    if (space_.transition().goalReached(n.state)) {
      if (incumbent_.accept(space_, k) && !anytime) return Outcome::Found;
      continue;
    }
    expand(k);
  }
  return Outcome::Exhausted;
}

}  // namespace ontoplan::planner::detail
