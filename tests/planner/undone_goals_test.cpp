// Goals that the end of an open action will delete: not reached yet, for the relaxed plan,
// for the climbs' distance to the goals and for the lookahead's order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/pddl/validator.hpp"
#include "ontoplan/planner/grounder.hpp"
#include "ontoplan/planner/planner.hpp"
#include "rpg_scene.hpp"

namespace ontoplan::planner {
namespace {

// Arming an item takes 5 and gives `first` at its end, where it also takes `second` away;
// `second` comes from following the armed item (4), which can start only while it is armed
// and tracks the item while it runs; a check (1) of a tracked item gives `third` and takes
// `first` (Cushing's shape). So the follow must end after the arming does: it starts at
// 1.001 at the earliest, and each item is done at 5.001. `once` items can be followed only
// one time.
constexpr const char* kRelayDomain = R"(
(define (domain relay)
  (:requirements :typing :durative-actions)
  (:types item)
  (:predicates (fresh ?i - item) (armed ?i - item) (tracked ?i - item) (ticket ?i - item)
               (once ?i - item) (first ?i - item) (second ?i - item) (third ?i - item))
  (:durative-action arm
    :parameters (?i - item)
    :duration (= ?duration 5)
    :condition (at start (fresh ?i))
    :effect (and (at start (armed ?i)) (at start (not (fresh ?i)))
                 (at end (not (armed ?i))) (at end (first ?i)) (at end (not (second ?i)))))
  (:durative-action follow
    :parameters (?i - item)
    :duration (= ?duration 4)
    :condition (and (at start (armed ?i)) (at start (ticket ?i)))
    :effect (and (at start (tracked ?i)) (at end (not (tracked ?i))) (at end (second ?i))))
  (:durative-action follow-once
    :parameters (?i - item)
    :duration (= ?duration 4)
    :condition (and (at start (armed ?i)) (at start (once ?i)))
    :effect (and (at start (not (once ?i))) (at start (tracked ?i)) (at end (not (tracked ?i)))
                 (at end (second ?i))))
  (:durative-action check
    :parameters (?i - item)
    :duration (= ?duration 1)
    :condition (at start (tracked ?i))
    :effect (and (at end (not (first ?i))) (at end (third ?i)))))
)";

/// The relay domain with `problem`.
struct Relay : test::RpgScene {
  explicit Relay(const std::string& problem) : RpgScene(kRelayDomain, problem) {}
};

/// Arms x, follows it by `follow`, and checks it while it is tracked (the check ends, the
/// arming and the follow stay open).
void armFollowAndCheck(Relay& r, const std::string& follow) {
  r.start("(arm x)");
  r.start(follow);
  r.start("(check x)");
  r.end("(check x)");
}

constexpr const char* kOneItem = R"(
(define (problem one) (:domain relay)
  (:objects x - item)
  (:init (fresh x) (ticket x))
  (:goal (and (first x) (second x) (third x))))
)";

TEST(UndoneGoals, AGoalThatAnOpenEndWillDeleteMustBeGivenAgainInTheRelaxedPlan) {
  Relay early(kOneItem);
  armFollowAndCheck(early, "(follow x)");
  early.end("(follow x)");  // second holds now; the arming's end will take it away
  const auto r = early.evaluate();
  ASSERT_FALSE(std::isinf(r.h));
  // The arming's end, and a second follow (start and end) after it. Counting `second` as
  // reached, the relaxed plan was the arming's end alone (h 1), lower than in the order
  // that leads to the shortest plan, below.
  EXPECT_EQ(r.h, 3);
  EXPECT_EQ(early.relaxedStarts(r), (std::vector<std::string>{"(follow x)"}));

  Relay late(kOneItem);
  armFollowAndCheck(late, "(follow x)");
  late.end("(arm x)");  // first holds, nothing open undoes it; second comes at the follow's end
  const auto l = late.evaluate();
  EXPECT_EQ(l.h, 1);
  EXPECT_TRUE(late.relaxedStarts(l).empty());
}

constexpr const char* kOnceItem = R"(
(define (problem once) (:domain relay)
  (:objects x - item)
  (:init (fresh x) (once x))
  (:goal (and (first x) (second x) (third x))))
)";

TEST(UndoneGoals, WhereNothingCanGiveItAgainTheStateIsADeadEnd) {
  Relay r(kOnceItem);
  armFollowAndCheck(r, "(follow-once x)");
  r.end("(follow-once x)");
  // The arming must end before the plan does, and then `second` is gone for good.
  EXPECT_TRUE(std::isinf(r.evaluate().h));
  // The same steps with the arming ended first: nothing is lost.
  Relay ok(kOnceItem);
  armFollowAndCheck(ok, "(follow-once x)");
  ok.end("(arm x)");
  EXPECT_EQ(ok.evaluate().h, 1);
}

TEST(UndoneGoals, TheFirstPlanEndsEachFollowAfterItsArming) {
  // Seven items: with fewer, the climbs found the shortest plan before as well.
  std::string objects, init, goal;
  for (int k = 0; k < 7; ++k) {
    const std::string i = "i" + std::to_string(k);
    objects += " " + i;
    init += " (fresh " + i + ") (ticket " + i + ")";
    goal += " (first " + i + ") (second " + i + ") (third " + i + ")";
  }
  const auto domain = pddl::parseDomain(kRelayDomain);
  const auto problem =
      pddl::parseProblem("(define (problem seven) (:domain relay) (:objects" + objects +
                             " - item) (:init" + init + ") (:goal (and" + goal + ")))",
                         domain);
  PlannerOptions o;
  o.firstPlanOnly = true;
  const auto r = plan(domain, problem, o);
  ASSERT_EQ(r.status, PlanStatus::Solved) << r.reason;
  ASSERT_TRUE(r.plan);
  const auto v = pddl::validate(domain, problem, *r.plan);
  EXPECT_TRUE(v.valid) << v.error;
  // Every arming at 0 and every follow ending just after it: 5.001, the shortest, with three
  // actions an item. The lookahead along the relaxed plan, in its order, ended one follow at
  // 4.001 and followed that item again: 8.002, 22 actions.
  EXPECT_NEAR(r.makespan, 5.001, 1e-9);
  EXPECT_EQ(r.plan->steps.size(), 21u);
}

}  // namespace
}  // namespace ontoplan::planner
