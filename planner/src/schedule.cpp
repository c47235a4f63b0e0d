#include "schedule.hpp"
#include "contains.hpp"
#include "tolerances.hpp"

#include <algorithm>

namespace ontoplan::planner::detail {

Scheduler::Scheduler(const Task& task, double separation) : task_(task), eps_(separation) {
  ends_.resize(task.actions.size());
  for (std::size_t a = 0; a < task.actions.size(); ++a) {
    const auto& g = task.actions[a];
    auto& e = ends_[a];
    // The end snap reads its at-end conditions; the invariant is no part of it (PDDL2.1:
    // it holds on the open interval), and nothing may change it while the action is open.
    e.reads = g.atEnd.positive;
    e.reads.insert(e.reads.end(), g.atEnd.negative.begin(), g.atEnd.negative.end());
    for (auto i : g.atEnd.numeric)
      for (const auto* x : {&task.numConditions[i].lhs, &task.numConditions[i].rhs})
        for (auto f : x->fluents()) e.fluentReads.push_back(f);
    e.effects = g.endEffects.add;
    e.effects.insert(e.effects.end(), g.endEffects.del.begin(), g.endEffects.del.end());
    for (const auto& n : g.endEffects.numeric) {
      (n.isAdditive() ? e.additiveWrites : e.fluentWrites).push_back(n.fluent);
      for (auto f : n.value.fluents()) e.fluentReads.push_back(f);
    }
    e.adds = g.endEffects.add;
    e.deletes = g.endEffects.del;
    e.invariants = g.overAll.positive;
    e.negativeInvariants = g.overAll.negative;
    for (auto* v :
         {&e.reads, &e.effects, &e.adds, &e.deletes, &e.invariants, &e.negativeInvariants})
      std::sort(v->begin(), v->end());
    for (auto* v : {&e.fluentReads, &e.fluentWrites, &e.additiveWrites})
      std::sort(v->begin(), v->end());
  }
}

bool Scheduler::precedesEndOf(const Step& s, std::uint32_t action) const {
  const auto& e = ends_[action];
  auto in = [](const std::vector<std::uint32_t>& sorted, std::uint32_t x) {
    return std::binary_search(sorted.begin(), sorted.end(), x);
  };
  for (auto f : s.changes())
    if (in(e.reads, f) || in(e.effects, f)) return true;
  for (auto f : s.reads())
    if (in(e.effects, f)) return true;
  for (auto f : s.touches())
    if (in(e.reads, f)) return true;
  // Increases and decreases commute with each other; anything else on a fluent does not.
  for (auto f : s.additiveWrites())
    if (in(e.fluentReads, f) || in(e.fluentWrites, f)) return true;
  for (auto f : s.otherWrites())
    if (in(e.fluentReads, f) || in(e.fluentWrites, f) || in(e.additiveWrites, f)) return true;
  for (auto f : s.fluentReads())
    if (in(e.fluentWrites, f) || in(e.additiveWrites, f)) return true;
  return false;
}

bool Scheduler::mustEndBefore(std::uint32_t a, std::uint32_t o) const {
  auto meet = [](const std::vector<FactId>& x, const std::vector<FactId>& y) {
    for (auto i = x.begin(), j = y.begin(); i != x.end() && j != y.end();) {
      if (*i == *j) return true;
      if (*i < *j)
        ++i;
      else
        ++j;
    }
    return false;
  };
  return meet(ends_[a].invariants, ends_[o].deletes) ||
         meet(ends_[a].negativeInvariants, ends_[o].adds);
}

void Scheduler::orderAfterDependencies(const std::deque<Node>& nodes, std::int64_t parent,
                                       Step& s) const {
  // Facts whose last change s must follow; changes of s must also follow the reads since.
  std::vector<FactId> facts = s.reads();
  facts.insert(facts.end(), s.changes().begin(), s.changes().end());
  std::vector<char> factDone(facts.size(), 0);
  std::vector<FluentId> fluents = s.fluentReads();
  for (auto* w : {&s.additiveWrites(), &s.otherWrites()})
    for (auto f : *w) addUnique(fluents, f);
  std::vector<char> fluentDone(fluents.size(), 0);
  std::size_t open = facts.size() + fluents.size() + (s.kind == StepKind::Start ? 1 : 0);
  bool selfOrdered = false;
  // This step at least `gap` after the step at `depth`: the separation where the two
  // interfere, 0 where one only achieves or ends the other's invariant (they may coincide).
  auto edge = [&](std::uint32_t depth, double gap) {
    for (auto& [from, g] : s.after)
      if (from == depth) {
        g = std::max(g, gap);
        return;
      }
    s.after.emplace_back(depth, gap);
  };
  auto plainRead = [](const Step& x, FactId f) {
    return contains(x.reads(), f) && !contains(x.invariantReads(), f);
  };
  // Whether f is a condition of the snap x (its own or its action's invariant), not only the
  // fact an effect of it leaves as it was.
  auto isCondition = [&](const Step& x, FactId f) {
    if (x.kind == StepKind::TimedLiteral) return false;
    const auto& a = task_.actions[x.action];
    const auto in = [f](const std::vector<FactId>& v) { return contains(v, f); };
    const auto& own = x.kind == StepKind::End ? a.atEnd : a.atStart;
    if (in(own.positive) || in(own.negative)) return true;
    return x.kind != StepKind::Instant && (in(a.overAll.positive) || in(a.overAll.negative));
  };
  for (std::int64_t n = parent; n >= 0 && open > 0; n = nodes[n].parent) {
    const Node& node = nodes[n];
    if (node.depth == 0) break;
    const Step& j = node.step;
    const std::uint32_t depth = node.depth - 1;
    // No self-overlap: a start follows the last end of the same action.
    if (s.kind == StepKind::Start && j.kind == StepKind::End && j.action == s.action &&
        !selfOrdered) {
      edge(depth, eps_);
      selfOrdered = true;
      --open;
    }
    for (auto f : j.changes())
      for (std::size_t i = 0; i < facts.size(); ++i)
        if (!factDone[i] && facts[i] == f) {
          // An effect of s that changes nothing after j's change of f is j's effect again
          // (both add f, or both delete it): PDDL2.1 lets the two happen together, unless one
          // of them also has f as a condition (j's reads no longer list what j changed).
          const bool sameEffect =
              contains(s.touches(), f) && !isCondition(s, f) && !isCondition(j, f);
          edge(depth, contains(s.invariantReads(), f) || sameEffect ? 0.0 : eps_);
          factDone[i] = 1;
          --open;
        }
    // Since the last change of f: a change of f follows every read of it (at once where the
    // read was an invariant's), and an effect on f that changes nothing (a touch) is kept
    // apart from every other condition or touch on f, either way.
    for (auto f : j.reads()) {
      double gap = -1;
      if (contains(s.changes(), f))
        gap = contains(j.invariantReads(), f) ? 0.0 : eps_;
      else if ((contains(s.touches(), f) && plainRead(j, f)) ||
               (contains(j.touches(), f) && plainRead(s, f)))
        gap = eps_;
      if (gap < 0) continue;  // reads alone, or a touch beside an invariant: no interference
      for (std::size_t i = 0; i < facts.size(); ++i)
        if (!factDone[i] && facts[i] == f) edge(depth, gap);
    }
    for (std::size_t i = 0; i < fluents.size(); ++i) {
      if (fluentDone[i]) continue;
      FluentId f = fluents[i];
      bool sReads = contains(s.fluentReads(), f);
      bool sAdds = contains(s.additiveWrites(), f);
      bool sSets = contains(s.otherWrites(), f);
      if (contains(j.otherWrites(), f)) {
        edge(depth, eps_);
        fluentDone[i] = 1;
        --open;
        continue;
      }
      if (contains(j.additiveWrites(), f) && (sReads || sSets)) edge(depth, eps_);
      if (contains(j.fluentReads(), f) && (sAdds || sSets)) edge(depth, eps_);
    }
  }
}

bool Scheduler::schedule(const std::deque<Node>& nodes, const std::vector<double>& parentTimes,
                         std::int64_t parent, Node& child) const {
  Step& s = child.step;
  orderAfterDependencies(nodes, parent, s);
  if (s.kind == StepKind::End) {
    double ub = s.maxDuration;
    double gap = std::max(s.minDuration, std::min(eps_, ub));
    bool found = false;
    for (auto& [from, g] : s.after)
      if (from == s.startStep) {
        g = std::max(g, gap);
        found = true;
      }
    if (!found) s.after.emplace_back(s.startStep, gap);
  }
  child.times = parentTimes;
  double t = 0;
  for (auto [from, gap] : s.after) t = std::max(t, child.times[from] + gap);
  if (s.kind == StepKind::TimedLiteral) {
    double fixed = task_.timedLiterals[s.action].time;
    if (t > fixed + tolerance::kRounding) return false;
    t = fixed;
  }
  child.times.push_back(t);
  child.makespan = nodes[parent].makespan;
  if (s.kind != StepKind::TimedLiteral) child.makespan = std::max(child.makespan, t);
  // Actions still open whose end must follow this step: their end is at most their longest
  // duration after their start, so the start may have to move later (POPF keeps the future
  // end in the network; this catches the same impossibilities as soon as they arise).
  const std::uint32_t self = child.depth - 1;
  for (const auto& o : child.state.open) {
    if (o.startStep == self || o.maxDuration == kInfinity || !precedesEndOf(s, o.action)) continue;
    s.beforeEndOf.emplace_back(o.startStep, eps_ - o.maxDuration);
  }
  // A start whose own end must come before the end of an open action: its shortest
  // duration has to fit before that end.
  if (s.kind == StepKind::Start) {
    const OpenAction& mine = child.state.open.back();
    for (const auto& o : child.state.open) {
      if (o.startStep == self || o.maxDuration == kInfinity || !mustEndBefore(s.action, o.action))
        continue;
      // (its end may come with o's: o's end only ends what it needs over all)
      s.beforeEndOf.emplace_back(o.startStep, std::max(mine.minDuration, eps_) - o.maxDuration);
    }
  }
  // A start that joins a happening giving a pending invariant happens with its first start.
  if (const auto anchor = nodes[parent].state.groupAnchor; anchor != kNoGroup) {
    if (t < child.times[anchor]) t = child.times[anchor];
    child.times.back() = t;
    child.makespan = std::max(child.makespan, t);
    s.after.emplace_back(anchor, 0.0);
    s.beforeEndOf.emplace_back(anchor, 0.0);
  }
  std::vector<std::uint32_t> raisedStarts;
  if (s.kind == StepKind::End && s.maxDuration < kInfinity &&
      child.times[s.startStep] < t - s.maxDuration - tolerance::kRounding) {
    child.times[s.startStep] = t - s.maxDuration;
    raisedStarts.push_back(s.startStep);
  }
  for (auto [start, weight] : s.beforeEndOf)
    if (child.times[start] < t + weight - tolerance::kRounding) {
      child.times[start] = t + weight;
      raisedStarts.push_back(start);
    }
  for (auto start : raisedStarts)
    if (!propagate(nodes, parent, child, start)) return false;
  return true;
}

bool Scheduler::propagate(const std::deque<Node>& nodes, std::int64_t parent, Node& child,
                          std::uint32_t from) const {
  // Steps by depth, with edges out of each (orderings, and end -> start for upper bounds).
  const std::uint32_t n = child.depth;
  std::vector<const Step*> steps(n, nullptr);
  steps[n - 1] = &child.step;
  for (std::int64_t i = parent; i >= 0 && nodes[i].depth > 0; i = nodes[i].parent)
    steps[nodes[i].depth - 1] = &nodes[i].step;
  std::vector<std::vector<std::pair<std::uint32_t, double>>> out(n);
  for (std::uint32_t k = 0; k < n; ++k) {
    for (auto [j, gap] : steps[k]->after) out[j].emplace_back(k, gap);
    if (steps[k]->kind == StepKind::End && steps[k]->maxDuration < kInfinity)
      out[k].emplace_back(steps[k]->startStep, -steps[k]->maxDuration);
    for (auto [start, weight] : steps[k]->beforeEndOf) out[k].emplace_back(start, weight);
  }
  std::vector<std::uint32_t> work{from}, raised(n, 0);
  auto& times = child.times;
  while (!work.empty()) {
    std::uint32_t u = work.back();
    work.pop_back();
    for (auto [v, gap] : out[u]) {
      if (times[u] + gap <= times[v] + tolerance::kRounding) continue;
      if (v == n - 1 || steps[v]->kind == StepKind::TimedLiteral) return false;
      if (++raised[v] > n) return false;
      times[v] = times[u] + gap;
      work.push_back(v);
    }
  }
  for (std::uint32_t k = 0; k < n; ++k)
    if (steps[k]->kind != StepKind::TimedLiteral)
      child.makespan = std::max(child.makespan, times[k]);
  return true;
}

}  // namespace ontoplan::planner::detail
