// Invariants "at most one per owner" (planner/src/fact_mutexes.hpp) and the dead ends found from
// the order in which goals nothing deletes can be reached (planner/src/goal_order.hpp), checked
// against an exhaustive search of every reachable state of small painting problems: a state
// called a dead end must be one from which no sequence of snaps reaches the goals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <deque>
#include <map>
#include <set>

#include "../../planner/src/compression.hpp"
#include "../../planner/src/fact_mutexes.hpp"
#include "../../planner/src/goal_order.hpp"
#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/planner/grounder.hpp"
#include "ontoplan/planner/planner.hpp"

using namespace ontoplan;
using planner::FactId;
using planner::Task;

namespace {

// Robots coat the cells of a wall from the cell below or above, standing on a cell that is
// free; a coated cell can never be stood on again. Coating a cell while the one above it is
// still to coat makes that one reachable only from above, a dead end when nothing is above.
constexpr const char* kPaintersDomain = R"(
(define (domain painters)
  (:requirements :typing :durative-actions)
  (:types robot cell)
  (:predicates (on ?r - robot ?c - cell) (free ?c - cell) (coated ?c - cell)
               (above ?a - cell ?b - cell) (beside ?a - cell ?b - cell))
  (:durative-action coat-above :parameters (?r - robot ?a - cell ?b - cell)
    :duration (= ?duration 2)
    :condition (and (at start (on ?r ?b)) (over all (above ?a ?b)) (at start (free ?a)))
    :effect (and (at start (not (free ?a))) (at end (coated ?a))))
  (:durative-action coat-below :parameters (?r - robot ?a - cell ?b - cell)
    :duration (= ?duration 2)
    :condition (and (at start (on ?r ?b)) (over all (above ?b ?a)) (at start (free ?a)))
    :effect (and (at start (not (free ?a))) (at end (coated ?a))))
  (:durative-action climb :parameters (?r - robot ?b - cell ?a - cell)
    :duration (= ?duration 3)
    :condition (and (at start (on ?r ?b)) (over all (above ?a ?b)) (at start (free ?a)))
    :effect (and (at start (not (on ?r ?b))) (at start (not (free ?a)))
                 (at end (on ?r ?a)) (at end (free ?b))))
  (:durative-action descend :parameters (?r - robot ?b - cell ?a - cell)
    :duration (= ?duration 1)
    :condition (and (at start (on ?r ?b)) (over all (above ?b ?a)) (at start (free ?a)))
    :effect (and (at start (not (on ?r ?b))) (at start (not (free ?a)))
                 (at end (on ?r ?a)) (at end (free ?b))))
  (:durative-action shift :parameters (?r - robot ?b - cell ?a - cell)
    :duration (= ?duration 1)
    :condition (and (at start (on ?r ?b)) (over all (beside ?a ?b)) (at start (free ?a)))
    :effect (and (at start (not (on ?r ?b))) (at start (not (free ?a)))
                 (at end (on ?r ?a)) (at end (free ?b)))))
)";

/// A wall two cells wide and `rows` high above a floor row (x0, y0), robots on the floor, every
/// wall cell to coat; `coatedFirst`: wall cells coated already.
std::string paintersProblem(int rows, int robots, const std::vector<std::string>& coatedFirst) {
  std::string objects, init, goal;
  for (int r = 0; r <= rows; ++r)
    for (char c : {'x', 'y'}) {
      const std::string cell = std::string(1, c) + std::to_string(r);
      objects += " " + cell;
      const bool coated =
          std::find(coatedFirst.begin(), coatedFirst.end(), cell) != coatedFirst.end();
      const bool standing = r == 0 && (c == 'x' ? 0 : 1) < robots;
      if (coated) init += " (coated " + cell + ")";
      if (!coated && !standing) init += " (free " + cell + ")";
      if (r > 0) {
        init += " (above " + cell + " " + std::string(1, c) + std::to_string(r - 1) + ")";
        goal += " (coated " + cell + ")";
      }
    }
  for (int r = 0; r <= rows; ++r)
    init += " (beside x" + std::to_string(r) + " y" + std::to_string(r) + ") (beside y" +
            std::to_string(r) + " x" + std::to_string(r) + ")";
  std::string robotNames;
  for (int k = 0; k < robots; ++k) {
    robotNames += " r" + std::to_string(k);
    init += " (on r" + std::to_string(k) + (k == 0 ? " x0)" : " y0)");
  }
  return "(define (problem wall) (:domain painters) (:objects" + objects + " - cell" + robotNames +
         " - robot) (:init" + init + ") (:goal (and" + goal + ")))";
}

Task groundPainters(int rows, int robots, const std::vector<std::string>& coatedFirst = {}) {
  auto d = pddl::parseDomain(kPaintersDomain);
  auto p = pddl::parseProblem(paintersProblem(rows, robots, coatedFirst), d);
  return planner::ground(d, p).task;
}

FactId factNamed(const Task& t, const std::string& text) {
  auto it = std::find(t.facts.begin(), t.facts.end(), text);
  EXPECT_NE(it, t.facts.end()) << text;
  return static_cast<FactId>(it - t.facts.begin());
}

/// A state of the exhaustive search: facts and the actions open (each at most once).
struct SnapState {
  std::vector<char> facts;
  std::vector<std::uint32_t> open;  // sorted
  bool operator<(const SnapState& o) const {
    return std::tie(facts, open) < std::tie(o.facts, o.open);
  }
};

bool holds(const std::vector<char>& facts, const planner::ConditionSet& c) {
  return std::all_of(c.positive.begin(), c.positive.end(), [&](FactId f) { return facts[f]; }) &&
         std::none_of(c.negative.begin(), c.negative.end(), [&](FactId f) { return facts[f]; });
}

void apply(std::vector<char>& facts, const planner::EffectSet& e) {
  for (auto f : e.del) facts[f] = 0;
  for (auto f : e.add) facts[f] = 1;
}

/// Every state reachable from the initial one, each with whether the goals (nothing open) are
/// reachable from it. `atomic`: each action's end right after its start (the compressed
/// search); otherwise any order of snaps, durations ignored (more states than the temporal
/// semantics allows, so more reach the goals: a check that is only harder to pass).
std::map<SnapState, bool> reachability(const Task& t, bool atomic) {
  std::map<SnapState, std::vector<SnapState>> edges;
  SnapState init{std::vector<char>(t.facts.size(), 0), {}};
  for (auto f : t.initialFacts) init.facts[f] = 1;
  std::deque<SnapState> queue{init};
  edges[init];
  while (!queue.empty()) {
    const SnapState s = queue.front();
    queue.pop_front();
    std::vector<SnapState> next;
    for (std::uint32_t a = 0; a < t.actions.size(); ++a) {
      const auto& A = t.actions[a];
      if (std::binary_search(s.open.begin(), s.open.end(), a) || !holds(s.facts, A.atStart))
        continue;
      SnapState n = s;
      apply(n.facts, A.startEffects);
      if (atomic) {
        if (!holds(n.facts, A.overAll) || !holds(n.facts, A.atEnd)) continue;
        apply(n.facts, A.endEffects);
      } else {
        n.open.insert(std::upper_bound(n.open.begin(), n.open.end(), a), a);
      }
      next.push_back(n);
    }
    for (auto a : s.open) {
      const auto& A = t.actions[a];
      if (!holds(s.facts, A.overAll) || !holds(s.facts, A.atEnd)) continue;
      SnapState n = s;
      apply(n.facts, A.endEffects);
      n.open.erase(std::find(n.open.begin(), n.open.end(), a));
      next.push_back(n);
    }
    for (auto& n : next)
      if (edges.emplace(n, std::vector<SnapState>{}).second) queue.push_back(n);
    edges[s] = std::move(next);
  }
  std::map<SnapState, std::vector<SnapState>> reverse;
  std::map<SnapState, bool> reaches;
  for (const auto& [s, out] : edges) {
    reaches[s] = false;
    for (const auto& n : out) reverse[n].push_back(s);
  }
  std::deque<SnapState> back;
  for (const auto& [s, out] : edges)
    if (s.open.empty() && holds(s.facts, t.goal)) reaches[s] = true, back.push_back(s);
  while (!back.empty()) {
    const SnapState s = back.front();
    back.pop_front();
    for (const auto& p : reverse[s])
      if (!reaches[p]) reaches[p] = true, back.push_back(p);
  }
  return reaches;
}

planner::detail::State toState(const Task& t, const SnapState& s) {
  planner::detail::State out;
  out.facts = planner::detail::FactSet(t.facts.size());
  for (FactId f = 0; f < t.facts.size(); ++f)
    if (s.facts[f]) out.facts.set(f);
  for (auto a : s.open) out.open.push_back({a});
  return out;
}

TEST(FactMutexes, ACellHoldsOneOfFreeARobotOrItsCoatAndARobotStandsOnOneCell) {
  const Task t = groundPainters(2, 2);
  const planner::detail::FactMutexes m(t);
  auto f = [&](const char* text) { return factNamed(t, text); };
  EXPECT_TRUE(m.mutex(f("on r0 x1"), f("coated x1")));
  EXPECT_TRUE(m.mutex(f("free x1"), f("coated x1")));
  EXPECT_TRUE(m.mutex(f("on r0 x1"), f("on r1 x1")));  // two robots, one cell
  EXPECT_TRUE(m.mutex(f("on r0 x1"), f("on r0 y2")));  // one robot, two cells
  EXPECT_TRUE(m.mutex(f("free y0"), f("on r1 y0")));
  EXPECT_FALSE(m.mutex(f("on r0 x1"), f("coated x2")));
  EXPECT_FALSE(m.mutex(f("coated x1"), f("coated x2")));
  EXPECT_FALSE(m.mutex(f("on r0 x1"), f("on r1 y1")));
  EXPECT_FALSE(m.mutex(f("free x1"), f("free x2")));
}

TEST(FactMutexes, AnActionThatAddsWithoutTakingBreaksTheInvariant) {
  // `drop` puts a robot on a cell without taking the cell's freedom: a cell can then hold a
  // robot and be free, and two robots; nothing about cells is an invariant any more.
  std::string domain = kPaintersDomain;
  domain.insert(domain.rfind(')'), R"(
  (:durative-action drop :parameters (?r - robot ?a - cell) :duration (= ?duration 1)
    :condition (at start (free ?a)) :effect (at end (on ?r ?a))))");
  auto d = pddl::parseDomain(domain);
  auto p = pddl::parseProblem(paintersProblem(1, 2, {}), d);
  const Task t = planner::ground(d, p).task;
  const planner::detail::FactMutexes m(t);
  EXPECT_FALSE(m.mutex(factNamed(t, "on r0 x1"), factNamed(t, "free x1")));
  EXPECT_FALSE(m.mutex(factNamed(t, "on r0 x1"), factNamed(t, "on r1 x1")));
}

TEST(FactMutexes, HoldInEveryReachableStateOfTheExhaustiveSearch) {
  const Task t = groundPainters(2, 2);
  const planner::detail::FactMutexes m(t);
  std::size_t pairs = 0;
  for (FactId a = 0; a < t.facts.size(); ++a)
    for (FactId b = a + 1; b < t.facts.size(); ++b) pairs += m.mutex(a, b);
  EXPECT_GT(pairs, 20u);
  for (const auto& [s, reaches] : reachability(t, false))
    for (FactId a = 0; a < t.facts.size(); ++a)
      for (FactId b = a + 1; b < t.facts.size(); ++b)
        if (s.facts[a] && s.facts[b]) {
          ASSERT_FALSE(m.mutex(a, b)) << t.facts[a] << " and " << t.facts[b] << " together";
        }
}

/// Over every reachable state: how many the test calls dead ends, and how many are; fails on a
/// state it calls a dead end from which the goals are reachable.
std::pair<std::size_t, std::size_t> checkDeadEnds(const Task& t, bool compressed) {
  const auto safe = planner::detail::compressionSafeActions(t);
  const planner::detail::GoalOrderDeadEnds order(t, safe);
  std::size_t proven = 0, dead = 0;
  const auto reach = reachability(t, compressed);
  for (const auto& [s, reaches] : reach) {
    dead += !reaches;
    if (!order.provesDeadEnd(toState(t, s), compressed)) continue;
    ++proven;
    if (reaches) {
      std::string facts;
      for (FactId f = 0; f < t.facts.size(); ++f)
        if (s.facts[f]) facts += " (" + t.facts[f] + ")";
      ADD_FAILURE() << "called a dead end, but the goals are reachable from:" << facts << " with "
                    << s.open.size() << " actions open";
    }
  }
  std::printf("%s: %zu states, %zu reach no goal, %zu called dead ends\n",
              compressed ? "ends at once" : "any order of snaps", reach.size(), dead, proven);
  return {proven, dead};
}

TEST(GoalOrderDeadEnds, EveryStateItCallsADeadEndReachesNoGoalWithActionsEndedAtOnce) {
  for (int robots : {1, 2}) {
    const Task t = groundPainters(3, robots);
    const auto safe = planner::detail::compressionSafeActions(t);
    ASSERT_TRUE(std::all_of(safe.begin(), safe.end(), [](char c) { return c; }));
    const auto [proven, dead] = checkDeadEnds(t, true);
    EXPECT_GT(proven, dead / 4) << robots << " robots";
    EXPECT_LE(proven, dead);
  }
}

TEST(GoalOrderDeadEnds, EveryStateItCallsADeadEndReachesNoGoalInAnyOrderOfSnaps) {
  // Snap by snap, a coat's way to the goal is checked on the conditions of its end alone: none
  // here, so nothing is ordered (a robot may leave before the coat dries) ...
  const Task loose = groundPainters(3, 1);
  EXPECT_EQ(checkDeadEnds(loose, false).first, 0u);
  // ... and when the robot must still stand below at the end, the same orders follow.
  std::string domain = kPaintersDomain;
  for (const char* coat : {"coat-above", "coat-below"}) {
    const std::string standing = "(at start (on ?r ?b))";
    const auto at = domain.find(standing, domain.find(coat));
    domain.insert(at + standing.size(), " (over all (on ?r ?b)) (at end (on ?r ?b))");
  }
  auto d = pddl::parseDomain(domain);
  auto p = pddl::parseProblem(paintersProblem(3, 1, {}), d);
  const Task steady = planner::ground(d, p).task;
  const auto [proven, dead] = checkDeadEnds(steady, false);
  EXPECT_GT(proven, dead / 4);
  EXPECT_LE(proven, dead);
  const auto [provenAtOnce, deadAtOnce] = checkDeadEnds(steady, true);
  EXPECT_GT(provenAtOnce, 0u);
  EXPECT_LE(provenAtOnce, deadAtOnce);
}

TEST(GoalOrderDeadEnds, ACellCoatedUnderTwoToCoatIsADeadEndTheRelaxationMisses) {
  // x1 coated, x2 and x3 not: x3 can only be coated from x2, which must then wait for x3, and
  // x2 only from x3 (x1 is coated), which must wait for x2.
  const Task t = groundPainters(3, 1, {"x1"});
  const planner::detail::GoalOrderDeadEnds order(t, planner::detail::compressionSafeActions(t));
  planner::detail::State s = planner::detail::initialState(t);
  EXPECT_TRUE(order.provesDeadEnd(s, true));
  // With x1 and x2 coated there is nothing left to order on column x but x3, coated from x2:
  // blocked for ever.
  EXPECT_TRUE(
      order.provesDeadEnd(planner::detail::initialState(groundPainters(3, 1, {"x1", "x2"})), true));
  // Top first is fine.
  const Task top = groundPainters(3, 1, {"x3"});
  EXPECT_FALSE(planner::detail::GoalOrderDeadEnds(top, planner::detail::compressionSafeActions(top))
                   .provesDeadEnd(planner::detail::initialState(top), true));
}

TEST(GoalOrderDeadEnds, ThePlannerSaysWhyAWallCoatedInTheWrongOrderIsUnsolvable) {
  auto d = pddl::parseDomain(kPaintersDomain);
  auto bad = pddl::parseProblem(paintersProblem(3, 2, {"x1"}), d);
  planner::PlannerOptions o;
  o.firstPlanOnly = true;
  auto r = planner::plan(d, bad, o);
  EXPECT_EQ(r.status, planner::PlanStatus::Unsolvable);
  EXPECT_NE(r.reason.find("no action deletes"), std::string::npos) << r.reason;
  // The full wall: solved, with states ruled out on the way.
  auto good = pddl::parseProblem(paintersProblem(4, 2, {}), d);
  r = planner::plan(d, good, o);
  ASSERT_TRUE(r.plan.has_value()) << r.reason;
  EXPECT_GT(r.stats.goalOrderDeadEnds, 0u);
}

}  // namespace
