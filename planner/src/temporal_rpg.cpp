#include "temporal_rpg.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "mutex_groups.hpp"
#include "tolerances.hpp"

namespace ontoplan::planner::detail {

namespace {

using Op = NumExpr::Op;

std::optional<Linear> linearAt(const NumExpr& e, std::uint32_t i) {
  const auto& n = e.nodes[i];
  switch (n.op) {
    case Op::Const:
      return Linear{n.value, {}};
    case Op::Fluent:
      return Linear{0, {{n.a, 1.0}}};
    case Op::Duration:
      return std::nullopt;
    case Op::Neg: {
      auto a = linearAt(e, n.a);
      if (!a) return a;
      a->constant = -a->constant;
      for (auto& t : a->terms) t.second = -t.second;
      return a;
    }
    case Op::Add:
    case Op::Sub: {
      auto a = linearAt(e, n.a), b = linearAt(e, n.b);
      if (!a || !b) return std::nullopt;
      double s = n.op == Op::Add ? 1 : -1;
      a->constant += s * b->constant;
      for (auto [f, c] : b->terms) a->terms.emplace_back(f, s * c);
      return a;
    }
    case Op::Mul:
    case Op::Div: {
      auto a = linearAt(e, n.a), b = linearAt(e, n.b);
      if (!a || !b) return std::nullopt;
      if (n.op == Op::Div) {
        if (!b->terms.empty() || b->constant == 0) return std::nullopt;
        b->constant = 1 / b->constant;
      }
      if (!b->terms.empty()) std::swap(a, b);
      if (!b->terms.empty()) return std::nullopt;
      a->constant *= b->constant;
      for (auto& t : a->terms) t.second *= b->constant;
      return a;
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<Linear> linearize(const NumExpr& e) {
  if (e.nodes.empty()) return Linear{};
  auto l = linearAt(e, static_cast<std::uint32_t>(e.nodes.size() - 1));
  if (!l) return l;
  std::sort(l->terms.begin(), l->terms.end());
  std::vector<std::pair<FluentId, double>> merged;
  for (auto [f, c] : l->terms) {
    if (!merged.empty() && merged.back().first == f)
      merged.back().second += c;
    else
      merged.emplace_back(f, c);
  }
  l->terms = std::move(merged);
  return l;
}

TemporalRpg::TemporalRpg(const Task& task, double separation) : task_(task), eps_(separation) {
  const auto nActions = task.actions.size();
  snaps_.resize(2 * nActions);
  fluentConditions_.resize(task.fluents.size());
  constantMinDuration_.assign(nActions, std::nan(""));  // filled below, once computed
  for (std::uint32_t a = 0; a < nActions; ++a) {
    const auto& g = task.actions[a];
    Snap& s = snaps_[2 * a];
    Snap& e = snaps_[2 * a + 1];
    // The plain relaxation: a start needs its at-start conditions, an end its at-end ones and
    // the invariants (they held throughout, so by then). An invariant need not hold before the
    // start: the start gives it, or a snap at the same time does (whose own invariant this
    // start may give: two starts can support each other).
    s.plainPre = g.atStart.positive;
    s.plainNumPre = g.atStart.numeric;
    e.plainPre = g.atEnd.positive;
    e.plainPre.insert(e.plainPre.end(), g.overAll.positive.begin(), g.overAll.positive.end());
    e.plainNumPre = g.atEnd.numeric;
    e.plainNumPre.insert(e.plainNumPre.end(), g.overAll.numeric.begin(), g.overAll.numeric.end());
    // The refined one, for guidance: a start also waits for the invariants it does not give
    // itself (the light is on before the observation starts). An invariant its own start
    // gives, or whose fluents its start updates, stays with the end.
    s.pre = g.atStart.positive;
    e.pre = g.atEnd.positive;
    for (auto f : g.overAll.positive) {
      const auto& own = g.startEffects.add;
      (std::find(own.begin(), own.end(), f) == own.end() ? s.pre : e.pre).push_back(f);
    }
    s.numPre = g.atStart.numeric;
    e.numPre = g.atEnd.numeric;
    for (auto c : g.overAll.numeric) {
      bool updated = false;
      for (const auto* x : {&task.numConditions[c].lhs, &task.numConditions[c].rhs})
        for (auto f : x->fluents())
          for (const auto& n : g.startEffects.numeric) updated = updated || n.fluent == f;
      (updated ? e.numPre : s.numPre).push_back(c);
    }
    s.add = g.startEffects.add;
    s.numeric = &g.startEffects.numeric;
    e.add = g.endEffects.add;
    e.numeric = &g.endEffects.numeric;
    for (std::uint32_t k = 2 * a; k <= 2 * a + 1; ++k)
      for (auto* p : {&snaps_[k].pre, &snaps_[k].plainPre}) {
        std::sort(p->begin(), p->end());
        p->erase(std::unique(p->begin(), p->end()), p->end());
      }
    bool constant = true;
    for (const auto& [op, bound] : g.duration)
      if (!bound.isConstant()) constant = false;
    constantMinDuration_[a] = constant ? minDuration(a, {}) : std::nan("");
  }
  std::vector<char> added(task.facts.size(), 0);
  for (const auto& g : task.actions) {
    for (auto f : g.startEffects.add) added[f] = 1;
    for (auto f : g.endEffects.add) added[f] = 1;
  }
  for (const auto& tl : task.timedLiterals)
    if (tl.add) added[tl.fact] = 1;
  oneShot_.assign(nActions, 0);
  for (std::uint32_t a = 0; a < nActions; ++a) {
    const auto& g = task.actions[a];
    for (auto f : g.atStart.positive)
      if (!added[f] && g.startEffects.deletes(f)) oneShot_[a] = 1;
  }
  // Envelopes: actions whose start adds a fact that another action needs over all and whose
  // own end deletes it (a light kept on while something is observed). In the relaxation the
  // end's other effects would be available at once, so the enclosed action would seem to be
  // done by the same object that must stay busy enveloping it; the end is delayed instead,
  // so that the relaxed plan prefers other objects where they exist.
  isGoal_.assign(task.facts.size(), 0);
  for (auto f : task.goal.positive) isGoal_[f] = 1;
  threat_.assign(task.facts.size(), 0);
  againAchiever_.assign(task.facts.size(), -1);
  againTime_.assign(task.facts.size(), kInfinity);
  againCost_.assign(task.facts.size(), kInfinity);
  heldGoal_.assign(task.facts.size(), 0);
  reAdder_.assign(task.facts.size(), -1);
  envelopeDelay_.assign(nActions, 0);
  envelopeProducts_.resize(nActions);
  {
    std::vector<char> invariant(task.facts.size(), 0);
    std::vector<std::vector<std::uint32_t>> enclosedBy(task.facts.size());
    for (std::uint32_t b = 0; b < nActions; ++b)
      for (auto f : task.actions[b].overAll.positive) {
        invariant[f] = 1;
        enclosedBy[f].push_back(b);
      }
    for (std::uint32_t a = 0; a < nActions; ++a) {
      const auto& g = task.actions[a];
      bool flexible = false;
      for (const auto& [op, bound] : g.duration)
        if (op != pddl::Comparison::Equal) flexible = true;
      if (!g.durative || !flexible) continue;
      for (auto f : g.startEffects.add)
        if (invariant[f] && g.endEffects.deletes(f)) {
          envelopeDelay_[a] = kEnvelopeDelay;
          for (auto b : enclosedBy[f])
            for (auto x : task.actions[b].endEffects.add) envelopeProducts_[a].push_back(x);
        }
      std::sort(envelopeProducts_[a].begin(), envelopeProducts_[a].end());
      envelopeProducts_[a].erase(
          std::unique(envelopeProducts_[a].begin(), envelopeProducts_[a].end()),
          envelopeProducts_[a].end());
    }
  }
  {
    std::vector<std::vector<std::uint32_t>> startAdders(task.facts.size());
    for (std::uint32_t a = 0; a < nActions; ++a)
      for (auto f : task.actions[a].startEffects.add) startAdders[f].push_back(a);
    incompatible_.resize(snaps_.size());
    watchedOf_.resize(snaps_.size());
    watched_.assign(task.facts.size(), 0);
    const auto group = atMostOneGroups(task);
    auto mutex = [&](FactId x, FactId y) {
      return x != y && group[x] >= 0 && group[x] == group[y];
    };
    for (std::uint32_t b = 0; b < nActions; ++b) {
      const auto& B = task.actions[b];
      if (!B.durative) continue;
      std::vector<FactId> deleted = B.startEffects.del;
      deleted.insert(deleted.end(), B.endEffects.del.begin(), B.endEffects.del.end());
      std::sort(deleted.begin(), deleted.end());
      std::vector<FactId> needs = B.atStart.positive;
      needs.insert(needs.end(), B.overAll.positive.begin(), B.overAll.positive.end());
      for (auto p : B.overAll.positive)
        for (auto a : startAdders[p]) {
          const auto& A = task.actions[a];
          // B cannot run inside A when it deletes an invariant of A, or needs a fact that
          // cannot hold together with one.
          bool clash = false;
          for (auto i : A.overAll.positive) {
            if (std::binary_search(deleted.begin(), deleted.end(), i)) clash = true;
            for (auto q : needs)
              if (mutex(i, q)) clash = true;
          }
          // Nor when A holds a lock B needs: A's start takes away a fact that its end gives
          // back, and B needs it to start or throughout (a vehicle that is lighting is not
          // free to observe).
          for (auto q : A.startEffects.del)
            if (A.endEffects.adds(q) && std::find(needs.begin(), needs.end(), q) != needs.end())
              clash = true;
          // Nor when A's end takes p away and A cannot last as long as B must.
          if (A.endEffects.deletes(p) && maxDuration(A) < constantMinDuration_[b] + 2 * eps_)
            clash = true;
          if (!clash || a == b) continue;
          incompatible_[2 * b].push_back(a);
          if (std::find(watchedOf_[2 * b].begin(), watchedOf_[2 * b].end(), p) ==
              watchedOf_[2 * b].end())
            watchedOf_[2 * b].push_back(p);
          watched_[p] = 1;
        }
      std::sort(incompatible_[2 * b].begin(), incompatible_[2 * b].end());
    }
    achievers_.resize(task.facts.size());
    waiting_.resize(task.facts.size());
    support_.resize(snaps_.size());
    unresolved_.assign(snaps_.size(), 0);
  }
  for (std::uint32_t s = 0; s < snaps_.size(); ++s) {
    addBegin_.push_back(static_cast<std::uint32_t>(addList_.size()));
    addList_.insert(addList_.end(), snaps_[s].add.begin(), snaps_[s].add.end());
    hasNumeric_.push_back(!snaps_[s].numeric->empty());
  }
  addBegin_.push_back(static_cast<std::uint32_t>(addList_.size()));
  for (const auto& g : task.actions) durative_.push_back(g.durative);
  plainEnd_.assign(nActions, 0);
  for (std::uint32_t a = 0; a < nActions; ++a) {
    const std::uint32_t e = 2 * a + 1;
    bool plain = durative_[a] && !hasNumeric_[e] && incompatible_[e].empty();
    for (auto f : snaps_[e].add) plain = plain && !watched_[f];
    plainEnd_[a] = plain;
  }
  for (bool refined : {true, false}) {
    Wiring& w = refined ? refinedWiring_ : plainWiring_;
    std::vector<std::vector<std::uint32_t>> factUsers(task.facts.size());
    w.conditionUsers.resize(task.numConditions.size());
    for (std::uint32_t k = 0; k < snaps_.size(); ++k) {
      const auto& pre = refined ? snaps_[k].pre : snaps_[k].plainPre;
      const auto& numPre = refined ? snaps_[k].numPre : snaps_[k].plainNumPre;
      for (auto f : pre) factUsers[f].push_back(k);
      for (auto c : numPre) w.conditionUsers[c].push_back(k);
      w.initialPending.push_back(static_cast<std::uint32_t>(pre.size() + numPre.size()) +
                                 (k % 2 == 1 ? 1u : 0u));
    }
    for (const auto& users : factUsers) {
      w.factUserBegin.push_back(static_cast<std::uint32_t>(w.factUserList.size()));
      w.factUserList.insert(w.factUserList.end(), users.begin(), users.end());
    }
    w.factUserBegin.push_back(static_cast<std::uint32_t>(w.factUserList.size()));
  }
  for (std::uint32_t c = 0; c < task.numConditions.size(); ++c) {
    const auto& nc = task.numConditions[c];
    NumExpr diff = nc.lhs;
    auto offset = static_cast<std::uint32_t>(diff.nodes.size());
    for (auto n : nc.rhs.nodes) {
      if (n.op != Op::Const && n.op != Op::Fluent && n.op != Op::Duration) {
        n.a += offset;
        if (n.op != Op::Neg) n.b += offset;
      }
      diff.nodes.push_back(n);
    }
    diff.nodes.push_back(
        {Op::Sub, offset - 1, static_cast<std::uint32_t>(diff.nodes.size() - 1), 0});
    linear_.push_back(linearize(diff));
    if (linear_.back())
      for (auto [f, coef] : linear_.back()->terms)
        if (f < fluentConditions_.size()) fluentConditions_[f].push_back(c);
    bound_.push_back(boundOf(c));
  }
}

double TemporalRpg::maxDuration(const GroundAction& a) {
  double ub = kInfinity;
  for (const auto& [op, bound] : a.duration) {
    if (op != pddl::Comparison::LessEqual && op != pddl::Comparison::Less &&
        op != pddl::Comparison::Equal)
      continue;
    if (!bound.isConstant()) return kInfinity;
    ub = std::min(ub, bound.constantValue());
  }
  return ub;
}

double TemporalRpg::minDuration(std::uint32_t action, const std::vector<double>& values) const {
  if (action < constantMinDuration_.size() && !std::isnan(constantMinDuration_[action]))
    return constantMinDuration_[action];
  double lb = 0;
  for (const auto& [op, bound] : task_.actions[action].duration) {
    if (op == pddl::Comparison::LessEqual || op == pddl::Comparison::Less) continue;
    double v = planner::evaluate(bound, values);
    if (!std::isnan(v)) lb = std::max(lb, v);
  }
  return lb;
}

bool TemporalRpg::satisfied(std::uint32_t c) const {
  const auto& l = linear_[c];
  if (!l) return true;  // not linear: assumed reachable
  double mx = l->constant, mn = l->constant;
  for (auto [f, coef] : l->terms) {
    mx += coef > 0 ? coef * hi_[f] : coef * lo_[f];
    mn += coef > 0 ? coef * lo_[f] : coef * hi_[f];
  }
  if (std::isnan(mx) || std::isnan(mn)) return false;
  constexpr double tol = tolerance::kRounding;
  switch (task_.numConditions[c].op) {
    case pddl::Comparison::GreaterEqual:
      return mx >= -tol;
    case pddl::Comparison::Greater:
      return mx > tol;
    case pddl::Comparison::LessEqual:
      return mn <= tol;
    case pddl::Comparison::Less:
      return mn < -tol;
    case pddl::Comparison::Equal:
      return mn <= tol && mx >= -tol;
  }
  return false;
}

void TemporalRpg::push(double t, std::uint32_t code) {
  events_.push(t, code);
}

void TemporalRpg::fire(std::uint32_t s, double t, const std::vector<double>& values) {
  snapTime_[s] = t;
  const double cost = cheapest() ? (snapCost_[s] = snapCost(s)) : 0;
  if (s % 2 == 1 && isOpen_[s / 2]) {
    --openLeft_;
    estimate_ = std::max(estimate_, std::fmod(t, kEnvelopeDelay));
  }
  const auto F = static_cast<std::uint32_t>(task_.facts.size());
  const auto C = static_cast<std::uint32_t>(task_.numConditions.size());
  for (std::uint32_t i = addBegin_[s], e = addBegin_[s + 1]; i < e; ++i) {
    const auto f = addList_[i];
    if (threat_[f] != 0) reachAgain(f, s, t + eps_, cost);
    if (heldGoal_[f] != 0 && reAdder_[f] == -1) reAdder_[f] = s;
    if (watched_[f]) {
      auto& list = achievers_[f];
      if (list.empty()) touchedFacts_.push_back(f);
      if (list.size() < 16) list.push_back(s);
      // Starts waiting for an achiever of f they can run inside.
      auto& w = waiting_[f];
      for (std::size_t k = 0; k < w.size();) {
        std::uint32_t b = w[k];
        if (std::binary_search(incompatible_[b].begin(), incompatible_[b].end(), s / 2)) {
          ++k;
          continue;
        }
        support_[b].emplace_back(f, s);
        w[k] = w.back();
        w.pop_back();
        if (--unresolved_[b] == 0) fire(b, t + eps_, values);
      }
    }
    if (t + eps_ < factTime_[f]) {
      factTime_[f] = t + eps_;
      factAchiever_[f] = s;
      if (cheapest()) factCost_[f] = cost;
      push(t + eps_, f);
    } else if (cheapest()) {
      if (factAchiever_[f] >= 0 && cost < factCost_[f]) {
        factAchiever_[f] = s;
        factCost_[f] = cost;
      }
    } else if (achieverChoice_ == AchieverChoice::Earliest && factAchiever_[f] >= 0 &&
               t + eps_ <= factTime_[f] + tolerance::kRounding &&
               difficulty(s) < difficulty(static_cast<std::uint32_t>(factAchiever_[f]))) {
      factAchiever_[f] = s;
    }
  }
  std::uint32_t a = s / 2;
  if (s % 2 == 0 && durative_[a] && !isOpen_[a]) {
    const double end = t + std::max(eps_, minDuration(a, values)) + delay_[a];
    if (reachesNothing(a, end))
      skipped_.emplace_back(end, F + C + a);
    else
      push(end, F + C + a);
  }
  if (!hasNumeric_[s]) return;
  for (const auto& e : *snaps_[s].numeric) {
    double v = planner::evaluate(e.value, values, minDuration(s / 2, values));
    if (std::isnan(v)) continue;
    double& h = hi_[e.fluent];
    double& l = lo_[e.fluent];
    double before = values[e.fluent];
    double amount = e.kind == pddl::Effect::Kind::Increase   ? v
                    : e.kind == pddl::Effect::Kind::Decrease ? -v
                    : e.kind == pddl::Effect::Kind::Assign   ? v - before
                                                             : std::nan("");
    switch (e.kind) {
      case pddl::Effect::Kind::Increase:
        (v >= 0 ? h : l) += v;
        break;
      case pddl::Effect::Kind::Decrease:
        (v >= 0 ? l : h) -= v;
        break;
      case pddl::Effect::Kind::Assign:
        if (std::isnan(h)) h = l = v;
        h = std::max(h, v);
        l = std::min(l, v);
        break;
      default:
        h = kInfinity;
        l = -kInfinity;
        break;
    }
    if (!std::isnan(amount)) fluentContributors_[e.fluent].emplace_back(s, amount);
    for (auto c : fluentConditions_[e.fluent]) {
      if (conditionDone_[c] || conditionTime_[c] <= t + eps_ || !satisfied(c)) continue;
      conditionTime_[c] = t + eps_;
      auto& who = conditionAchievers_[c];
      who.clear();
      for (auto [f, coef] : linear_[c]->terms)
        for (auto [snap, by] : fluentContributors_[f]) who.push_back(snap);
      push(t + eps_, F + c);
    }
  }
}

double TemporalRpg::difficulty(std::uint32_t s) const {
  double sum = 0;
  auto add = [&](std::uint32_t snap) {
    for (auto f : pre(snap))
      if (factAchiever_[f] >= 0) sum += factTime_[f];
    for (auto c : numPre(snap)) sum += conditionTime_[c];
  };
  add(s);
  if (s % 2 == 1 && !isOpen_[s / 2]) add(s - 1);
  return sum;
}

double TemporalRpg::snapCost(std::uint32_t s) const {
  double sum = 1;
  for (auto f : pre(s)) sum += factCost_[f];
  if (s % 2 == 1 && !isOpen_[s / 2]) sum += snapCost_[s - 1];
  return sum;
}

bool TemporalRpg::reachesNothing(std::uint32_t a, double t) const {
  const std::uint32_t e = 2 * a + 1;
  if (!plainEnd_[a] || pending_[e] != 1) return false;
  // Its cost is known already: its conditions are reached, and its start has fired.
  const double cost = cheapest() ? snapCost(e) : 0;
  for (std::uint32_t i = addBegin_[e], n = addBegin_[e + 1]; i < n; ++i) {
    const auto f = addList_[i];
    if (threat_[f] != 0 && againAchiever_[f] == -1) return false;
    if (heldGoal_[f] != 0 && reAdder_[f] == -1) return false;
    if (t + eps_ < factTime_[f] || (cheapest() && cost < factCost_[f])) return false;
  }
  return true;
}

void TemporalRpg::settleSkipped(std::pair<double, std::uint32_t> last) {
  const auto F = static_cast<std::uint32_t>(task_.facts.size());
  const auto C = static_cast<std::uint32_t>(task_.numConditions.size());
  for (const auto& k : skipped_)
    if (k < last) snapTime_[2 * (k.second - F - C) + 1] = k.first;
  skipped_.clear();
}

void TemporalRpg::needFact(FactId f, const State& state) {
  if (state.facts.test(f) || factAchiever_[f] < 0) return;
  addToPlan(static_cast<std::uint32_t>(factAchiever_[f]), state);
}

void TemporalRpg::needGoal(FactId f, const State& state) {
  if (threat_[f] == 0) return needFact(f, state);
  if (againAchiever_[f] >= 0) addToPlan(static_cast<std::uint32_t>(againAchiever_[f]), state);
}

void goalsUndoneByOpenEnds(const Task& task, const State& state, const std::vector<char>& isGoal,
                           std::vector<char>& mark, std::vector<FactId>& out) {
  for (const auto& o : state.open) {
    const auto& end = task.actions[o.action].endEffects;
    for (auto f : end.del)
      if (isGoal[f] && mark[f] == 0 && state.facts.test(f) && !end.adds(f)) {
        mark[f] = 1;
        out.push_back(f);
      }
  }
}

void TemporalRpg::markThreatenedGoals(const State& state) {
  for (auto f : threatened_) threat_[f] = 0;
  threatened_.clear();
  goalsUndoneByOpenEnds(task_, state, isGoal_, threat_, threatened_);
  for (auto f : threatened_) {
    againAchiever_[f] = -1;
    againTime_[f] = kInfinity;
    againCost_[f] = kInfinity;
  }
}

void TemporalRpg::reachAgain(FactId f, std::int64_t s, double t, double cost) {
  if (againAchiever_[f] == -1) {
    againAchiever_[f] = s;
    againTime_[f] = t;
    againCost_[f] = cost;
    push(t, static_cast<std::uint32_t>(task_.facts.size() + task_.numConditions.size() +
                                       task_.actions.size() + f));
  } else if (cheapest() && s >= 0 && againAchiever_[f] >= 0 && cost < againCost_[f]) {
    againAchiever_[f] = s;
    againCost_[f] = cost;
  }
}

void TemporalRpg::ready(std::uint32_t s, double t, const State& state) {
  if (!refined_ || incompatible_[s].empty()) return fire(s, t, state.values);
  std::uint32_t unresolved = 0;
  for (auto p : watchedOf_[s]) {
    if (state.facts.test(p) && !heldByIncompatible(p, s, state)) continue;
    bool found = false;
    for (auto a : achievers_[p])
      if (!std::binary_search(incompatible_[s].begin(), incompatible_[s].end(), a / 2)) {
        support_[s].emplace_back(p, a);
        found = true;
        break;
      }
    if (!found) {
      ++unresolved;
      if (waiting_[p].empty()) touchedFacts_.push_back(p);
      waiting_[p].push_back(s);
    }
  }
  if (!support_[s].empty() || unresolved > 0) touchedSnaps_.push_back(s);
  if (unresolved > 0) blocked_ = true;
  unresolved_[s] = unresolved;
  if (unresolved == 0) fire(s, t, state.values);
}

bool TemporalRpg::heldByIncompatible(FactId p, std::uint32_t s, const State& state) const {
  for (const auto& o : state.open) {
    if (task_.actions[o.action].endEffects.deletes(p) &&
        std::binary_search(incompatible_[s].begin(), incompatible_[s].end(), o.action))
      return true;
  }
  return false;
}

void TemporalRpg::addToPlan(std::uint32_t s, const State& state) {
  if (inPlan_[s]) return;
  inPlan_[s] = 1;
  plan_.push_back(s);
  for (auto f : pre(s)) {
    auto it = std::find_if(support_[s].begin(), support_[s].end(),
                           [&](const auto& x) { return x.first == f; });
    if (it != support_[s].end())
      addToPlan(it->second, state);
    else
      needFact(f, state);
  }
  for (auto c : numPre(s)) needCondition(c, state);
  std::uint32_t a = s / 2;
  if (!task_.actions[a].durative) return;
  if (s % 2 == 1 && !isOpen_[a]) addToPlan(s - 1, state);
  if (s % 2 == 0) addToPlan(s + 1, state);
}

bool TemporalRpg::waitedForAnInvariant() const {
  for (std::uint32_t a = 0; a < task_.actions.size(); ++a) {
    const std::uint32_t s = 2 * a;
    if (pending_[s] == 0 || snaps_[s].pre.size() == snaps_[s].plainPre.size()) continue;
    bool startConditionsMet = true;
    for (auto f : snaps_[s].plainPre) startConditionsMet = startConditionsMet && factDone_[f];
    for (auto c : snaps_[s].plainNumPre)
      startConditionsMet = startConditionsMet && conditionDone_[c];
    if (startConditionsMet) return true;
  }
  return false;
}

RpgResult TemporalRpg::evaluate(const State& state, const std::vector<double>& factTimes,
                                const std::vector<double>& openStarts, bool firstGoalFirst,
                                unsigned goalRank, AchieverChoice achievers,
                                bool repairDeletedGoals) {
  refined_ = true;
  achieverChoice_ = achievers;
  repairGoals_ = repairDeletedGoals;
  RpgResult r = pass(state, factTimes, openStarts, firstGoalFirst, goalRank);
  // The enclosures refused (incompatible_) are guidance, not proof: where they leave the goals
  // unreachable, the plain relaxation decides (a dead end only if it is one there too).
  if (std::isinf(r.h) && (blocked_ || waitedForAnInvariant())) {
    refined_ = false;
    r = pass(state, factTimes, openStarts, firstGoalFirst, goalRank);
  }
  return r;
}

RpgResult TemporalRpg::pass(const State& state, const std::vector<double>& factTimes,
                            const std::vector<double>& openStarts, bool firstGoalFirst,
                            unsigned goalRank) {
  blocked_ = false;
  const auto F = static_cast<std::uint32_t>(task_.facts.size());
  const auto C = static_cast<std::uint32_t>(task_.numConditions.size());
  const auto S = static_cast<std::uint32_t>(snaps_.size());
  const auto A = static_cast<std::uint32_t>(task_.actions.size());
  for (auto f : touchedFacts_) {
    achievers_[f].clear();
    waiting_[f].clear();
  }
  for (auto s : touchedSnaps_) {
    support_[s].clear();
    unresolved_[s] = 0;
  }
  touchedFacts_.clear();
  touchedSnaps_.clear();
  markThreatenedGoals(state);
  for (auto f : heldGoals_) heldGoal_[f] = 0, reAdder_[f] = -1;
  heldGoals_.clear();
  if (repairGoals_)
    for (auto f : task_.goal.positive)
      if (state.facts.test(f) && threat_[f] == 0 && heldGoal_[f] == 0) {
        heldGoal_[f] = 1;
        heldGoals_.push_back(f);
      }
  // An envelope's end is delayed only while what it encloses still has goals to serve.
  delay_.assign(task_.actions.size(), 0);
  for (std::uint32_t a = 0; a < task_.actions.size(); ++a) {
    if (envelopeDelay_[a] == 0) continue;
    for (auto f : envelopeProducts_[a])
      if (isGoal_[f] && (!state.facts.test(f) || threat_[f] != 0)) {
        delay_[a] = envelopeDelay_[a];
        break;
      }
  }
  factTime_.assign(F, kInfinity);
  factAchiever_.assign(F, -1);
  if (cheapest()) {
    factCost_.assign(F, kInfinity);
    snapCost_.assign(S, kInfinity);
  }
  factDone_.assign(F, 0);
  conditionTime_.assign(C, kInfinity);
  conditionDone_.assign(C, 0);
  conditionAchievers_.resize(C);
  for (auto& a : conditionAchievers_) a.clear();
  snapTime_.assign(S, kInfinity);
  inPlan_.assign(S, 0);
  isOpen_.assign(task_.actions.size(), 0);
  hi_ = state.values;
  lo_ = state.values;
  fluentContributors_.resize(task_.fluents.size());
  for (auto& c : fluentContributors_) c.clear();
  repeats_ = 0;
  events_.clear();
  skipped_.clear();
  plan_.clear();

  const Wiring& w = refined_ ? refinedWiring_ : plainWiring_;
  pending_ = w.initialPending;
  for (FactId f = 0; f < F; ++f)
    if (state.facts.test(f)) {
      if (cheapest()) factCost_[f] = 0;
      factTime_[f] = factTimes[f];
      push(factTimes[f], f);
    }
  // Timed literals still to come add their facts at their times.
  for (std::size_t i = state.timedLiteralsDone; i < task_.timedLiterals.size(); ++i) {
    const auto& tl = task_.timedLiterals[i];
    if (tl.add && threat_[tl.fact] != 0 && tl.time < againTime_[tl.fact]) {
      againAchiever_[tl.fact] = -1;  // the earliest literal that adds it again
      reachAgain(tl.fact, -2, tl.time, 0);
    }
    if (tl.add && tl.time < factTime_[tl.fact]) {
      if (cheapest()) factCost_[tl.fact] = 0;
      factTime_[tl.fact] = tl.time;
      push(tl.time, tl.fact);
    }
  }
  for (std::uint32_t c = 0; c < C; ++c)
    if (satisfied(c)) {
      conditionTime_[c] = 0;
      push(0, F + c);
    }
  double openEnds = 0;
  openLeft_ = state.open.size();
  estimate_ = 0;
  for (std::size_t i = 0; i < state.open.size(); ++i) {
    const auto& o = state.open[i];
    isOpen_[o.action] = 1;
    double t = openStarts[i] + std::max(eps_, o.minDuration);
    openEnds = std::max(openEnds, t);
    push(t + delay_[o.action], F + C + o.action);
  }
  for (std::uint32_t s = 0; s < S; s += 2)
    if (pending_[s] == 0) ready(s, 0, state);

  std::size_t goalsLeft = task_.goal.positive.size() + task_.goal.numeric.size();
  std::vector<char> isGoalFact(F, 0), isGoalCondition(C, 0);
  for (auto f : task_.goal.positive) isGoalFact[f] = 1;
  for (auto c : task_.goal.numeric) isGoalCondition[c] = 1;
  auto release = [&](std::uint32_t s, double t) {
    if (pending_[s] > 0 && --pending_[s] == 0) ready(s, t, state);
  };
  // The last event taken, for the ends skipped (see skipped_).
  std::pair<double, std::uint32_t> last{-kInfinity, 0};
  // Runs the graph on while `more()` holds (and events are left).
  auto run = [&](auto&& more) {
    while (more()) {
      if (events_.empty()) {
        settleSkipped({kInfinity, 0});
        // Updates may be applied again and again: conditions they could meet that way hold
        // once the last of their contributors has happened.
        for (std::uint32_t c = 0; c < C; ++c) {
          if (conditionDone_[c] || conditionTime_[c] < kInfinity || !satisfiableByRepeating(c))
            continue;
          double t = 0;
          auto& who = conditionAchievers_[c];
          who.clear();
          for (auto [f, coef] : linear_[c]->terms)
            for (auto [snap, amount] : fluentContributors_[f]) {
              t = std::max(t, snapTime_[snap] + eps_);
              who.push_back(snap);
            }
          conditionTime_[c] = t;
          push(t, F + c);
        }
        if (events_.empty()) break;
      }
      last = events_.pop();
      auto [t, code] = last;
      if (code < F) {
        if (factDone_[code] || t > factTime_[code]) continue;
        factDone_[code] = 1;
        if (isGoalFact[code] && threat_[code] == 0) {
          --goalsLeft;
          estimate_ = std::max(estimate_, std::fmod(t, kEnvelopeDelay) - eps_);
        }
        for (std::uint32_t i = w.factUserBegin[code], e = w.factUserBegin[code + 1]; i < e; ++i)
          release(w.factUserList[i], t);
      } else if (code < F + C) {
        std::uint32_t c = code - F;
        if (conditionDone_[c] || t > conditionTime_[c]) continue;
        conditionDone_[c] = 1;
        if (isGoalCondition[c]) {
          --goalsLeft;
          estimate_ = std::max(estimate_, std::fmod(t, kEnvelopeDelay) - eps_);
        }
        for (auto s : w.conditionUsers[c]) release(s, t);
      } else if (code < F + C + A) {
        std::uint32_t a = code - F - C;
        std::uint32_t end = 2 * a + 1;
        release(end, t);
      } else {
        const FactId f = code - F - C - A;  // a threatened goal, added again
        if (threat_[f] != 1 || t > againTime_[f]) continue;
        threat_[f] = 2;
        --goalsLeft;
        estimate_ = std::max(estimate_, std::fmod(t, kEnvelopeDelay) - eps_);
      }
    }
    settleSkipped(last);
  };
  run([&] { return goalsLeft > 0 || openLeft_ > 0; });
  RpgResult r;
  if (goalsLeft > 0 || openLeft_ > 0) return r;
  // The goal the graph reaches first, extracted first when asked, so that its part of the
  // relaxed plan is a prefix (the order of extraction decides between achievers of equal time).
  std::size_t firstPart = 0;
  if (firstGoalFirst) {
    // Goals not yet true by the time the graph reaches them (ties in the order of the goal),
    // and their goal codes (facts, then F + numeric condition); the one of rank goalRank.
    std::vector<std::pair<double, std::size_t>> reached;
    std::vector<std::int64_t> code;
    for (auto f : task_.goal.positive)
      if (!state.facts.test(f) || threat_[f] != 0) {
        reached.emplace_back(threat_[f] != 0 ? againTime_[f] : factTime_[f], code.size());
        code.push_back(f);
      }
    for (auto c : task_.goal.numeric)
      if (!holds(task_.numConditions[c], state.values)) {
        reached.emplace_back(conditionTime_[c], code.size());
        code.push_back(std::int64_t{F} + c);
      }
    std::int64_t firstGoal = -1;
    if (!reached.empty()) {
      const auto k = std::min<std::size_t>(goalRank, reached.size() - 1);
      std::nth_element(reached.begin(), reached.begin() + static_cast<std::ptrdiff_t>(k),
                       reached.end());
      firstGoal = code[reached[k].second];
    }
    if (firstGoal >= 0 && firstGoal < F) needGoal(static_cast<FactId>(firstGoal), state);
    if (firstGoal >= F) needCondition(static_cast<std::uint32_t>(firstGoal - F), state);
    firstPart = plan_.size();
  }
  for (auto f : task_.goal.positive) needGoal(f, state);
  for (auto c : task_.goal.numeric) needCondition(c, state);
  if (repairGoals_) repairDeletedGoals(state, run);
  coverConsumption(state);
  std::size_t count = plan_.size() + repeats_;
  for (const auto& o : state.open)
    if (!inPlan_[2 * o.action + 1]) ++count;
  r.h = static_cast<double>(count);
  r.estimate = std::max(estimate_, openEnds);
  auto byRelaxedTime = [&](std::uint32_t x, std::uint32_t y) {
    return snapTime_[x] < snapTime_[y];
  };
  std::vector<std::uint32_t> order = plan_;
  std::stable_sort(order.begin(), order.end(), byRelaxedTime);
  for (auto s : order) {
    std::uint32_t a = s / 2;
    bool end = s % 2 == 1;
    if (end && !isOpen_[a]) continue;
    bool now = true;
    for (auto f : pre(s))
      if (!state.facts.test(f)) now = false;
    for (auto c : numPre(s))
      if (now) now = holds(task_.numConditions[c], state.values);
    if (now) r.helpful.push_back({a, end});
  }
  for (auto s : order) r.relaxedPlan.push_back({s / 2, s % 2 == 1});
  if (firstGoalFirst) {
    std::vector<std::uint32_t> first(plan_.begin(), plan_.begin() + firstPart);
    std::stable_sort(first.begin(), first.end(), byRelaxedTime);
    for (auto s : first) r.firstGoalPlan.push_back({s / 2, s % 2 == 1});
  }
  return r;
}

}  // namespace ontoplan::planner::detail
