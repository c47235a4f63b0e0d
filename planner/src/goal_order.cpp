#include "goal_order.hpp"

#include <algorithm>

namespace ontoplan::planner::detail {

GoalOrderDeadEnds::GoalOrderDeadEnds(const Task& task, const std::vector<char>& compressible) {
  const std::size_t F = task.facts.size();
  // Facts that stay true once true: no snap deletes them without adding them again, nor does
  // a timed literal.
  std::vector<char> permanent(F, 1), timed(F, 0);
  for (const auto& a : task.actions)
    for (const auto* e : {&a.startEffects, &a.endEffects})
      for (auto f : e->del)
        if (!e->adds(f)) permanent[f] = 0;
  for (const auto& tl : task.timedLiterals) {
    timed[tl.fact] = 1;
    if (!tl.add) permanent[tl.fact] = 0;
  }
  std::vector<std::int64_t> goalIndex(F, -1);
  for (auto g : task.goal.positive)
    if (permanent[g] && !timed[g]) {
      goalIndex[g] = static_cast<std::int64_t>(goals_.size());
      goals_.push_back(g);
    }
  if (goals_.empty()) return;
  FactMutexes mutexes(task);
  auto wayOf = [&](const GroundAction& a, FactId goal, std::vector<FactId> conditions) {
    Way w;
    w.before = FactSet(goals_.size());
    for (auto p : conditions)
      for (auto f : mutexes.mutexWith(p)) {
        if (!permanent[f] || f == goal) continue;
        w.blockers.push_back(f);
        if (goalIndex[f] >= 0 && !a.startEffects.adds(f) && !a.endEffects.adds(f))
          w.before.set(static_cast<FactId>(goalIndex[f]));
      }
    std::sort(w.blockers.begin(), w.blockers.end());
    w.blockers.erase(std::unique(w.blockers.begin(), w.blockers.end()), w.blockers.end());
    active_ = active_ || !w.blockers.empty();
    return w;
  };
  auto joined = [](std::initializer_list<const std::vector<FactId>*> parts) {
    std::vector<FactId> out;
    for (const auto* p : parts) out.insert(out.end(), p->begin(), p->end());
    return out;
  };
  for (auto& w : ways_) w.resize(goals_.size());
  ending_.resize(task.actions.size());
  for (std::uint32_t i = 0; i < task.actions.size(); ++i) {
    const auto& a = task.actions[i];
    const auto all = joined({&a.atStart.positive, &a.overAll.positive, &a.atEnd.positive});
    for (auto g : a.startEffects.add)
      if (goalIndex[g] >= 0) {
        const auto k = static_cast<std::size_t>(goalIndex[g]);
        ways_[0][k].push_back(wayOf(a, g, a.atStart.positive));
        ways_[1][k].push_back(
            wayOf(a, g, a.durative && compressible[i] ? all : a.atStart.positive));
      }
    if (!a.durative) continue;
    for (auto g : a.endEffects.add)
      if (goalIndex[g] >= 0 && !a.startEffects.adds(g)) {
        const auto k = static_cast<std::size_t>(goalIndex[g]);
        ways_[0][k].push_back(wayOf(a, g, a.atEnd.positive));
        ways_[1][k].push_back(wayOf(a, g, compressible[i] ? all : a.atEnd.positive));
        ending_[i].push_back({static_cast<std::uint32_t>(k), wayOf(a, g, a.atEnd.positive)});
      }
  }
}

bool GoalOrderDeadEnds::provesDeadEnd(const State& s, bool compressed) const {
  if (!active_) return false;
  const std::size_t G = goals_.size();
  std::vector<FactId> open;  // goals not yet true (indices into goals_)
  for (FactId k = 0; k < G; ++k)
    if (!s.facts.test(goals_[k])) open.push_back(k);
  if (open.empty()) return false;
  FactSet unreached(G);
  for (auto k : open) unreached.set(k);
  // Each open goal's ways that no true fact rules out.
  std::vector<std::vector<const Way*>> ways(G);
  auto usable = [&](const Way& w) {
    return std::none_of(w.blockers.begin(), w.blockers.end(),
                        [&](FactId f) { return s.facts.test(f); });
  };
  for (auto k : open)
    for (const auto& w : ways_[compressed ? 1 : 0][k])
      if (usable(w)) ways[k].push_back(&w);
  for (const auto& o : s.open)
    for (const auto& [k, w] : ending_[o.action])
      if (unreached.test(k) && usable(w)) ways[k].push_back(&w);
  for (auto k : open)
    if (ways[k].empty()) return true;
  std::vector<FactSet> after(G, FactSet(G));
  for (;;) {
    // after[k]: the open goals that must become true after goal k (every way of k needs them
    // false), then closed transitively.
    bool someOrder = false;
    for (auto k : open) {
      auto& bits = after[k];
      bits = unreached;
      for (const Way* w : ways[k]) bits.intersectWith(w->before);
      someOrder = someOrder || bits.any();
    }
    if (!someOrder) return false;
    for (auto m : open)
      for (auto k : open)
        if (after[k].test(m)) after[k].uniteWith(after[m]);
    for (auto k : open)
      if (after[k].test(k)) return true;
    // A way of k that needs false a goal that must come before k is no way.
    bool removed = false;
    for (auto k : open) {
      auto& list = ways[k];
      const auto kept = std::remove_if(list.begin(), list.end(), [&](const Way* w) {
        for (auto m : open)
          if (w->before.test(m) && after[m].test(k)) return true;
        return false;
      });
      if (kept == list.end()) continue;
      list.erase(kept, list.end());
      removed = true;
      if (list.empty()) return true;
    }
    if (!removed) return false;
  }
}

}  // namespace ontoplan::planner::detail
