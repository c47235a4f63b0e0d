#include "search.hpp"

#include "redundant_steps.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <queue>

#include "ontoplan/pddl/validator.hpp"
#include "tolerances.hpp"

namespace ontoplan::planner::detail {

std::uint64_t State::hash() const {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](std::uint64_t x) { h ^= x + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2); };
  for (auto w : facts.words) mix(w);
  for (double v : values) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    mix(bits);
  }
  std::vector<std::uint32_t> ids;
  for (const auto& o : open) ids.push_back(o.action);
  std::sort(ids.begin(), ids.end());
  for (auto a : ids) mix(a + 1);
  mix(timedLiteralsDone);
  return h;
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

Search::Search(const Task& task, const pddl::Domain& domain, const pddl::Problem& problem,
               const PlannerOptions& options, std::chrono::steady_clock::time_point callStarted)
    : task_(task),
      domain_(domain),
      problem_(problem),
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
  factTimes_.assign(task.facts.size(), 0);
  factStamp_.assign(task.facts.size(), 0);
  for (auto c : task.goal.numeric)
    initialGoalGaps_.push_back(goalGap(task.numConditions[c], task.initialValues));
}

bool Search::stop() {
  if (!stopCheck_.reached(result_.stats.generated, bytes_)) return false;
  stopStatus_ = stopCheck_.status();
  result_.stoppedBy = stopStatus_;
  stopReason_ = stopCheck_.reason();
  return true;
}

void Search::timesOf(std::int64_t i, std::vector<double>& out) const {
  const Node& n = nodes_[i];
  if (i == expandedNode_) {
    out = expandedTimes_;
    return;
  }
  if (n.parent >= 0 && n.parent == expandedNode_) {
    out = expandedTimes_;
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

std::size_t Search::nodeBytes(const Node& n) {
  return sizeof(Node) + n.state.facts.words.size() * 8 + n.state.values.size() * 8 +
         n.state.open.size() * sizeof(OpenAction) + n.timeChanges.size() * 16 +
         (n.step.reads.size() + n.step.changes.size() + n.step.after.size() * 2) * 4 + 64;
}

void Search::keepOnlyTheRoot() {
  nodes_.resize(1);
  expandedNode_ = -1;
  bytes_ = 0;
}

std::int64_t Search::store(Node&& n) {
  if (n.depth > 0) {
    n.timeChanges.clear();
    for (std::uint32_t k = 0; k + 1 < n.depth; ++k)
      if (n.times[k] != expandedTimes_[k]) n.timeChanges.emplace_back(k, n.times[k]);
    n.timeChanges.emplace_back(n.depth - 1, n.times.back());
    std::vector<double>().swap(n.times);
  }
  bytes_ += nodeBytes(n);
  result_.stats.peakMemoryMB =
      std::max(result_.stats.peakMemoryMB, stopCheck_.bytes(bytes_) / (1024 * 1024));
  nodes_.push_back(std::move(n));
  return static_cast<std::int64_t>(nodes_.size() - 1);
}

void Search::evaluate(std::int64_t i) {
  Node& n = nodes_[i];
  ++result_.stats.evaluated;
  timesOf(i, evalTimes_);
  const auto& times = evalTimes_;
  ++stamp_;
  for (std::int64_t k = i; k >= 0 && nodes_[k].depth > 0; k = nodes_[k].parent) {
    const Node& a = nodes_[k];
    for (auto f : a.step.changes) {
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
  if (restartSeed_ > 0) {
    std::uint64_t x = restartSeed_ * 0x9e3779b97f4a7c15ull + n.depth;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    x ^= x >> 31;
    rank = x % 6 < 4 ? 0 : static_cast<unsigned>(x % 6) - 3;
  }
  RpgResult r = rpg_.evaluate(n.state, factTimes_, openStarts, towardGoals_, rank);
  std::size_t tilsLeft = task_.timedLiterals.size() - n.state.timedLiteralsDone;
  n.h = r.h + static_cast<double>(tilsLeft);
  n.estimate = std::max(n.makespan, r.estimate);
  if (tilsLeft > 0) n.estimate = std::max(n.estimate, task_.timedLiterals.back().time);
  n.helpful = std::move(r.helpful);
  if (keepRelaxedPlans_) {
    n.relaxedPlan = std::move(r.relaxedPlan);
    n.firstGoalPlan = std::move(r.firstGoalPlan);
  }
}

bool Search::makeChild(std::int64_t parent, StepKind kind, std::uint32_t id, Node& child) {
  const Node& p = nodes_[parent];
  child.parent = parent;
  child.depth = p.depth + 1;
  if (!transition_.apply(p.state, kind, id, p.depth, child.state, child.step)) return false;
  return scheduler_.schedule(nodes_, expandedTimes_, parent, child);
}

std::vector<Search::Candidate> Search::candidates(std::int64_t i, bool helpfulOnly) const {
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

void Search::prepareExpansion(std::int64_t i) {
  if (expandedNode_ == i) return;
  std::vector<double> t;
  timesOf(i, t);
  expandedTimes_ = std::move(t);
  expandedNode_ = i;
}

std::vector<Node> Search::successors(std::int64_t i, bool helpfulOnly) {
  ++result_.stats.expanded;
  prepareExpansion(i);
  std::vector<Node> out;
  for (auto c : candidates(i, helpfulOnly)) {
    Node child;
    if (makeChild(i, c.kind, c.id, child)) {
      ++result_.stats.generated;
      out.push_back(std::move(child));
    }
  }
  return out;
}

bool Search::accept(std::int64_t goal) {
  const Node& g = nodes_[goal];
  std::vector<double> times;
  timesOf(goal, times);
  std::vector<const Node*> chain(g.depth, nullptr);
  for (std::int64_t k = goal; k >= 0 && nodes_[k].depth > 0; k = nodes_[k].parent)
    chain[nodes_[k].depth - 1] = &nodes_[k];
  pddl::Plan plan;
  std::vector<std::size_t> stepOfDepth(g.depth, 0);
  for (std::uint32_t d = 0; d < g.depth; ++d) {
    const Step& s = chain[d]->step;
    if (s.kind == StepKind::TimedLiteral) continue;
    if (s.kind == StepKind::End) {
      auto& ps = plan.steps[stepOfDepth[s.startStep]];
      ps.duration = times[d] - times[s.startStep];
      continue;
    }
    const auto& a = task_.actions[s.action];
    pddl::PlanStep ps;
    ps.time = times[d];
    ps.action = a.name;
    ps.args = a.args;
    if (s.kind == StepKind::Start) ps.duration = 0;
    stepOfDepth[d] = plan.steps.size();
    if (plannerLog().enabled(base::LogLevel::Trace)) {
      std::string line =
          base::formatted("  step %u %s at %g after:", d, a.text().c_str(), times[d]);
      for (auto [from, gap] : s.after) line += base::formatted(" %u+%g", from, gap);
      plannerLog().trace(line);
    }
    plan.steps.push_back(std::move(ps));
  }
  std::stable_sort(plan.steps.begin(), plan.steps.end(),
                   [](const auto& a, const auto& b) { return a.time < b.time; });
  double metric = g.makespan;
  if (task_.metric) {
    auto values = g.state.values;
    values.push_back(g.makespan);
    metric = planner::evaluate(*task_.metric, values);
  }
  if (result_.plan && metric >= result_.metric - tolerance::kRounding) return false;
  pddl::ValidationOptions vo;
  vo.tolerance = options_.separation;
  // Times to the microsecond read better than 13.001999999999999; keep them when the plan
  // stays valid so (a duration with more decimals may not allow it).
  pddl::Plan rounded = plan;
  auto micro = [](double x) { return std::round(x * 1e6) / 1e6; };
  for (auto& ps : rounded.steps) {
    if (ps.duration) ps.duration = micro(micro(ps.time + *ps.duration) - micro(ps.time));
    ps.time = micro(ps.time);
  }
  auto check = pddl::validate(domain_, problem_, rounded, vo);
  const bool isRounded = check.valid;
  if (check.valid) {
    plan = std::move(rounded);
  } else {
    check = pddl::validate(domain_, problem_, plan, vo);
  }
  if (!check.valid) {
    if (result_.stats.invalidPlans++ == 0)
      result_.invalidPlan = check.error + "\n" + pddl::writePlan(plan);
    return false;
  }
  result_.stats.redundantSteps += detail::removeRedundantSteps(domain_, problem_, plan, vo);
  double makespan = 0;
  for (const auto& ps : plan.steps)
    makespan = std::max(makespan, ps.time + ps.duration.value_or(0));
  if (isRounded) makespan = micro(makespan);
  if (task_.metricIsTotalTime) metric = makespan;
  result_.status = PlanStatus::Solved;
  result_.plan = std::move(plan);
  result_.makespan = makespan;
  result_.metric = metric;
  ++result_.stats.plansFound;
  if (result_.stats.firstPlanSeconds < 0)
    result_.stats.firstPlanSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  if (task_.metricIsTotalTime) bound_ = g.makespan;
  incumbent_.clear();
  incumbent_.resize(g.depth + 1);
  for (std::int64_t k = goal; k >= 0; k = nodes_[k].parent) {
    Node& copy = incumbent_[nodes_[k].depth];
    copy = nodes_[k];
    copy.parent = static_cast<std::int64_t>(copy.depth) - 1;
    copy.helpful.clear();
    copy.relaxedPlan.clear();
    copy.firstGoalPlan.clear();
  }
  if (options_.onPlan) options_.onPlan(*result_.plan, result_.makespan, result_.metric);
  return true;
}

std::int64_t Search::restoreIncumbentPrefix(std::uint32_t depth) {
  depth = std::min<std::uint32_t>(depth, static_cast<std::uint32_t>(incumbent_.size() - 1));
  nodes_.assign(incumbent_.begin(), incumbent_.begin() + depth + 1);
  expandedNode_ = -1;
  bytes_ = 0;
  for (const auto& n : nodes_) bytes_ += nodeBytes(n);
  return depth;
}

Search::Frontier Search::frontierOf(std::int64_t parent, const Step& last,
                                    const std::vector<double>& times) const {
  constexpr double kNever = -kInfinity;
  Frontier f{std::vector<double>(task_.facts.size(), kNever),
             std::vector<double>(task_.facts.size(), kNever),
             std::vector<double>(task_.fluents.size(), kNever),
             std::vector<double>(task_.fluents.size(), kNever),
             std::vector<double>(task_.actions.size(), kNever)};
  // Newest first: the first change met is the last one; reads count until it.
  std::vector<char> changed(task_.facts.size(), 0), written(task_.fluents.size(), 0);
  auto visit = [&](const Step& s, double t) {
    for (auto x : s.changes)
      if (!changed[x]) {
        changed[x] = 1;
        f.factChange[x] = t;
      }
    for (auto x : s.reads)
      if (!changed[x]) f.factRead[x] = std::max(f.factRead[x], t);
    for (auto x : s.otherWrites)
      if (!written[x]) {
        written[x] = 1;
        f.fluentWrite[x] = t;
      }
    for (auto x : s.additiveWrites)
      if (!written[x]) f.fluentWrite[x] = std::max(f.fluentWrite[x], t);
    for (auto x : s.fluentReads)
      if (!written[x]) f.fluentRead[x] = std::max(f.fluentRead[x], t);
    if (s.kind == StepKind::End) f.actionEnd[s.action] = std::max(f.actionEnd[s.action], t);
  };
  visit(last, times.back());
  for (std::int64_t k = parent; k >= 0 && nodes_[k].depth > 0; k = nodes_[k].parent)
    visit(nodes_[k].step, times[nodes_[k].depth - 1]);
  return f;
}

bool Search::frontierDominates(std::int64_t a, const Node& kid) {
  const Node& n = nodes_[a];
  if (!n.state.open.empty()) return false;
  if (n.depth == 0) return true;  // no step yet: no bound on any later one
  std::vector<double> times;
  timesOf(a, times);
  const Frontier fa = frontierOf(n.parent, n.step, times);
  const Frontier fk = frontierOf(kid.parent, kid.step, kid.times);
  auto noLater = [](const std::vector<double>& x, const std::vector<double>& y) {
    for (std::size_t i = 0; i < x.size(); ++i)
      if (x[i] > y[i] + tolerance::kRounding) return false;
    return true;
  };
  return noLater(fa.factChange, fk.factChange) && noLater(fa.factRead, fk.factRead) &&
         noLater(fa.fluentWrite, fk.fluentWrite) && noLater(fa.fluentRead, fk.fluentRead) &&
         noLater(fa.actionEnd, fk.actionEnd);
}

PlanResult Search::run() {
  started_ = std::chrono::steady_clock::now();
  Node root;
  root.state = initialState(task_);
  store(std::move(root));
  evaluate(0);
  result_.stats.initialHeuristic = nodes_[0].h;
  auto finish = [&](PlanStatus noPlan, std::string reason) {
    if (!result_.plan) {
      result_.status = noPlan;
      if (result_.reason.empty() || noPlan != PlanStatus::Unsolvable) result_.reason = reason;
    } else if (result_.reason.empty()) {
      result_.reason = reason;  // what ended the anytime search
    }
    return result_;
  };
  if (std::isinf(nodes_[0].h))
    return finish(PlanStatus::Unsolvable,
                  "the goals cannot be reached even in the relaxed planning graph (deletes "
                  "ignored, except that an action whose start consumes a condition nothing "
                  "restores runs once)");
  auto phase = [&](const char* what) {
    if (plannerLog().enabled(base::LogLevel::Debug))
      plannerLog().debug(base::formatted(
          "%.3f s: %s (%zu expanded, %zu evaluated)",
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count(), what,
          result_.stats.expanded, result_.stats.evaluated));
  };
  const bool climb = options_.hillClimbing;
  // Toward the goals first, then on the heuristic alone when that gives up.
  bool goalsFoundAPlan = false;  // the climb toward the goals suits this problem
  auto climbBoth = [&](PlateauOrder order) {
    Outcome found = hillClimb(order, true);
    phase(found == Outcome::Found ? "hill-climbing toward the goals found a plan"
                                  : "hill-climbing toward the goals ended");
    // Where it found the first plan, it is what improves it too: the climb on the heuristic
    // alone, slow on such problems, would spend the time the restarts need.
    const bool fallBack = !goalsFoundAPlan;
    goalsFoundAPlan = goalsFoundAPlan || found == Outcome::Found;
    if (found != Outcome::Exhausted || !fallBack) return found;
    found = hillClimb(order, false);
    phase(found == Outcome::Found ? "hill-climbing found a plan" : "hill-climbing ended");
    return found;
  };
  Outcome o = climb ? climbBoth(PlateauOrder::Newest) : Outcome::Exhausted;
  if (o == Outcome::Stopped) return finish(stopStatus_, stopReason_);
  // The newest-first plateau order finds plans fast, and wanders; climbing again with the
  // earliest relaxed end first, under the best makespan so far, usually finds a shorter one;
  // again while it does.
  for (o = Outcome::Found; result_.plan && !options_.firstPlanOnly && o == Outcome::Found;) {
    o = climbBoth(PlateauOrder::Estimate);
    if (o == Outcome::Stopped) return finish(stopStatus_, stopReason_);
  }
  // Then, where climbing toward the goals found a plan, rounds while time remains: restarts
  // toward the goals, the climb on the heuristic alone, and a slice of lazy best-first search
  // twice as long as the last (the restarts improve large problems, the systematic search
  // small ones, and neither knows beforehand which this is).
  std::uint64_t seed = 1;
  std::size_t slice = 0;
  for (;;) {
    // Restarts toward the goals, each taking now and then another goal than the one the
    // relaxed graph reaches first, under the best makespan, until kRestartMisses in a row find
    // nothing better. Every other restart keeps a prefix of the best plan (of a length drawn
    // from the restart's number) and climbs from its end: on large problems, where a climb
    // from the start takes seconds, that gives more tries at the part of the plan that makes
    // it long.
    for (std::uint64_t misses = 0;
         goalsFoundAPlan && !options_.firstPlanOnly && misses < kRestartMisses; ++seed) {
      const auto depth = static_cast<std::uint32_t>(incumbent_.size() - 1);
      const std::uint32_t keep =
          seed % 2 == 1 ? 0
                        : static_cast<std::uint32_t>((seed * 0x9e3779b97f4a7c15ull >> 33) %
                                                     std::max<std::uint32_t>(depth, 1));
      const std::int64_t from = restoreIncumbentPrefix(keep);
      restartSeed_ = seed;
      o = hillClimb(PlateauOrder::Estimate, true, from);
      restartSeed_ = 0;
      if (o == Outcome::Stopped) return finish(stopStatus_, stopReason_);
      misses = o == Outcome::Found ? 0 : misses + 1;
    }
    phase("restarts toward the goals ended");
    // Then the climb on the heuristic alone, which the climbs after the first plan left out
    // there: on some problems it is what finds the shorter plan (DriverlogShift).
    for (o = Outcome::Found; goalsFoundAPlan && !options_.firstPlanOnly && o == Outcome::Found;) {
      keepOnlyTheRoot();
      o = hillClimb(PlateauOrder::Estimate, false);
      phase(o == Outcome::Found ? "hill-climbing found a plan" : "hill-climbing ended");
      if (o == Outcome::Stopped) return finish(stopStatus_, stopReason_);
    }
    if (result_.plan && options_.firstPlanOnly) break;
    const bool rounds = goalsFoundAPlan && result_.plan && !options_.firstPlanOnly;
    if (rounds) slice = slice == 0 ? kFirstSlice : 2 * slice;
    o = lazyBestFirst(!options_.firstPlanOnly, false, rounds ? slice : 0);
    phase(o == Outcome::Paused ? "greedy best-first paused" : "greedy best-first ended");
    if (o == Outcome::Paused) continue;
    if (o == Outcome::Stopped) return finish(stopStatus_, stopReason_);
    if (!result_.plan && mergedTimedStates_) {
      // No plan, but states with actions in progress were merged by their facts alone: only
      // an exact search, which keeps them apart, can prove that none exists.
      o = lazyBestFirst(false, true);
      phase("exact best-first ended");
      if (o == Outcome::Stopped)
        return finish(stopStatus_, stopReason_ +
                                       " (no plan in the search merging states by their facts; "
                                       "the exact search, which would prove that none exists, did "
                                       "not finish)");
    }
    if (!result_.plan)
      return finish(PlanStatus::Unsolvable, "search space exhausted: no plan exists");
    if (o == Outcome::Found) return result_;
    break;
  }
  if (options_.firstPlanOnly) return result_;
  result_.exhausted = true;
  return result_;
}

}  // namespace ontoplan::planner::detail
