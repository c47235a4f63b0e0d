// The temporal relaxed planning graph: what its relaxed plan may and may not use.
#include "../../planner/src/temporal_rpg.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../../planner/src/snap_transition.hpp"
#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/planner/grounder.hpp"

namespace ontoplan::planner {
namespace {

// A vehicle lights a pillar while it stays where it is; observing the pillar needs a light
// from another waypoint over the whole observation, and moves the observer off its waypoint.
constexpr const char* kRpgDomain = R"(
(define (domain lights)
  (:requirements :typing :durative-actions :duration-inequalities)
  (:types vehicle waypoint pillar)
  (:predicates (at ?v - vehicle ?w - waypoint) (road ?a ?b - waypoint)
               (can_light ?v - vehicle ?w - waypoint ?p - pillar)
               (lit_from ?w - waypoint ?p - pillar) (oblique ?light ?cam - waypoint)
               (observed ?p - pillar))
  (:durative-action move
    :parameters (?v - vehicle ?a ?b - waypoint)
    :duration (= ?duration 5)
    :condition (and (at start (at ?v ?a)) (at start (road ?a ?b)))
    :effect (and (at start (not (at ?v ?a))) (at end (at ?v ?b))))
  (:durative-action illuminate
    :parameters (?v - vehicle ?w - waypoint ?p - pillar)
    :duration (>= ?duration 0)
    :condition (and (over all (at ?v ?w)) (at start (can_light ?v ?w ?p)))
    :effect (and (at start (lit_from ?w ?p)) (at start (not (can_light ?v ?w ?p)))
                 (at end (not (lit_from ?w ?p))) (at end (can_light ?v ?w ?p))))
  (:durative-action observe
    :parameters (?v - vehicle ?w - waypoint ?p - pillar ?light - waypoint)
    :duration (= ?duration 10)
    :condition (and (at start (at ?v ?w)) (at start (oblique ?light ?w))
                    (over all (lit_from ?light ?p)))
    :effect (and (at start (not (at ?v ?w))) (at end (at ?v ?w)) (at end (observed ?p)))))
)";
// v0 can light the pillar from a; the camera waypoint b is one move from a, and two from
// c, where v1 is.
constexpr const char* kRpgProblem = R"(
(define (problem p) (:domain lights)
  (:objects v0 v1 - vehicle a b c d - waypoint pole - pillar)
  (:init (at v0 a) (at v1 c) (road a b) (road b a) (road c d) (road d b)
         (can_light v0 a pole) (oblique a b))
  (:goal (observed pole)))
)";

TEST(TemporalRpg, AVehicleCannotObserveByTheLightItIsHoldingItself) {
  const auto domain = pddl::parseDomain(kRpgDomain);
  const auto problem = pddl::parseProblem(kRpgProblem, domain);
  const auto grounded = ground(domain, problem);
  const Task& task = grounded.task;
  auto action = [&](const std::string& text) {
    for (std::uint32_t a = 0; a < task.actions.size(); ++a)
      if (task.actions[a].text() == text) return a;
    ADD_FAILURE() << "no ground action " << text;
    return std::uint32_t{0};
  };
  const detail::State init = detail::initialState(task);
  // v0 has started its light at a.
  detail::SnapTransition transition(task);
  detail::State lit;
  detail::Step step;
  ASSERT_TRUE(transition.apply(init, detail::StepKind::Start, action("(illuminate v0 a pole)"), 0,
                               lit, step));
  ASSERT_EQ(lit.open.size(), 1u);

  detail::TemporalRpg rpg(task, 0.001);
  std::vector<double> factTimes(task.facts.size(), 0);
  const auto r = rpg.evaluate(lit, factTimes, {0.0});
  ASSERT_FALSE(std::isinf(r.h));
  auto inPlan = [&](const std::string& text) {
    const auto a = action(text);
    return std::any_of(r.relaxedPlan.begin(), r.relaxedPlan.end(),
                       [&](const detail::HelpfulSnap& s) { return s.action == a && !s.end; });
  };
  // v0 leaving a would end its own light: v1 comes to b (two moves) and observes by it.
  // Without the rule the relaxed plan was v0's move a -> b and observation, 5 snaps.
  EXPECT_FALSE(inPlan("(move v0 a b)"));
  EXPECT_TRUE(inPlan("(move v1 c d)"));
  EXPECT_TRUE(inPlan("(move v1 d b)"));
  EXPECT_TRUE(inPlan("(observe v1 b pole a)"));
  // Two moves and the observation (start and end each) and the end of the open light.
  EXPECT_EQ(r.h, 7);

  // From the start state, where nobody lights yet, v0 lights and v1 observes as well: v0
  // cannot observe by its own light there either.
  detail::TemporalRpg fresh(task, 0.001);
  const auto r0 = fresh.evaluate(init, factTimes, {});
  EXPECT_EQ(r0.h, 8);
}

// One rover on a road a - b - c - d; pictures are wanted of b and of d.
constexpr const char* kRoadDomain = R"(
(define (domain road)
  (:requirements :typing :durative-actions)
  (:types place)
  (:predicates (at ?p - place) (next ?a ?b - place) (picture ?p - place))
  (:durative-action drive
    :parameters (?a ?b - place)
    :duration (= ?duration 4)
    :condition (and (at start (at ?a)) (at start (next ?a ?b)))
    :effect (and (at start (not (at ?a))) (at end (at ?b))))
  (:durative-action shoot
    :parameters (?p - place)
    :duration (= ?duration 1)
    :condition (over all (at ?p))
    :effect (at end (picture ?p))))
)";
constexpr const char* kRoadProblem = R"(
(define (problem two) (:domain road)
  (:objects a b c d - place)
  (:init (at a) (next a b) (next b c) (next c d))
  (:goal (and (picture d) (picture b))))
)";

TEST(TemporalRpg, TheFirstGoalPartHoldsWhatTheGoalReachedFirstNeedsAndNothingElse) {
  const auto domain = pddl::parseDomain(kRoadDomain);
  const auto problem = pddl::parseProblem(kRoadProblem, domain);
  const auto grounded = ground(domain, problem);
  const Task& task = grounded.task;
  const detail::State init = detail::initialState(task);
  detail::TemporalRpg rpg(task, 0.001);
  std::vector<double> factTimes(task.facts.size(), 0);
  const auto r = rpg.evaluate(init, factTimes, {}, true);
  // The whole relaxed plan: three drives and two pictures, start and end each.
  EXPECT_EQ(r.h, 10);
  auto text = [&](const std::vector<detail::HelpfulSnap>& part) {
    std::string out;
    for (const auto& s : part) out += (s.end ? "end " : "") + task.actions[s.action].text() + "; ";
    return out;
  };
  // The picture of b is reached first (the goal listed second): the drive there and the
  // picture, in their relaxed order.
  EXPECT_EQ(text(r.firstGoalPlan), "(drive a b); end (drive a b); (shoot b); end (shoot b); ");
  EXPECT_EQ(r.relaxedPlan.size(), 10u);
  // Not asked for: the same heuristic, no part.
  detail::TemporalRpg plain(task, 0.001);
  const auto p = plain.evaluate(init, factTimes, {});
  EXPECT_EQ(p.h, 10);
  EXPECT_TRUE(p.firstGoalPlan.empty());
}

/// A domain and problem parsed and ground, and the relaxed graph evaluated in the initial
/// state (no fact true before time 0, nothing open), with the starts of its relaxed plan.
struct Evaluated {
  /// `becameTrue`: initial facts (ground text) and the time each became true (else 0).
  /// `achievers`: which snap the relaxed plan takes as each fact's achiever.
  Evaluated(const char* domainText, const char* problemText,
            const std::vector<std::pair<std::string, double>>& becameTrue = {},
            detail::AchieverChoice achievers = detail::AchieverChoice::Earliest)
      : domain(pddl::parseDomain(domainText)),
        problem(pddl::parseProblem(problemText, domain)),
        grounded(ground(domain, problem)) {
    const Task& task = grounded.task;
    detail::TemporalRpg rpg(task, 0.001);
    std::vector<double> factTimes(task.facts.size(), 0);
    for (const auto& [fact, time] : becameTrue) {
      const auto f = std::find(task.facts.begin(), task.facts.end(), fact);
      EXPECT_NE(f, task.facts.end()) << fact;
      if (f != task.facts.end()) factTimes[static_cast<std::size_t>(f - task.facts.begin())] = time;
    }
    result = rpg.evaluate(detail::initialState(task), factTimes, {}, false, 0, achievers);
    for (const auto& s : result.relaxedPlan)
      if (!s.end) starts.push_back(task.actions[s.action].text());
  }
  pddl::Domain domain;
  pddl::Problem problem;
  GroundingResult grounded;
  detail::RpgResult result;
  std::vector<std::string> starts;  // in the relaxed plan's order
};

TEST(TemporalRpg, TheEstimateIsWhenTheLastGoalIsReachedWithEveryDuration) {
  const Evaluated e(kRoadDomain, kRoadProblem);
  const auto& r = e.result;
  // The picture of d: three drives of 4 and a shot of 1, each snap separated from what it
  // needs by 0.001 (the relaxed graph once took every fixed duration for 0: 0.007).
  EXPECT_NEAR(r.estimate, 3 * 4 + 1 + 3 * 0.001, 1e-9);
}

// Two rovers can take the picture of d: r1 (listed first) three hours away, r2 one.
constexpr const char* kTwoRoversDomain = R"(
(define (domain rovers)
  (:requirements :typing :durative-actions :fluents)
  (:types rover place)
  (:predicates (at ?r - rover ?p - place) (road ?a ?b - place) (picture ?p - place))
  (:functions (hours ?a ?b - place))
  (:durative-action drive
    :parameters (?r - rover ?a ?b - place)
    :duration (= ?duration (hours ?a ?b))
    :condition (and (at start (at ?r ?a)) (at start (road ?a ?b)))
    :effect (and (at start (not (at ?r ?a))) (at end (at ?r ?b))))
  (:durative-action shoot
    :parameters (?r - rover ?p - place)
    :duration (= ?duration 1)
    :condition (over all (at ?r ?p))
    :effect (at end (picture ?p))))
)";
constexpr const char* kTwoRoversProblem = R"(
(define (problem near-and-far) (:domain rovers)
  (:objects r1 r2 - rover far near d - place)
  (:init (at r1 far) (at r2 near) (road far d) (road near d)
         (= (hours far d) 3) (= (hours near d) 1))
  (:goal (picture d)))
)";

TEST(TemporalRpg, TheRelaxedPlanTakesTheAchieverThatIsReadyFirst) {
  const Evaluated e(kTwoRoversDomain, kTwoRoversProblem);
  const auto& r = e.result;
  EXPECT_EQ(e.starts, (std::vector<std::string>{"(drive r2 near d)", "(shoot r2 d)"}));
  EXPECT_NEAR(r.estimate, 1 + 1 + 0.001, 1e-9);
}

// As the PANDORA domains have it: the light takes its vehicle's (free ?v) at its start and
// gives it back at its end, and observing needs a free vehicle.
constexpr const char* kLockDomain = R"(
(define (domain locks)
  (:requirements :typing :durative-actions)
  (:types vehicle waypoint pillar)
  (:predicates (at ?v - vehicle ?w - waypoint) (road ?a ?b - waypoint) (free ?v - vehicle)
               (can_light ?w - waypoint ?p - pillar) (view ?w - waypoint ?p - pillar)
               (lit ?p - pillar) (observed ?p - pillar))
  (:durative-action move
    :parameters (?v - vehicle ?a ?b - waypoint)
    :duration (= ?duration 5)
    :condition (and (at start (at ?v ?a)) (at start (road ?a ?b)))
    :effect (and (at start (not (at ?v ?a))) (at end (at ?v ?b))))
  (:durative-action light
    :parameters (?v - vehicle ?w - waypoint ?p - pillar)
    :duration (= ?duration 50)
    :condition (and (at start (at ?v ?w)) (at start (can_light ?w ?p)))
    :effect (and (at start (lit ?p)) (at start (not (free ?v)))
                 (at end (not (lit ?p))) (at end (free ?v))))
  (:durative-action observe
    :parameters (?v - vehicle ?w - waypoint ?p - pillar)
    :duration (= ?duration 10)
    :condition (and (at start (at ?v ?w)) (at start (free ?v)) (at start (view ?w ?p))
                    (over all (lit ?p)))
    :effect (at end (observed ?p))))
)";
constexpr const char* kLockProblem = R"(
(define (problem lock) (:domain locks)
  (:objects v0 v1 - vehicle a b c d - waypoint pole - pillar)
  (:init (at v0 a) (at v1 c) (free v0) (free v1) (road c d) (road d b)
         (can_light a pole) (view a pole) (view b pole))
  (:goal (observed pole)))
)";

TEST(TemporalRpg, AVehicleWhoseLightTakesItsFreedomCannotObserveByIt) {
  const Evaluated e(kLockDomain, kLockProblem);
  const auto& r = e.result;
  auto starts = e.starts;
  std::sort(starts.begin(), starts.end());
  // v0 lights from a; v1 comes to b in two moves and observes there. Without the rule, v0
  // lit and observed by itself (4 snaps).
  EXPECT_EQ(starts, (std::vector<std::string>{"(light v0 a pole)", "(move v1 c d)", "(move v1 d b)",
                                              "(observe v1 b pole)"}));
  EXPECT_EQ(r.h, 8);
}

// An end whose only effect is a fact reached earlier is left out of the graph's queue; the
// relaxed plan still orders it at the time it would have fired, where the graph ran that far
// (and last, with no time, where the goals were reached first).
std::string relaxedOrder(int observeDuration) {
  const std::string domain = R"(
(define (domain skip)
  (:requirements :durative-actions)
  (:predicates (r) (p) (s) (g))
  (:durative-action ready :parameters () :duration (= ?duration 3)
    :condition () :effect (at end (r)))
  (:durative-action quick :parameters () :duration (= ?duration 2)
    :condition () :effect (at end (p)))
  (:durative-action slow :parameters () :duration (= ?duration 5)
    :condition (at start (r)) :effect (and (at start (s)) (at end (p))))
  (:durative-action finish :parameters () :duration (= ?duration )" +
                             std::to_string(observeDuration) + R"()
    :condition (and (at start (s)) (at start (p))) :effect (at end (g))))
)";
  const auto d = pddl::parseDomain(domain);
  const auto problem =
      pddl::parseProblem("(define (problem q) (:domain skip) (:init) (:goal (g)))", d);
  const auto grounded = ground(d, problem);
  const Task& task = grounded.task;
  detail::TemporalRpg rpg(task, 0.001);
  const std::vector<double> factTimes(task.facts.size(), 0);
  const auto r = rpg.evaluate(detail::initialState(task), factTimes, {});
  std::string order;
  for (const auto& s : r.relaxedPlan)
    order +=
        (order.empty() ? "" : " ") + std::string(s.end ? "end " : "") + task.actions[s.action].name;
  return order;
}

TEST(TemporalRpg, AnEndLeftOutOfTheQueueKeepsItsPlaceInTheRelaxedPlan) {
  // slow starts at 3.001 (after ready), when p is already reached (quick, 2.001): its end at
  // 8.001 adds nothing new. finish runs 3.002 - 13.002, so the graph passes 8.001.
  EXPECT_EQ(relaxedOrder(10), "quick ready end quick end ready slow finish end slow end finish");
  // finish ends at 4.002, before slow's end would have fired: it has no time, and comes last.
  EXPECT_EQ(relaxedOrder(1), "quick ready end quick end ready slow finish end finish end slow");
}

// A robot whose drives each need 5 of its battery and take 5, and a dock at a where it
// charges (in an hour: the relaxed graph, which stops at the goals, reaches its end). The
// relaxation ignores what updates take: every drive finds the battery the first one found.
// The same robot is written four ways: its battery as a level (>= (battery) 5), or the bound
// the other way round (<= 5 (battery)); or what it has used, (<= (used) 5) or (>= 5 (used)),
// with used = 10 - battery.
struct BatteryWriting {
  const char* condition;
  const char* take;
  const char* give;
  bool used;
};
std::string batteryDomain(const BatteryWriting& w) {
  return std::string(R"(
(define (domain battery)
  (:requirements :typing :durative-actions :fluents)
  (:types place)
  (:predicates (at ?p - place) (road ?a ?b - place) (dock ?p - place))
  (:functions (battery) (used))
  (:durative-action drive
    :parameters (?a ?b - place)
    :duration (= ?duration 5)
    :condition (and (at start (at ?a)) (at start (road ?a ?b)) (at start )") +
         w.condition + R"())
    :effect (and (at start (not (at ?a))) (at start )" +
         w.take + R"() (at end (at ?b))))
  (:durative-action charge
    :parameters (?p - place)
    :duration (= ?duration 1)
    :condition (and (at start (at ?p)) (at start (dock ?p)) (over all (at ?p)))
    :effect (at end )" +
         w.give + ")))";
}
std::string batteryProblem(const BatteryWriting& w, const char* at, int battery) {
  return std::string(
             "(define (problem far) (:domain battery) (:objects a b c d - place)\n"
             "  (:init (at ") +
         at + ") (dock a) (road a b) (road b a) (road b c) (road c d) (= (battery) " +
         std::to_string(w.used ? 0 : battery) + ") (= (used) " +
         std::to_string(w.used ? 10 - battery : 0) + "))\n  (:goal (at d)))";
}

TEST(TemporalRpg, WhatTheRelaxedPlanTakesFromAFluentBeyondTheStateIsMadeUp) {
  const BatteryWriting writings[] = {
      {"(>= (battery) 5)", "(decrease (battery) 5)", "(increase (battery) 10)", false},
      {"(<= 5 (battery))", "(decrease (battery) 5)", "(increase (battery) 10)", false},
      {"(<= (used) 5)", "(increase (used) 5)", "(decrease (used) 10)", true},
      {"(>= 5 (used))", "(increase (used) 5)", "(decrease (used) 10)", true}};
  for (const auto& w : writings) {
    SCOPED_TRACE(w.condition);
    const auto domain = batteryDomain(w);
    auto starts = [&](const char* at, int battery) {
      const auto problem = batteryProblem(w, at, battery);
      const Evaluated e(domain.c_str(), problem.c_str());
      auto s = e.starts;
      std::sort(s.begin(), s.end());
      return std::make_pair(s, e.result.h);
    };
    // From b, two drives take 10; whichever comes last needs 5 with the other's 5 gone: 10
    // of the 6 there are. The dock is a drive away: the relaxed plan goes there and charges.
    EXPECT_EQ(starts("b", 6), std::make_pair(std::vector<std::string>{"(charge a)", "(drive b a)",
                                                                      "(drive b c)", "(drive c d)"},
                                             8.0));
    // With 10 the drives need no charge.
    EXPECT_EQ(starts("b", 10),
              std::make_pair(std::vector<std::string>{"(drive b c)", "(drive c d)"}, 4.0));
    // At the dock, where the charge can start at once, the shortfall is a question of when,
    // not of whether (a plane refuels wherever it lands): it is left to the search.
    EXPECT_EQ(
        starts("a", 6),
        std::make_pair(std::vector<std::string>{"(drive a b)", "(drive b c)", "(drive c d)"}, 6.0));
  }
}

// A camera on a road home - n1 - ... - n6 must see a point (views add up to 1 or more) and end
// at n6. Each view can be looked from once; n1 to n4 give 0.3 each and are reached first, n5
// gives 0.75 and is on the way anyway.
constexpr const char* kViewsDomain = R"(
(define (domain views)
  (:requirements :typing :durative-actions :fluents)
  (:types place)
  (:predicates (at ?p - place) (next ?a ?b - place) (view ?p - place))
  (:functions (seen) (gain ?p - place))
  (:durative-action drive
    :parameters (?a ?b - place)
    :duration (= ?duration 4)
    :condition (and (at start (at ?a)) (at start (next ?a ?b)))
    :effect (and (at start (not (at ?a))) (at end (at ?b))))
  (:durative-action look
    :parameters (?p - place)
    :duration (= ?duration 1)
    :condition (and (at start (at ?p)) (at start (view ?p)))
    :effect (and (at start (not (view ?p))) (at end (increase (seen) (gain ?p))))))
)";
constexpr const char* kViewsProblem = R"(
(define (problem best-views) (:domain views)
  (:objects home n1 n2 n3 n4 n5 n6 - place)
  (:init (at home) (next home n1) (next n1 n2) (next n2 n3) (next n3 n4) (next n4 n5)
         (next n5 n6)
         (view n1) (view n2) (view n3) (view n4) (view n5) (= (seen) 0)
         (= (gain n1) 0.3) (= (gain n2) 0.3) (= (gain n3) 0.3) (= (gain n4) 0.3)
         (= (gain n5) 0.75))
  (:goal (and (>= (seen) 1) (at n6))))
)";

// The updates a numeric condition needs: the first reached that covers what is missing, else
// the largest. Taken in the order the graph reached them, the relaxed plan looked from n1 to
// n4 (1.2, four looks, h 20), and a climb following it made four observations where two do.
TEST(TemporalRpg, ANumericConditionTakesTheFewestUpdatesThatCoverIt) {
  const Evaluated e(kViewsDomain, kViewsProblem);
  std::vector<std::string> looks;
  for (const auto& s : e.starts)
    if (s.rfind("(look", 0) == 0) looks.push_back(s);
  std::sort(looks.begin(), looks.end());
  // n5's 0.75, then the first reached of those that cover the 0.25 left: n1.
  EXPECT_EQ(looks, (std::vector<std::string>{"(look n1)", "(look n5)"}));
  // Six drives and two looks, start and end each.
  EXPECT_EQ(e.result.h, 16.0);
}

// A lift that counts who is aboard: boarding takes the count from n to the next, leaving
// gives it back. p0 rides already (count n1); p1 waits on floor f1; both are for f2.
constexpr const char* kLiftDomain = R"(
(define (domain lift)
  (:requirements :typing :durative-actions)
  (:types floor count rider)
  (:predicates (lift-at ?f - floor) (waiting ?r - rider ?f - floor) (aboard ?r - rider)
               (count ?n - count) (next ?n ?m - count) (room ?n - count) (arrived ?r - rider ?f - floor))
  (:durative-action go
    :parameters (?a ?b - floor)
    :duration (= ?duration 5)
    :condition (at start (lift-at ?a))
    :effect (and (at start (not (lift-at ?a))) (at end (lift-at ?b))))
  (:durative-action board
    :parameters (?r - rider ?f - floor ?n ?m - count)
    :duration (= ?duration 1)
    :condition (and (over all (lift-at ?f)) (at start (waiting ?r ?f)) (at start (count ?n))
                    (at start (next ?n ?m)) (at start (room ?m)))
    :effect (and (at start (not (waiting ?r ?f))) (at start (not (count ?n)))
                 (at end (aboard ?r)) (at end (count ?m))))
  (:durative-action leave
    :parameters (?r - rider ?f - floor ?n ?m - count)
    :duration (= ?duration 1)
    :condition (and (over all (lift-at ?f)) (at start (aboard ?r)) (at start (count ?n))
                    (at start (next ?m ?n)))
    :effect (and (at start (not (aboard ?r))) (at start (not (count ?n)))
                 (at end (arrived ?r ?f)) (at end (count ?m)))))
)";
constexpr const char* kLiftProblem = R"(
(define (problem two) (:domain lift)
  (:objects f0 f1 f2 - floor n0 n1 n2 - count p0 p1 - rider)
  (:init (lift-at f0) (aboard p0) (count n1) (next n0 n1) (next n1 n2) (room n1) (room n2)
         (waiting p1 f1))
  (:goal (and (arrived p0 f2) (arrived p1 f2))))
)";

// Boarding p1 from count n0 or from n1 is ready at the same time (when the lift reaches f1);
// n0 needs p0 to leave first (at f0, a second after the start), n1 holds now. The relaxed
// plan once took the first grounded, n0, and with it a leave of p0 at f0: every boarding then
// raised the heuristic (its start takes the count the others used), and the climbs on
// IPC elevators wandered. Of achievers of equal time it takes the easier, as FF does.
TEST(TemporalRpg, OfAchieversReadyAtOnceTheRelaxedPlanTakesTheOneWhoseConditionsCameFirst) {
  const Evaluated e(kLiftDomain, kLiftProblem);
  std::vector<std::string> starts = e.starts;
  std::sort(starts.begin(), starts.end());
  EXPECT_EQ(starts, (std::vector<std::string>{"(board p1 f1 n1 n2)", "(go f0 f1)", "(go f0 f2)",
                                              "(leave p0 f2 n1 n0)", "(leave p1 f2 n1 n0)"}));
  EXPECT_EQ(e.result.h, 10.0);
}

// Without the tie-break (AchieverChoice::FirstFired) the relaxed plan takes the boarding the
// graph fired first, from n0, and with it p0's leave at f0: one action (two snaps) more. The
// planner climbs so where every other climb gave up (IPC rovers-2002 20: first plan at 5 s, none in
// 60 s without it).
TEST(TemporalRpg, WithoutTheTieBreakTheRelaxedPlanTakesTheAchieverFiredFirst) {
  const Evaluated e(kLiftDomain, kLiftProblem, {}, detail::AchieverChoice::FirstFired);
  std::vector<std::string> starts = e.starts;
  std::sort(starts.begin(), starts.end());
  EXPECT_EQ(starts, (std::vector<std::string>{"(board p1 f1 n0 n1)", "(go f0 f1)", "(go f0 f2)",
                                              "(leave p0 f0 n1 n0)", "(leave p0 f2 n1 n0)",
                                              "(leave p1 f2 n1 n0)"}));
  EXPECT_EQ(e.result.h, 12.0);
}

// Lamps burn for 6 once lit; a repair needs a free hand at its start and a lamp burning
// throughout. Lamp l0 was lit at time 4 and still burns; l1 is not lit yet; the hand became
// free at 5, so a repair by either lamp starts then.
constexpr const char* kLampDomain = R"(
(define (domain lamps)
  (:requirements :typing :durative-actions)
  (:types lamp job)
  (:predicates (fresh ?l - lamp) (burning ?l - lamp) (free) (done ?j - job))
  (:durative-action light
    :parameters (?l - lamp)
    :duration (= ?duration 6)
    :condition (at start (fresh ?l))
    :effect (and (at start (not (fresh ?l))) (at start (burning ?l)) (at end (not (burning ?l)))))
  (:durative-action repair
    :parameters (?j - job ?l - lamp)
    :duration (= ?duration 2)
    :condition (and (at start (free)) (over all (burning ?l)))
    :effect (and (at start (not (free))) (at end (free)) (at end (done ?j)))))
)";
constexpr const char* kLampProblem = R"(
(define (problem one) (:domain lamps)
  (:objects l0 l1 - lamp j0 - job)
  (:init (burning l0) (fresh l1) (free))
  (:goal (done j0)))
)";

// Goal g is reached first through a chain of three quick steps (at 3.003), then by one slow
// action (at 10.001), while the graph still runs toward the other goal (at 20.001). By first
// achievers the relaxed plan takes the chain; by cheapest ones the slow action, which counts
// fewer steps (on IPC elevators-2011 the first achievers' detours through other lifts made
// every move of a lift look like a loss). The estimate is the earliest end either way.
constexpr const char* kChainDomain = R"(
(define (domain chain)
  (:requirements :durative-actions)
  (:predicates (p1) (p2) (g) (late))
  (:durative-action slow :parameters () :duration (= ?duration 10)
    :condition () :effect (at end (g)))
  (:durative-action a1 :parameters () :duration (= ?duration 1)
    :condition () :effect (at end (p1)))
  (:durative-action a2 :parameters () :duration (= ?duration 1)
    :condition (at start (p1)) :effect (at end (p2)))
  (:durative-action a3 :parameters () :duration (= ?duration 1)
    :condition (at start (p2)) :effect (at end (g)))
  (:durative-action wait :parameters () :duration (= ?duration 20)
    :condition () :effect (at end (late))))
)";

TEST(TemporalRpg, ByCheapestAchieversTheRelaxedPlanTakesFewerStepsThoughTheyComeLater) {
  constexpr const char* problem =
      "(define (problem c) (:domain chain) (:init) (:goal (and (g) (late))))";
  const Evaluated first(kChainDomain, problem);
  EXPECT_EQ(first.starts, (std::vector<std::string>{"(a1)", "(wait)", "(a2)", "(a3)"}));
  EXPECT_EQ(first.result.h, 8.0);
  const Evaluated cheapest(kChainDomain, problem, {}, detail::AchieverChoice::Cheapest);
  EXPECT_EQ(cheapest.starts, (std::vector<std::string>{"(slow)", "(wait)"}));
  EXPECT_EQ(cheapest.result.h, 4.0);
  EXPECT_NEAR(first.result.estimate, 20, 1e-9);
  EXPECT_NEAR(cheapest.result.estimate, 20, 1e-9);
}

// A fact of the state counts 0 toward an achiever's difficulty: it carries the time it became
// true (4.001 here), and the repair by l0's light would otherwise look harder than the one by
// l1, which the graph lights at 0 (IPC match-cellar: the climbs then lit a new match after
// each fuse, and the matches ran out).
TEST(TemporalRpg, AnAchieverUsingWhatTheStateHoldsIsNotHarderForTheTimeItBecameTrue) {
  const Evaluated e(kLampDomain, kLampProblem, {{"burning l0", 4.001}, {"free", 5.001}});
  std::vector<std::string> plan;
  for (const auto& s : e.result.relaxedPlan)
    plan.push_back((s.end ? "end " : "") + e.grounded.task.actions[s.action].text());
  EXPECT_EQ(plan, (std::vector<std::string>{"(repair j0 l0)", "end (repair j0 l0)"}));
  EXPECT_EQ(e.result.h, 2.0);
}

}  // namespace
}  // namespace ontoplan::planner
