#include "search_space.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <queue>

#include "compression.hpp"
#include "tolerances.hpp"

namespace ontoplan::planner::detail {

std::uint64_t State::hash() const {
  HashMix h;
  for (auto w : facts.words) h.add(w);
  for (double v : values) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    h.add(bits);
  }
  std::vector<std::uint32_t> ids;
  for (const auto& o : open) ids.push_back(o.action);
  std::sort(ids.begin(), ids.end());
  for (auto a : ids) h.add(a + 1);
  h.add(timedLiteralsDone);
  return h.h;
}

bool State::timeIndependent(std::size_t timedLiterals) const {
  if (timedLiteralsDone < timedLiterals || groupAnchor != kNoGroup) return false;
  for (const auto& o : open)
    if (o.maxDuration < kInfinity) return false;
  return true;
}

bool State::sameAs(const State& o) const {
  if (groupAnchor != kNoGroup || o.groupAnchor != kNoGroup) return false;
  if (!(facts == o.facts) || timedLiteralsDone != o.timedLiteralsDone ||
      open.size() != o.open.size() || values.size() != o.values.size())
    return false;
  if (!values.empty() && std::memcmp(values.data(), o.values.data(), values.size() * 8) != 0)
    return false;
  std::vector<std::uint32_t> a, b;
  for (const auto& x : open) a.push_back(x.action);
  for (const auto& x : o.open) b.push_back(x.action);
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  return a == b;
}

SearchSpace::SearchSpace(const Task& task, const PlannerOptions& options,
                         std::chrono::steady_clock::time_point callStarted)
    : task_(task),
      options_(options),
      transition_(task),
      scheduler_(task, options.separation),
      rpg_(task, options.separation),
      stopCheck_(options.stop, callStarted) {
  std::vector<std::size_t> uses(task.facts.size(), 0);
  for (const auto& a : task.actions)
    for (auto f : a.atStart.positive) ++uses[f];
  startsByAnchor_.resize(task.facts.size());
  for (std::uint32_t a = 0; a < task.actions.size(); ++a) {
    const auto& pre = task.actions[a].atStart.positive;
    if (pre.empty()) {
      unanchored_.push_back(a);
      continue;
    }
    FactId anchor = *std::min_element(pre.begin(), pre.end(),
                                      [&](FactId x, FactId y) { return uses[x] < uses[y]; });
    startsByAnchor_[anchor].push_back(a);
  }
  if (options.compressSafeActions) {
    auto sets = compressionSafeSets(task);
    compressible_ = std::move(sets.asPopf);
    losesNoPlan_ = std::move(sets.losesNoPlan);
    if (plannerLog().enabled(base::LogLevel::Debug))
      plannerLog().debug(base::formatted(
          "%zu of %zu ground actions compression-safe (%zu as POPF's analysis has it)",
          static_cast<std::size_t>(std::count(losesNoPlan_.begin(), losesNoPlan_.end(), 1)),
          task.actions.size(),
          static_cast<std::size_t>(std::count(compressible_.begin(), compressible_.end(), 1))));
  }
  compress_ = options.compressSafeActions;
  compressible_.resize(task.actions.size(), 0);
  losesNoPlan_.resize(task.actions.size(), 0);
  goalOrder_ = GoalOrderDeadEnds(task, compressible_);
  if (plannerLog().enabled(base::LogLevel::Debug))
    plannerLog().debug(base::formatted("goal order: %zu goals nothing deletes, %s",
                                       goalOrder_.goals().size(),
                                       goalOrder_.active() ? "checked" : "nothing to check"));
  factTimes_.assign(task.facts.size(), 0);
  factStamp_.assign(task.facts.size(), 0);
  for (auto c : task.goal.numeric)
    initialGoalGaps_.push_back(goalGap(task.numConditions[c], task.initialValues));
  isGoal_.assign(task.facts.size(), 0);
  for (auto f : task.goal.positive) isGoal_[f] = 1;
  undoneMark_.assign(task.facts.size(), 0);
}

bool SearchSpace::stop() {
  if (!stopCheck_.reached(stats_.generated, bytes_)) return false;
  stopStatus_ = stopCheck_.status();
  stoppedBy_ = stopStatus_;
  stopReason_ = stopCheck_.reason();
  return true;
}

void SearchSpace::timesOf(std::int64_t i, std::vector<double>& out) const {
  const Node& n = nodes_[i];
  if (i == expandedNode_) {
    out = expandedTimes_;
    return;
  }
  if (n.parent >= 0 && n.parent == expandedNode_) {
    out = expandedTimes_;
  } else if (n.parent >= 0 && expandedNode_ >= 0 && nodes_[n.parent].parent == expandedNode_) {
    // The end of a compression-safe action, its start a child of the node being expanded.
    out = expandedTimes_;
    out.resize(n.depth);
    for (auto [step, t] : nodes_[n.parent].timeChanges) out[step] = t;
  } else {
    std::vector<std::int64_t> chain;
    for (std::int64_t k = n.parent; k >= 0 && nodes_[k].depth > 0; k = nodes_[k].parent)
      chain.push_back(k);
    out.assign(n.depth, 0);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it)
      for (auto [step, t] : nodes_[*it].timeChanges) out[step] = t;
  }
  out.resize(n.depth);
  for (auto [step, t] : n.timeChanges) out[step] = t;
}

std::size_t SearchSpace::nodeBytes(const Node& n) {
  return sizeof(Node) + n.state.facts.words.size() * 8 + n.state.values.size() * 8 +
         n.state.open.size() * sizeof(OpenAction) + n.timeChanges.size() * 16 +
         (n.step.after.size() + n.step.beforeEndOf.size()) * 16 + 64;
}

bool SearchSpace::tightenCompression() {
  if (compressible_ == losesNoPlan_) return false;
  compressible_ = losesNoPlan_;
  goalOrder_ = GoalOrderDeadEnds(task_, compressible_);
  keepOnlyTheRoot();
  evaluate(0);
  return true;
}

void SearchSpace::keepOnlyTheRoot() {
  nodes_.resize(1);
  expandedNode_ = -1;
  bytes_ = 0;
}

std::int64_t SearchSpace::store(Node&& n) {
  if (!n.via) return storeOne(std::move(n), expandedTimes_);
  Node start = std::move(*n.via);
  n.via.reset();
  const std::vector<double> startTimes = start.times;
  n.parent = storeOne(std::move(start), expandedTimes_);
  return storeOne(std::move(n), startTimes);
}

std::int64_t SearchSpace::storeOne(Node&& n, const std::vector<double>& parentTimes) {
  if (n.depth > 0) {
    n.timeChanges.clear();
    for (std::uint32_t k = 0; k + 1 < n.depth; ++k)
      if (n.times[k] != parentTimes[k]) n.timeChanges.emplace_back(k, n.times[k]);
    n.timeChanges.emplace_back(n.depth - 1, n.times.back());
    std::vector<double>().swap(n.times);
  }
  bytes_ += nodeBytes(n);
  stats_.peakMemoryMB = std::max(stats_.peakMemoryMB, stopCheck_.bytes(bytes_) / (1024 * 1024));
  nodes_.push_back(std::move(n));
  return static_cast<std::int64_t>(nodes_.size() - 1);
}

void SearchSpace::evaluate(std::int64_t i) {
  Node& n = nodes_[i];
  ++stats_.evaluated;
  if (goalOrder_.active() && goalOrder_.provesDeadEnd(n.state, compress_)) {
    ++stats_.goalOrderDeadEnds;
    n.h = kInfinity;
    n.estimate = kInfinity;
    n.helpful.clear();
    n.relaxedPlan.clear();
    n.firstGoalPlan.clear();
    return;
  }
  timesOf(i, evalTimes_);
  const auto& times = evalTimes_;
  ++stamp_;
  for (std::int64_t k = i; k >= 0 && nodes_[k].depth > 0; k = nodes_[k].parent) {
    const Node& a = nodes_[k];
    for (auto f : a.step.changes()) {
      if (factStamp_[f] == stamp_) continue;
      factStamp_[f] = stamp_;
      factTimes_[f] = times[a.depth - 1] + options_.separation;
    }
  }
  for (FactId f = 0; f < task_.facts.size(); ++f)
    if (factStamp_[f] != stamp_) factTimes_[f] = 0;
  std::vector<double> openStarts;
  for (const auto& o : n.state.open) openStarts.push_back(times[o.startStep]);
  // Restarts toward the goals take, now and then, the second or third goal the graph reaches
  // instead of the first (drawn from the restart's seed and the depth: deterministic).
  unsigned rank = 0;
  if (mode_.restartSeed > 0) {
    const std::uint64_t x = restartDraw(mode_.restartSeed, n.depth);
    rank = x % 6 < 4 ? 0 : static_cast<unsigned>(x % 6) - 3;
  }
  RpgResult r = rpg_.evaluate(n.state, factTimes_, openStarts, mode_.towardGoals, rank,
                              mode_.achievers, options_.repairDeletedGoals);
  std::size_t tilsLeft = task_.timedLiterals.size() - n.state.timedLiteralsDone;
  n.h = r.h + static_cast<double>(tilsLeft);
  n.estimate = std::max(n.makespan, r.estimate);
  if (tilsLeft > 0) n.estimate = std::max(n.estimate, task_.timedLiterals.back().time);
  n.helpful = std::move(r.helpful);
  if (mode_.keepRelaxedPlans) {
    n.relaxedPlan = std::move(r.relaxedPlan);
    n.firstGoalPlan = std::move(r.firstGoalPlan);
  }
}

bool SearchSpace::makeChild(std::int64_t parent, StepKind kind, std::uint32_t id, Node& child) {
  const Node& p = nodes_[parent];
  child.parent = parent;
  child.depth = p.depth + 1;
  child.via.reset();
  if (!transition_.apply(p.state, kind, id, p.depth, child.state, child.step)) return false;
  if (!scheduler_.schedule(nodes_, expandedTimes_, parent, child)) return false;
  if (!compress_ || kind != StepKind::Start || !compressible_[id]) return true;
  // A start let in pending (its invariant to come from a start at the same time) cannot end
  // yet: it stays a child of its own.
  if (child.state.groupAnchor != kNoGroup) return true;
  // A compression-safe action ends at once: the child is its end, made from its start
  // (placed in the nodes for the while, as the scheduler reads the chain from there). Where
  // the end cannot follow at once, the start stays the child.
  std::uint32_t k = 0;
  for (std::uint32_t i = 0; i < child.state.open.size(); ++i)
    if (child.state.open[i].action == id) k = i;
  nodes_.push_back(std::move(child));
  const auto s = static_cast<std::int64_t>(nodes_.size() - 1);
  Node end;
  end.parent = s;
  end.depth = nodes_[s].depth + 1;
  const bool ok =
      transition_.apply(nodes_[s].state, StepKind::End, k, nodes_[s].depth, end.state, end.step) &&
      scheduler_.schedule(nodes_, nodes_[s].times, s, end);
  if (!ok) {
    child = std::move(nodes_.back());
    nodes_.pop_back();
    return true;
  }
  auto start = std::make_shared<Node>(std::move(nodes_.back()));
  nodes_.pop_back();
  child = std::move(end);
  child.parent = parent;
  child.via = std::move(start);
  return true;
}

std::vector<SearchSpace::Candidate> SearchSpace::candidates(std::int64_t i,
                                                            bool helpfulOnly) const {
  std::vector<Candidate> out;
  const Node& n = nodes_[i];
  auto start = [&](std::uint32_t a) {
    out.push_back({task_.actions[a].durative ? StepKind::Start : StepKind::Instant, a});
  };
  std::vector<char> endListed(n.state.open.size(), 0);
  if (helpfulOnly) {
    // In the order of the relaxed plan: the snap it needs first is tried first.
    for (const auto& h : n.helpful) {
      if (!h.end) {
        start(h.action);
        continue;
      }
      for (std::uint32_t k = 0; k < n.state.open.size(); ++k)
        if (n.state.open[k].action == h.action && !endListed[k]) {
          out.push_back({StepKind::End, k});
          endListed[k] = 1;
          break;
        }
    }
  }
  for (std::uint32_t k = 0; k < n.state.open.size(); ++k)
    if (!endListed[k]) out.push_back({StepKind::End, k});
  if (n.state.timedLiteralsDone < task_.timedLiterals.size())
    out.push_back({StepKind::TimedLiteral, n.state.timedLiteralsDone});
  if (helpfulOnly) return out;
  const auto& words = n.state.facts.words;
  std::vector<std::uint32_t> actions = unanchored_;
  for (std::size_t w = 0; w < words.size(); ++w)
    for (std::uint64_t bits = words[w]; bits; bits &= bits - 1) {
      auto f = static_cast<FactId>(w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits)));
      actions.insert(actions.end(), startsByAnchor_[f].begin(), startsByAnchor_[f].end());
    }
  std::sort(actions.begin(), actions.end());
  for (auto a : actions) start(a);
  return out;
}

void SearchSpace::prepareExpansion(std::int64_t i) {
  if (expandedNode_ == i) return;
  std::vector<double> t;
  timesOf(i, t);
  expandedTimes_ = std::move(t);
  expandedNode_ = i;
}

std::vector<Node> SearchSpace::successors(std::int64_t i, bool helpfulOnly) {
  ++stats_.expanded;
  prepareExpansion(i);
  std::vector<Node> out;
  for (auto c : candidates(i, helpfulOnly)) {
    Node child;
    if (makeChild(i, c.kind, c.id, child)) {
      ++stats_.generated;
      out.push_back(std::move(child));
    }
  }
  return out;
}

void SearchSpace::begin() {
  started_ = std::chrono::steady_clock::now();
  Node root;
  root.state = initialState(task_);
  store(std::move(root));
  evaluate(0);
  stats_.initialHeuristic = nodes_[0].h;
}

std::int64_t SearchSpace::restorePath(const std::vector<Node>& path, std::uint32_t depth) {
  depth = std::min<std::uint32_t>(depth, static_cast<std::uint32_t>(path.size() - 1));
  nodes_.assign(path.begin(), path.begin() + depth + 1);
  expandedNode_ = -1;
  bytes_ = 0;
  for (const auto& n : nodes_) bytes_ += nodeBytes(n);
  return depth;
}

double SearchSpace::goalGap(const NumCondition& c, const std::vector<double>& values) {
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

double SearchSpace::goalDistance(const State& s) const {
  // A numeric goal counts by the part of its initial gap still open: one observation of two
  // that an inspection point needs is progress.
  double d = 0;
  for (auto f : task_.goal.positive)
    if (!s.facts.test(f)) d += 1;
  // A goal that an open end will undo is not reached yet (Cushing: ending the action that
  // gives target2 before the one that deletes it at its end is no progress).
  goalsUndoneByOpenEnds(task_, s, isGoal_, undoneMark_, undone_);
  d += static_cast<double>(undone_.size());
  for (auto f : undone_) undoneMark_[f] = 0;
  undone_.clear();
  for (std::size_t k = 0; k < task_.goal.numeric.size(); ++k) {
    const auto& nc = task_.numConditions[task_.goal.numeric[k]];
    if (holds(nc, s.values)) continue;
    const double initial = initialGoalGaps_[k], now = goalGap(nc, s.values);
    d += initial > 0 && !std::isinf(initial) && !std::isinf(now) ? std::min(1.0, now / initial)
                                                                 : 1.0;
  }
  return d;
}

bool SearchSpace::goalUndoneByAnotherEnd(const State& s, FactId f, std::size_t self) const {
  if (!isGoal_[f]) return false;
  for (std::size_t i = 0; i < s.open.size(); ++i) {
    if (i == self) continue;
    if (task_.actions[s.open[i].action].endEffects.undoes(f)) return true;
  }
  return false;
}

SearchSpace::Frontier SearchSpace::frontierOf(std::int64_t parent, const Step& last,
                                              const std::vector<double>& times,
                                              const Node* via) const {
  constexpr double kNever = -kInfinity;
  Frontier f{std::vector<double>(task_.facts.size(), kNever),
             std::vector<double>(task_.facts.size(), kNever),
             std::vector<double>(task_.fluents.size(), kNever),
             std::vector<double>(task_.fluents.size(), kNever),
             std::vector<double>(task_.actions.size(), kNever)};
  // Newest first: the first change met is the last one; reads count until it.
  std::vector<char> changed(task_.facts.size(), 0), written(task_.fluents.size(), 0);
  auto visit = [&](const Step& s, double t) {
    for (auto x : s.changes())
      if (!changed[x]) {
        changed[x] = 1;
        f.factChange[x] = t;
      }
    for (auto x : s.reads())
      if (!changed[x]) f.factRead[x] = std::max(f.factRead[x], t);
    for (auto x : s.otherWrites())
      if (!written[x]) {
        written[x] = 1;
        f.fluentWrite[x] = t;
      }
    for (auto x : s.additiveWrites())
      if (!written[x]) f.fluentWrite[x] = std::max(f.fluentWrite[x], t);
    for (auto x : s.fluentReads())
      if (!written[x]) f.fluentRead[x] = std::max(f.fluentRead[x], t);
    if (s.kind == StepKind::End) f.actionEnd[s.action] = std::max(f.actionEnd[s.action], t);
  };
  visit(last, times.back());
  if (via) visit(via->step, times[via->depth - 1]);
  for (std::int64_t k = parent; k >= 0 && nodes_[k].depth > 0; k = nodes_[k].parent)
    visit(nodes_[k].step, times[nodes_[k].depth - 1]);
  return f;
}

bool SearchSpace::frontierDominates(std::int64_t a, const Node& kid) {
  const Node& n = nodes_[a];
  if (!n.state.open.empty()) return false;
  if (n.depth == 0) return true;  // no step yet: no bound on any later one
  std::vector<double> times;
  timesOf(a, times);
  const Frontier fa = frontierOf(n.parent, n.step, times);
  const Frontier fk = frontierOf(kid.parent, kid.step, kid.times, kid.via.get());
  auto noLater = [](const std::vector<double>& x, const std::vector<double>& y) {
    for (std::size_t i = 0; i < x.size(); ++i)
      if (x[i] > y[i] + tolerance::kRounding) return false;
    return true;
  };
  return noLater(fa.factChange, fk.factChange) && noLater(fa.factRead, fk.factRead) &&
         noLater(fa.fluentWrite, fk.fluentWrite) && noLater(fa.fluentRead, fk.fluentRead) &&
         noLater(fa.actionEnd, fk.actionEnd);
}

}  // namespace ontoplan::planner::detail
