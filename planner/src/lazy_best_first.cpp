// Lazy greedy best-first search with preferred snaps; the anytime search after a first plan.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <queue>
#include <unordered_map>

#include "search.hpp"
#include "tolerances.hpp"

namespace ontoplan::planner::detail {

Search::Outcome Search::lazyBestFirst(bool anytime, bool exact, std::size_t slice) {
  keepOnlyTheRoot();
  const std::size_t generatedBefore = result_.stats.generated;
  // Lazy greedy search as in Fast Downward: an open entry is a parent and a snap, valued by the
  // parent's heuristic; the child is made and evaluated only when taken. Two open lists: every
  // snap, and the snaps the parent's relaxed plan starts with (preferred), taken more often
  // while they make progress.
  struct Entry {
    double h, makespan;
    std::uint64_t seq;
    std::int64_t parent;
    Candidate snap;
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
  double bestH = nodes_[0].h;
  best.emplace(nodes_[0].state.hash(), 0);
  auto expand = [&](std::int64_t u) {
    ++result_.stats.expanded;
    prepareExpansion(u);
    const Node& n = nodes_[u];
    for (auto c : candidates(u, false)) {
      // The child is made to know whether it is possible and its makespan (the tie-break),
      // then dropped: it is made again if its entry is taken.
      Node kid;
      if (!makeChild(u, c.kind, c.id, kid)) continue;
      ++result_.stats.generated;
      if (kid.makespan >= bound_ - tolerance::kBoundMargin) continue;
      bytes_ += 2 * sizeof(Entry);
      bool isPreferred = c.kind == StepKind::End;
      if (c.kind == StepKind::Start || c.kind == StepKind::Instant)
        for (const auto& hs : n.helpful)
          if (!hs.end && hs.action == c.id) isPreferred = true;
      all.push({n.h, kid.makespan, seq++, u, c});
      if (isPreferred) preferred.push({n.h, kid.makespan, seq++, u, c});
    }
    nodes_[u].helpful.clear();
    nodes_[u].helpful.shrink_to_fit();
  };
  expand(0);
  while (!all.empty() || !preferred.empty()) {
    if (stop()) return Outcome::Stopped;
    if (slice > 0 && result_.stats.generated - generatedBefore >= slice) return Outcome::Paused;
    ++pops;
    bool fromPreferred = !preferred.empty() && (boost > 0 || all.empty() || pops % 2 == 0);
    Queue& q = fromPreferred ? preferred : all;
    Entry top = q.top();
    q.pop();
    if (fromPreferred && boost > 0) --boost;
    if (nodes_[top.parent].makespan >= bound_ - tolerance::kBoundMargin) continue;
    if (top.makespan >= bound_ - tolerance::kBoundMargin) continue;
    prepareExpansion(top.parent);
    Node kid;
    if (!makeChild(top.parent, top.snap.kind, top.snap.id, kid)) continue;
    auto h = kid.state.hash();
    std::int64_t same = -1;
    bool dominated = false;
    for (auto [it, end] = best.equal_range(h); it != end; ++it)
      if (nodes_[it->second].state.sameAs(kid.state)) {
        same = it->second;
        dominated = nodes_[same].makespan <= kid.makespan + tolerance::kRounding;
      }
    // Merging states whose futures may differ (actions open with a longest duration, timed
    // literals to come: see State::timeIndependent) loses completeness: an exact search does
    // not, and any other remembers that it did (its exhaustion then proves nothing).
    if (dominated && !kid.state.timeIndependent(task_.timedLiterals.size())) {
      if (!exact)
        mergedTimedStates_ = true;
      else
        dominated = kid.state.open.empty() && frontierDominates(same, kid);
    }
    if (dominated) continue;
    std::int64_t k = store(std::move(kid));
    if (same >= 0) {
      for (auto [it, end] = best.equal_range(h); it != end; ++it)
        if (it->second == same) it->second = k;
    } else {
      best.emplace(h, k);
    }
    evaluate(k);
    const Node& n = nodes_[k];
    if (std::isinf(n.h) || n.estimate >= bound_ - tolerance::kBoundMargin) continue;
    if (n.h < bestH) {
      bestH = n.h;
      boost += 1000;
    }
    if (transition_.goalReached(n.state)) {
      if (accept(k) && !anytime) return Outcome::Found;
      continue;
    }
    expand(k);
  }
  return Outcome::Exhausted;
}

}  // namespace ontoplan::planner::detail
