// Removing the steps a valid plan does not need.
#include "../../planner/src/redundant_steps.hpp"

#include <gtest/gtest.h>

#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/planner/planner.hpp"

namespace ontoplan::planner {
namespace {

constexpr const char* kDomain = R"(
(define (domain lamp)
  (:requirements :typing :durative-actions)
  (:types place)
  (:predicates (at ?p - place) (road ?from ?to - place) (lit))
  (:durative-action go
    :parameters (?from ?to - place)
    :duration (= ?duration 2)
    :condition (and (at start (at ?from)) (at start (road ?from ?to)))
    :effect (and (at start (not (at ?from))) (at end (at ?to))))
  (:durative-action light
    :parameters ()
    :duration (= ?duration 1)
    :condition (and)
    :effect (at end (lit))))
)";
constexpr const char* kProblem = R"(
(define (problem p) (:domain lamp)
  (:objects a b c - place)
  (:init (at a) (road a b) (road b a) (road b c))
  (:goal (and (at b))))
)";

TEST(RedundantSteps, StepsTheGoalDoesNotNeedAreRemovedTheRestKept) {
  const auto domain = pddl::parseDomain(kDomain);
  const auto problem = pddl::parseProblem(kProblem, domain);
  // A light nothing needs, and a trip b -> a -> b that ends where it began.
  auto plan = pddl::parsePlan(
      "0.000: (light) [1.000]\n0.000: (go a b) [2.000]\n2.001: (go b a) [2.000]\n"
      "4.002: (go a b) [2.000]\n");
  pddl::ValidationOptions options;
  ASSERT_TRUE(pddl::validate(domain, problem, plan, options).valid);
  // Each leg of the trip is needed as long as the other is there (without either the plan
  // fails), and steps go one at a time: only the light goes.
  EXPECT_EQ(detail::removeRedundantSteps(domain, problem, plan, options), 1u);
  ASSERT_EQ(plan.steps.size(), 3u);
  for (const auto& s : plan.steps) EXPECT_EQ(s.action, "go");
  EXPECT_TRUE(pddl::validate(domain, problem, plan, options).valid);
}

TEST(RedundantSteps, ThePlannerReturnsNoStepItDoesNotNeed) {
  const auto domain = pddl::parseDomain(kDomain);
  const auto problem = pddl::parseProblem(kProblem, domain);
  PlannerOptions options;
  options.stop.timeLimitSeconds = 5;
  const auto r = plan(domain, problem, options);
  ASSERT_TRUE(r.plan);
  // Every step is needed: without any one of them the plan fails or gets worse.
  for (std::size_t k = 0; k < r.plan->steps.size(); ++k) {
    auto without = *r.plan;
    without.steps.erase(without.steps.begin() + static_cast<std::ptrdiff_t>(k));
    const auto check = pddl::validate(domain, problem, without, {});
    EXPECT_TRUE(!check.valid || check.makespan > r.makespan) << k;
  }
}

}  // namespace
}  // namespace ontoplan::planner
