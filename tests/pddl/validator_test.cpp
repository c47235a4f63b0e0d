#include <gtest/gtest.h>

#include <filesystem>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/pddl/plan.hpp"
#include "ontoplan/pddl/validator.hpp"
#include "pddl_test_data.hpp"
#include "shared_benchmarks.hpp"

using namespace ontoplan;
using namespace ontoplan::pddl;

using ontoplan::testing::kPddlData;

namespace {

class Validator : public ::testing::Test {
 protected:
  void SetUp() override {
    domain_ = parseDomainFile(kPddlData + "relay_domain.pddl");
    problem_ = parseProblemFile(kPddlData + "relay_problem.pddl", domain_);
  }
  ValidationResult run(const std::string& plan, const Problem* p = nullptr,
                       ValidationOptions o = {}) {
    return validate(domain_, p ? *p : problem_, parsePlan(plan, "plan"), o);
  }
  // The error of an invalid plan (empty when it is valid).
  std::string error(const std::string& plan, ValidationOptions o = {}) {
    auto r = run(plan, nullptr, o);
    EXPECT_EQ(r.valid, r.error.empty());
    return r.error;
  }
  Domain domain_;
  Problem problem_;
};

const char* kRelay =
    "; light first, observe 0.001 later, keep the light on until just after\n"
    "0.000: (light auv1 w2 p1) [10.002]\n"
    "0.001: (observe auv0 w1 p1) [10.000]\n";

}  // namespace

TEST_F(Validator, RequiredConcurrencyIsAccepted) {
  auto r = run(kRelay);
  EXPECT_TRUE(r.valid) << r.error;
  EXPECT_DOUBLE_EQ(r.makespan, 10.002);
  ASSERT_TRUE(r.metric);
  EXPECT_DOUBLE_EQ(*r.metric, 10.002);
  EXPECT_EQ(r.happenings, 4u);
}

TEST_F(Validator, OverAllConditionBrokenByAShortLight) {
  EXPECT_EQ(error("0.000: (light auv1 w2 p1) [5]\n0.001: (observe auv0 w1 p1) [10]\n"),
            "plan line 2, (observe auv0 w1 p1) (from 0.001 to 10.001): over all condition (lit ?p) "
            "is broken at time 5.000: (lit p1) is false");
}

// PDDL2.1 (Fox and Long 2003), as VAL reads it: an over-all condition holds on the open
// interval between the start and the end, so the light may come on with the start of the
// observation and go off with its end; the snaps of one happening must not interfere.
TEST_F(Validator, OverAllHoldsOnTheOpenIntervalBetweenTheSnaps) {
  EXPECT_EQ(error("0.000: (light auv1 w2 p1) [10]\n0.000: (observe auv0 w1 p1) [10]\n"), "");
  EXPECT_EQ(error("0.000: (light auv1 w2 p1) [10.0005]\n0.0005: (observe auv0 w1 p1) [10]\n"), "");
  EXPECT_EQ(error("0.000: (light auv1 w2 p1) [10]\n0.0005: (observe auv0 w1 p1) [10]\n"),
            "plan line 2, (observe auv0 w1 p1) (from 0.0005 to 10.0005): over all condition "
            "(lit ?p) is broken at time 10.000: (lit p1) is false");
  EXPECT_EQ(error("0.0005: (light auv1 w2 p1) [10]\n0.000: (observe auv0 w1 p1) [10]\n"),
            "plan line 2, (observe auv0 w1 p1) (from 0.000 to 10.000): over all condition "
            "(lit ?p) is broken at time 0.000: (lit p1) is false");
}

TEST_F(Validator, SnapsOfOneHappeningMustNotInterfere) {
  // The move's start deletes what the observation's start needs: at one time, a mutex.
  EXPECT_EQ(error("0.000: (light auv1 w2 p1) [20]\n0.000: (observe auv0 w1 p1) [10]\n"
                  "0.000: (move auv0 w1 w3) [5]\n"),
            "time 0.000: the start of (observe auv0 w1 p1) and the start of (move auv0 w1 w3) "
            "happen together and interfere on (at auv0 w1)");
  // Events within a tenth of the tolerance are one happening (VAL's grouping).
  EXPECT_EQ(error("0.000: (light auv1 w2 p1) [20]\n0.000: (observe auv0 w1 p1) [10]\n"
                  "0.00005: (move auv0 w1 w3) [5]\n"),
            "time 0.000: the start of (observe auv0 w1 p1) and the start of (move auv0 w1 w3) "
            "happen together and interfere on (at auv0 w1)");
  // The over-all condition (at ?v ?w) of the observation is no part of its end snap: the
  // vehicle may leave as the observation ends (VAL alike), not before.
  EXPECT_EQ(error("0.000: (light auv1 w2 p1) [20]\n0.000: (observe auv0 w1 p1) [10]\n"
                  "10.000: (move auv0 w1 w3) [5]\n"),
            "");
  // Further apart than a tenth of the tolerance they are two happenings in time order,
  // however close.
  EXPECT_EQ(error("0.000: (light auv1 w2 p1) [20]\n0.000: (observe auv0 w1 p1) [10]\n"
                  "9.9995: (move auv0 w1 w3) [5]\n"),
            "plan line 2, (observe auv0 w1 p1) (from 0.000 to 10.000): over all condition (at "
            "?v ?w) is broken at time 9.9995: (at auv0 w1) is false");
}

TEST_F(Validator, ConditionsAtStartAndAtEnd) {
  EXPECT_EQ(error("0.000: (light auv1 w2 p1) [20]\n0.001: (observe auv0 w2 p1) [10]\n"),
            "plan line 2, (observe auv0 w2 p1), time 0.001: at start condition (at ?v ?w) does "
            "not hold: (at auv0 w2) is false");
  // auv0 leaves w1 at 0 (move starts): the observation from w1 cannot start at 1.
  EXPECT_EQ(error("0.000: (move auv0 w1 w3) [5]\n0.000: (light auv1 w2 p1) [20]\n"
                  "1.000: (observe auv0 w1 p1) [10]\n"),
            "plan line 3, (observe auv0 w1 p1), time 1.000: at start condition (at ?v ?w) does "
            "not hold: (at auv0 w1) is false");
}

TEST_F(Validator, DurationsAgainstTheirConstraints) {
  EXPECT_EQ(error("0.000: (light auv1 w2 p1) [10.002]\n0.001: (observe auv0 w1 p1) [9]\n"),
            "plan line 2, (observe auv0 w1 p1), time 0.001: the duration 9.000 breaks (= "
            "?duration 10), which is 10 here");
  EXPECT_EQ(error("0.000: (move auv0 w1 w3) [5.2]\n"),
            "plan line 1, (move auv0 w1 w3), time 0.000: the duration 5.200 breaks (= ?duration "
            "(distance ?a ?b)), which is 5 here");
  // Rounded durations pass within the tolerance; a whole 0.001 off does not (VAL alike).
  EXPECT_EQ(error("0.000: (move auv0 w1 w3) [5.0004]\n"),
            "the goal does not hold at the end of the plan: (observed p1) is false");
  EXPECT_NE(error("0.000: (move auv0 w1 w3) [4.9989]\n"), "");
  EXPECT_EQ(error("0.000: (light auv1 w2 p1) [0]\n"),
            "plan line 1, (light auv1 w2 p1): the duration must be positive, not 0.000");
  EXPECT_EQ(error("0.000: (light auv1 w2 p1)\n"),
            "plan line 1, (light auv1 w2 p1): a durative action needs a [duration]");
}

// Duration constraints (PDDL2.1 has no strict ones) and numeric conditions with VAL's
// arithmetic, except that a strict comparison in a condition is strict (VAL reads > as >=).
TEST(ValidatorArithmetic, DurationsAndComparisonsAsValReadsThem) {
  Domain d = parseDomain(R"((define (domain dur) (:requirements :durative-actions :fluents
      :duration-inequalities) (:predicates (done))
    (:functions (x))
    (:durative-action ge :parameters () :duration (>= ?duration 5) :condition ()
      :effect (at end (done)))
    (:durative-action le :parameters () :duration (<= ?duration 5) :condition ()
      :effect (at end (done)))
    (:durative-action eq :parameters () :duration (= ?duration 5) :condition ()
      :effect (at end (done)))
    (:action need-one :parameters () :precondition (>= (x) 1) :effect (done))
    (:action need-more :parameters () :precondition (> (x) 1) :effect (done))))",
                         "dur.pddl");
  auto problem = [&](double x) {
    return parseProblem("(define (problem p) (:domain dur) (:init (= (x) " + std::to_string(x) +
                            ")) (:goal (done)))",
                        d, "p.pddl");
  };
  Problem one = problem(1);
  auto valid = [&](const std::string& plan, const Problem& p) {
    return validate(d, p, parsePlan(plan, "plan")).valid;
  };
  EXPECT_TRUE(valid("0: (ge) [4.9995]", one));
  EXPECT_FALSE(valid("0: (ge) [4.998]", one));
  EXPECT_TRUE(valid("0: (le) [5.0009]", one));
  EXPECT_FALSE(valid("0: (le) [5.002]", one));
  EXPECT_TRUE(valid("0: (eq) [5.0009]", one));
  EXPECT_FALSE(valid("0: (eq) [5.0011]", one));
  // A bound met within 0.0001 holds (>=, <=, =), as in VAL; > is strict.
  EXPECT_TRUE(valid("0: (need-one)", problem(0.99995)));
  EXPECT_FALSE(valid("0: (need-one)", problem(0.9998)));
  EXPECT_FALSE(valid("0: (need-more)", one));
  EXPECT_TRUE(valid("0: (need-more)", problem(1.00001)));
}

// The makespan is the last start, end or instantaneous action: a timed initial literal after it
// does not count (the validator said 10, the planner 8: one definition now).
TEST(ValidatorMakespan, ATimedLiteralAfterTheLastActionDoesNotCount) {
  const std::string planner = std::string(ONTOPLAN_TEST_DATA) + "/planner/";
  Domain d = parseDomainFile(planner + "window_domain.pddl");
  Problem p = parseProblemFile(planner + "window_problem.pddl", d);
  auto r = validate(d, p, parsePlan("5: (pass) [3]", "plan"));
  EXPECT_TRUE(r.valid) << r.error;
  EXPECT_DOUBLE_EQ(r.makespan, 8);
}

TEST_F(Validator, StepsThatDoNotGround) {
  EXPECT_EQ(error("0.000: (fly auv1 w2)\n"), "plan line 1: the domain has no action 'fly'");
  EXPECT_EQ(error("0.000: (light auv1 w2) [1]\n"),
            "plan line 1, (light auv1 w2): light takes 3 arguments, the plan gives 2");
  EXPECT_EQ(error("0.000: (light auv1 w9 p1) [1]\n"),
            "plan line 1, (light auv1 w9 p1): 'w9' is not an object of the problem");
  EXPECT_EQ(error("0.000: (light w2 auv1 p1) [1]\n"),
            "plan line 1, (light w2 auv1 p1): 'w2' is not of the type of ?v (vehicle)");
}

// Each failure says what kind of check failed, so that callers need not read the sentence:
// the executor told new goals from a broken plan by finding "goal" in it, which an object
// named goal_3 in any other error would have fooled.
TEST_F(Validator, EachFailureHasItsKind) {
  auto kind = [&](const std::string& plan) { return run(plan).failure; };
  EXPECT_EQ(kind(kRelay), ValidationFailure::None);
  EXPECT_EQ(kind("0.000: (fly auv1 w2)\n"), ValidationFailure::Plan);
  EXPECT_EQ(kind("0.000: (light auv1 w2 p1)\n"), ValidationFailure::Plan);
  EXPECT_EQ(kind("0.000: (move auv0 w1 w3) [5.2]\n"), ValidationFailure::Duration);
  EXPECT_EQ(kind("0.000: (light auv1 w2 p1) [20]\n0.001: (observe auv0 w2 p1) [10]\n"),
            ValidationFailure::Condition);
  EXPECT_EQ(kind("0.000: (light auv1 w2 p1) [5]\n0.001: (observe auv0 w1 p1) [10]\n"),
            ValidationFailure::Invariant);
  EXPECT_EQ(kind("0.000: (light auv1 w2 p1) [20]\n0.000: (observe auv0 w1 p1) [10]\n"
                 "0.000: (move auv0 w1 w3) [5]\n"),
            ValidationFailure::Interference);
  EXPECT_EQ(kind(""), ValidationFailure::Goal);
}

TEST_F(Validator, GoalAndStrictNumericComparisons) {
  EXPECT_EQ(error(""), "the goal does not hold at the end of the plan: (observed p1) is false");
  // VAL treats (> (moves) 0) as >= and calls the empty plan valid; it is not.
  Problem strict = parseProblem(R"((define (problem s) (:domain relay)
    (:objects auv0 - vehicle w1 w3 - waypoint)
    (:init (at auv0 w1) (connected w1 w3) (= (distance w1 w3) 5) (= (moves) 0))
    (:goal (> (moves) 0))))",
                                domain_, "s.pddl");
  auto r = run("", &strict);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.error,
            "the goal does not hold at the end of the plan: (> (moves) 0) is false (0 "
            "against 0)");
  r = run("0.000: (move auv0 w1 w3) [5]\n", &strict);
  EXPECT_TRUE(r.valid) << r.error;
  EXPECT_DOUBLE_EQ(r.makespan, 5);
}

TEST(PlanFile, ReadsAndWritesTheFormatPlannersUse) {
  Plan p = parsePlan(
      "; comment\n\n0.000: (Light AUV1 w2 p1)  [10.002] ; trailing\n"
      "0.001:(observe auv0 w1 p1)[10]\n5: (recharge auv0)\n");
  ASSERT_EQ(p.steps.size(), 3u);
  EXPECT_EQ(p.steps[0].action, "light");
  EXPECT_EQ(p.steps[0].args, (std::vector<std::string>{"auv1", "w2", "p1"}));
  EXPECT_EQ(p.steps[0].line, 3u);
  EXPECT_FALSE(p.steps[2].duration);
  EXPECT_EQ(writePlan(p),
            "0.000: (light auv1 w2 p1) [10.002]\n0.001: (observe auv0 w1 p1) [10.000]\n"
            "5.000: (recharge auv0)\n");
  EXPECT_EQ(formatTime(1.0 / 3), "0.3333333333333333");
  EXPECT_EQ(formatTime(-0.0), "0.000");  // not "-0.000"
  try {
    parsePlan("0.000 (a)\nx: (b)\n1: (c\n2: (d) [-1]\n", "p.plan");
    FAIL();
  } catch (const base::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 4u);
    EXPECT_EQ(e.diagnostics()[0].format(), "p.plan:1:7: expected ':' after the start time");
    EXPECT_EQ(e.diagnostics()[1].format(), "p.plan:2:1: expected a start time");
    EXPECT_EQ(e.diagnostics()[2].format(), "p.plan:3:6: expected ')' to close the action");
    EXPECT_EQ(e.diagnostics()[3].format(), "p.plan:4:12: a duration cannot be negative");
  }
}

// inf, infinity and nan read as numbers made validation loop forever; 1e400 too large.
TEST(PlanFile, RefusesTimesAndDurationsThatAreNotFiniteNumbers) {
  try {
    parsePlan("inf: (a x) [1]\n0: (a x) [nan]\n0: (b) [infinity]\n1e400: (c)\n", "p.plan");
    FAIL();
  } catch (const base::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 4u);
    EXPECT_EQ(e.diagnostics()[0].format(),
              "p.plan:1:1: a start time must be a finite number, not 'inf'");
    EXPECT_EQ(e.diagnostics()[1].format(),
              "p.plan:2:11: a duration must be a finite number, not 'nan'");
    EXPECT_EQ(e.diagnostics()[2].format(),
              "p.plan:3:9: a duration must be a finite number, not 'infinity'");
    EXPECT_EQ(e.diagnostics()[3].format(), "p.plan:4:1: a start time too large for a double");
  }
}

TEST(PlanFile, LastPlanOfAPlannerLog) {
  Plan p = parseLastPlanInLog(
      "Initial heuristic = 3\n; Plan found with metric 20\n0.000: (a x) [20.000]\n\n"
      "b (1.000 | 5.000)\n; Plan found with metric 10\n0.000: (b x) [5.000]\n; note\n"
      "5.001: (c x) [5.000]\n\n;;;; Solution Found\n");
  ASSERT_EQ(p.steps.size(), 2u);
  EXPECT_EQ(p.steps[0].action, "b");
  EXPECT_EQ(p.steps[1].line, 9u);
  EXPECT_THROW(parseLastPlanInLog("no plan here\n"), base::InputError);
}

// The PANDORA project's own mission problem and POPF's plan for it, from the planner's log.
// Every step grounds and every duration fits (within the 0.001 that POPF's printing rounds
// to), but turn_valve assigns (valve_state ?a) from (valve_goal ?a), which Mission0 never
// defines: reading an undefined fluent makes the plan invalid in PDDL2.1, and we say so.
TEST(PddlConformance, PandoraMissionPlanReadsAnUndefinedFluent) {
  std::string dir = (test_support::sharedBenchmarks() / "auv-pandora").string() + "/";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "no " << dir;
  Domain d = parseDomainFile(dir + "pandora_domain_persistent.pddl");
  Problem p = parseProblemFile(dir + "pandora_problem_Mission0.pddl", d);
  Plan plan = parseLastPlanInLog(base::readFile(dir + "plan_Mission0.pddl"), "plan_Mission0.pddl");
  auto r = validate(d, p, plan);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.error, "time 198.716: (valve_goal valve_000) has no value");
  EXPECT_EQ(plan.steps.size(), 12u);
  std::printf("Mission0: %zu steps, makespan %.3f, %s\n", plan.steps.size(), r.makespan,
              r.valid ? "valid" : r.error.c_str());
}
