#include "schedule.hpp"

#include <algorithm>

namespace ontoplan::planner::detail {

namespace {

template <typename T>
bool contains(const std::vector<T>& v, T x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

}  // namespace

void Scheduler::orderAfterDependencies(const std::deque<Node>& nodes, std::int64_t parent,
                                       Step& s) const {
  // Facts whose last change s must follow; changes of s must also follow the reads since.
  std::vector<FactId> facts = s.reads;
  facts.insert(facts.end(), s.changes.begin(), s.changes.end());
  std::vector<char> factDone(facts.size(), 0);
  std::vector<FluentId> fluents = s.fluentReads;
  for (auto* w : {&s.additiveWrites, &s.otherWrites})
    for (auto f : *w)
      if (!contains(fluents, f)) fluents.push_back(f);
  std::vector<char> fluentDone(fluents.size(), 0);
  std::size_t open = facts.size() + fluents.size() + (s.kind == StepKind::Start ? 1 : 0);
  bool selfOrdered = false;
  auto edge = [&](std::uint32_t depth) {
    for (auto& [from, gap] : s.after)
      if (from == depth) return;
    s.after.emplace_back(depth, eps_);
  };
  for (std::int64_t n = parent; n >= 0 && open > 0; n = nodes[n].parent) {
    const Node& node = nodes[n];
    if (node.depth == 0) break;
    const Step& j = node.step;
    const std::uint32_t depth = node.depth - 1;
    // No self-overlap: a start follows the last end of the same action.
    if (s.kind == StepKind::Start && j.kind == StepKind::End && j.action == s.action &&
        !selfOrdered) {
      edge(depth);
      selfOrdered = true;
      --open;
    }
    for (auto f : j.changes)
      for (std::size_t i = 0; i < facts.size(); ++i)
        if (!factDone[i] && facts[i] == f) {
          edge(depth);
          factDone[i] = 1;
          --open;
        }
    for (auto f : j.reads)
      if (contains(s.changes, f))
        for (std::size_t i = 0; i < facts.size(); ++i)
          if (!factDone[i] && facts[i] == f) edge(depth);
    for (std::size_t i = 0; i < fluents.size(); ++i) {
      if (fluentDone[i]) continue;
      FluentId f = fluents[i];
      bool sReads = contains(s.fluentReads, f);
      bool sAdds = contains(s.additiveWrites, f);
      bool sSets = contains(s.otherWrites, f);
      if (contains(j.otherWrites, f)) {
        edge(depth);
        fluentDone[i] = 1;
        --open;
        continue;
      }
      if (contains(j.additiveWrites, f) && (sReads || sSets)) edge(depth);
      if (contains(j.fluentReads, f) && (sAdds || sSets)) edge(depth);
    }
  }
}

bool Scheduler::schedule(const std::deque<Node>& nodes, std::int64_t parent, Node& child) const {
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
  child.times = nodes[parent].times;
  double t = 0;
  for (auto [from, gap] : s.after) t = std::max(t, child.times[from] + gap);
  if (s.kind == StepKind::TimedLiteral) {
    double fixed = task_.timedLiterals[s.action].time;
    if (t > fixed + 1e-9) return false;
    t = fixed;
  }
  child.times.push_back(t);
  child.makespan = nodes[parent].makespan;
  if (s.kind != StepKind::TimedLiteral) child.makespan = std::max(child.makespan, t);
  if (s.kind == StepKind::End && s.maxDuration < kInfinity &&
      child.times[s.startStep] < t - s.maxDuration - 1e-9) {
    child.times[s.startStep] = t - s.maxDuration;
    if (!propagate(nodes, parent, child, s.startStep)) return false;
  }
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
  }
  std::vector<std::uint32_t> work{from}, raised(n, 0);
  auto& times = child.times;
  while (!work.empty()) {
    std::uint32_t u = work.back();
    work.pop_back();
    for (auto [v, gap] : out[u]) {
      if (times[u] + gap <= times[v] + 1e-9) continue;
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
