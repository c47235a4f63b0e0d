#include "snap_transition.hpp"
#include "contains.hpp"
#include "tolerances.hpp"

#include <algorithm>
#include <cmath>

namespace ontoplan::planner::detail {

const Footprint Step::kNoFootprint{};

std::uint64_t Footprint::hash() const {
  HashMix h;
  for (const auto* v :
       {&reads, &changes, &touches, &invariantReads, &fluentReads, &additiveWrites, &otherWrites}) {
    h.add(v->size());
    for (auto x : *v) h.add(x);
  }
  return h.h;
}

SnapTransition::SnapTransition(const Task& task) : task_(task) {
  startAdders_.resize(task.facts.size());
  startDeleters_.resize(task.facts.size());
  for (std::uint32_t a = 0; a < task.actions.size(); ++a) {
    const auto& g = task.actions[a];
    if (!g.durative) continue;
    for (auto f : g.startEffects.add) startAdders_[f].push_back(a);
    for (auto f : g.startEffects.del) startDeleters_[f].push_back(a);
  }
  // A start can need another start at the same time only within a cycle of "its start gives
  // my invariant": the strongly connected components (Tarjan, iterative) of that graph.
  const auto n = static_cast<std::uint32_t>(task.actions.size());
  auto helpers = [&](std::uint32_t b) {
    std::vector<std::uint32_t> out;
    const auto& g = task.actions[b];
    for (auto f : g.overAll.positive)
      out.insert(out.end(), startAdders_[f].begin(), startAdders_[f].end());
    for (auto f : g.overAll.negative)
      out.insert(out.end(), startDeleters_[f].begin(), startDeleters_[f].end());
    std::erase(out, b);
    return out;
  };
  mayBePending_.assign(n, 0);
  std::vector<std::int64_t> index(n, -1), low(n, 0);
  std::vector<char> onStack(n, 0);
  std::vector<std::uint32_t> stack;
  std::int64_t next = 0;
  struct Frame {
    std::uint32_t v;
    std::vector<std::uint32_t> succ;
    std::size_t i = 0;
  };
  for (std::uint32_t root = 0; root < n; ++root) {
    if (index[root] >= 0 || !task.actions[root].durative) continue;
    std::vector<Frame> frames;
    frames.push_back({root, helpers(root)});
    index[root] = low[root] = next++;
    stack.push_back(root);
    onStack[root] = 1;
    while (!frames.empty()) {
      Frame& f = frames.back();
      if (f.i < f.succ.size()) {
        const auto w = f.succ[f.i++];
        if (index[w] < 0) {
          index[w] = low[w] = next++;
          stack.push_back(w);
          onStack[w] = 1;
          frames.push_back({w, helpers(w)});
        } else if (onStack[w]) {
          low[f.v] = std::min(low[f.v], index[w]);
        }
        continue;
      }
      const auto v = f.v;
      if (low[v] == index[v]) {
        std::vector<std::uint32_t> component;
        std::uint32_t w = 0;
        do {
          w = stack.back();
          stack.pop_back();
          onStack[w] = 0;
          component.push_back(w);
        } while (w != v);
        if (component.size() > 1)
          for (auto w : component) mayBePending_[w] = 1;
      }
      frames.pop_back();
      if (!frames.empty()) low[frames.back().v] = std::min(low[frames.back().v], low[v]);
    }
  }
}

bool SnapTransition::standsAlone(const GroundAction& c, const State& s) const {
  for (auto f : c.overAll.positive)
    if (!c.startEffects.adds(f) && (!s.facts.test(f) || c.startEffects.deletes(f))) return false;
  for (auto f : c.overAll.negative)
    if (!c.startEffects.deletes(f) && (s.facts.test(f) || c.startEffects.adds(f))) return false;
  return true;
}

bool SnapTransition::givenAtOnce(std::uint32_t id, const State& before, const State& after) const {
  if (!mayBePending_[id]) return false;
  const auto& a = task_.actions[id];
  // A start that could start now but not alone (its own invariant needs this one): with it,
  // the two form a happening no order of them forms. One that stands alone is simply put
  // first in the sequence, at the same time.
  auto helper = [&](const std::vector<std::uint32_t>& starts) {
    for (auto c : starts) {
      const auto& g = task_.actions[c];
      if (c != id && holds(g.atStart, before) && !standsAlone(g, before)) return true;
    }
    return false;
  };
  for (auto f : a.overAll.positive)
    if (!after.facts.test(f) && !helper(startAdders_[f])) return false;
  for (auto f : a.overAll.negative)
    if (after.facts.test(f) && !helper(startDeleters_[f])) return false;
  for (auto c : a.overAll.numeric)
    if (!planner::holds(task_.numConditions[c], after.values)) return false;
  return true;
}

bool SnapTransition::holds(const ConditionSet& c, const State& s) const {
  for (auto f : c.positive)
    if (!s.facts.test(f)) return false;
  for (auto f : c.negative)
    if (s.facts.test(f)) return false;
  for (auto i : c.numeric)
    if (!planner::holds(task_.numConditions[i], s.values)) return false;
  return true;
}

bool SnapTransition::goalReached(const State& s) const {
  return s.open.empty() && s.timedLiteralsDone == task_.timedLiterals.size() &&
         holds(task_.goal, s);
}

void SnapTransition::noteReads(const ConditionSet& c, Footprint& fp) const {
  for (auto f : c.positive) addUnique(fp.reads, f);
  for (auto f : c.negative) addUnique(fp.reads, f);
  for (auto i : c.numeric) {
    for (auto f : task_.numConditions[i].lhs.fluents()) addUnique(fp.fluentReads, f);
    for (auto f : task_.numConditions[i].rhs.fluents()) addUnique(fp.fluentReads, f);
  }
}

void SnapTransition::applyEffects(const EffectSet& e, const State& before, State& after,
                                  Footprint& fp, double duration) const {
  for (auto f : e.del) {
    if (after.facts.test(f)) {
      after.facts.reset(f);
      addUnique(fp.changes, f);
    } else {
      addUnique(fp.reads, f);
      addUnique(fp.touches, f);
    }
  }
  for (auto f : e.add) {
    if (!after.facts.test(f)) {
      after.facts.set(f);
      addUnique(fp.changes, f);
    } else {
      addUnique(fp.reads, f);
      addUnique(fp.touches, f);
    }
  }
  for (const auto& n : e.numeric) {
    double v = evaluate(n.value, before.values, duration);
    for (auto f : n.value.fluents()) addUnique(fp.fluentReads, f);
    double& x = after.values[n.fluent];
    switch (n.kind) {
      case pddl::Effect::Kind::Assign:
        x = v;
        break;
      case pddl::Effect::Kind::Increase:
        x += v;
        break;
      case pddl::Effect::Kind::Decrease:
        x -= v;
        break;
      case pddl::Effect::Kind::ScaleUp:
        x *= v;
        break;
      case pddl::Effect::Kind::ScaleDown:
        x = v == 0 ? std::nan("") : x / v;
        break;
      default:
        break;
    }
    addUnique(n.isAdditive() ? fp.additiveWrites : fp.otherWrites, n.fluent);
  }
  // A fact both read and changed is changed.
  auto changed = [&](FactId f) { return contains(fp.changes, f); };
  std::erase_if(fp.reads, changed);
  std::erase_if(fp.touches, changed);
}

void SnapTransition::noteInvariantReads(const ConditionSet& snapConditions,
                                        const ConditionSet& overAll, Footprint& fp) const {
  for (const auto* list : {&overAll.positive, &overAll.negative})
    for (auto f : *list)
      if (contains(fp.reads, f) && !contains(fp.touches, f) &&
          !contains(snapConditions.positive, f) && !contains(snapConditions.negative, f))
        addUnique(fp.invariantReads, f);
}

bool SnapTransition::apply(const State& state, StepKind kind, std::uint32_t id, std::uint32_t depth,
                           State& out, Step& step) const {
  step = Step{};
  step.kind = kind;
  out = state;
  Footprint& fp = scratch_;
  for (auto* v : {&fp.reads, &fp.changes, &fp.touches, &fp.invariantReads, &fp.fluentReads,
                  &fp.additiveWrites, &fp.otherWrites})
    v->clear();
  switch (kind) {
    case StepKind::Start: {
      const auto& a = task_.actions[id];
      for (const auto& o : state.open)
        if (o.action == id) return false;  // no self-overlap
      if (!holds(a.atStart, state)) return false;
      double lb = 0, ub = kInfinity;
      for (const auto& [op, bound] : a.duration) {
        double v = evaluate(bound, state.values);
        if (std::isnan(v)) return false;
        for (auto f : bound.fluents()) addUnique(fp.fluentReads, f);
        if (op == pddl::Comparison::Equal || op == pddl::Comparison::GreaterEqual ||
            op == pddl::Comparison::Greater)
          lb = std::max(lb, v);
        if (op == pddl::Comparison::Equal || op == pddl::Comparison::LessEqual ||
            op == pddl::Comparison::Less)
          ub = std::min(ub, v);
      }
      if (lb > ub + tolerance::kRounding || ub <= 0)
        return false;  // a durative action lasts a positive time
      step.action = id;
      noteReads(a.atStart, fp);
      noteReads(a.overAll, fp);
      applyEffects(a.startEffects, state, out, fp, lb);
      noteInvariantReads(a.atStart, a.overAll, fp);
      const bool pending = !holds(a.overAll, out);
      if (pending && !givenAtOnce(id, state, out)) return false;
      out.open.push_back({id, depth, lb, ub, pending});
      break;
    }
    case StepKind::End: {
      if (state.groupAnchor != kNoGroup) return false;  // only starts join the happening
      const OpenAction o = state.open[id];
      const auto& a = task_.actions[o.action];
      if (!holds(a.atEnd, state)) return false;
      step.action = o.action;
      step.startStep = o.startStep;
      step.minDuration = o.minDuration;
      step.maxDuration = o.maxDuration;
      noteReads(a.atEnd, fp);
      noteReads(a.overAll, fp);
      out.open.erase(out.open.begin() + id);
      applyEffects(a.endEffects, state, out, fp, o.minDuration);
      noteInvariantReads(a.atEnd, a.overAll, fp);
      break;
    }
    case StepKind::Instant: {
      if (state.groupAnchor != kNoGroup) return false;
      const auto& a = task_.actions[id];
      if (!holds(a.atStart, state)) return false;
      step.action = id;
      noteReads(a.atStart, fp);
      applyEffects(a.startEffects, state, out, fp, 0);
      break;
    }
    case StepKind::TimedLiteral: {
      if (state.groupAnchor != kNoGroup) return false;
      const auto& tl = task_.timedLiterals[id];
      step.action = id;
      EffectSet e;
      (tl.add ? e.add : e.del).push_back(tl.fact);
      applyEffects(e, state, out, fp, 0);
      out.timedLiteralsDone = id + 1;
      break;
    }
  }
  bool anyPending = false;
  for (auto& o : out.open) {
    if (holds(task_.actions[o.action].overAll, out)) {
      o.pending = false;
    } else if (!o.pending) {
      return false;
    } else {
      anyPending = true;
    }
  }
  out.groupAnchor = !anyPending                     ? kNoGroup
                    : state.groupAnchor != kNoGroup ? state.groupAnchor
                                                    : depth;
  step.footprint = intern(fp);
  return true;
}

std::shared_ptr<const Footprint> SnapTransition::intern(const Footprint& f) const {
  auto& same = footprints_[f.hash()];
  for (const auto& known : same)
    if (*known == f) return known;
  return same.emplace_back(std::make_shared<const Footprint>(f));
}

}  // namespace ontoplan::planner::detail
