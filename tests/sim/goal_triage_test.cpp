// Goal triage: which goals a plan reaches alone, and the problem without the others.
#include "../../sim/src/goal_triage.hpp"

#include <gtest/gtest.h>

#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/pddl/writer.hpp"

namespace ontoplan::sim {
namespace {

// A robot that can go from a to b and from a to c, but never back: b and c are each reachable
// alone, not both; d has no way in at all.
constexpr const char* kDomain = R"(
(define (domain oneway)
  (:requirements :typing :durative-actions)
  (:types place)
  (:predicates (at ?p - place) (road ?from ?to - place) (visited ?p - place))
  (:durative-action go
    :parameters (?from ?to - place)
    :duration (= ?duration 2)
    :condition (and (at start (at ?from)) (at start (road ?from ?to)))
    :effect (and (at start (not (at ?from))) (at end (at ?to)) (at end (visited ?to)))))
)";
constexpr const char* kProblem = R"(
(define (problem p) (:domain oneway)
  (:objects a b c d - place)
  (:init (at a) (road a b) (road a c))
  (:goal (and (visited b) (visited d))))
)";

TEST(GoalTriage, GoalsNoPlanReachesAloneAreNamed) {
  const auto domain = pddl::parseDomain(kDomain);
  const auto problem = pddl::parseProblem(kProblem, domain);
  planner::StopConditions limits;
  limits.timeLimitSeconds = 5;
  const auto verdicts = detail::triageGoals(domain, problem, limits);
  ASSERT_EQ(verdicts.size(), 2u);
  EXPECT_EQ(verdicts[0].goal, "(visited b)");
  EXPECT_TRUE(verdicts[0].reachable);
  EXPECT_EQ(verdicts[1].goal, "(visited d)");
  EXPECT_FALSE(verdicts[1].reachable);
  EXPECT_NE(verdicts[1].reason.find("no plan reaches it"), std::string::npos);

  const auto rest = detail::withoutGoals(problem, {"(visited d)"});
  ASSERT_TRUE(rest.goal);
  EXPECT_EQ(pddl::toString(*rest.goal), "(and (visited b))");
  planner::PlannerOptions options;
  options.stop = limits;
  EXPECT_TRUE(planner::plan(domain, rest, options).plan);
  EXPECT_EQ(pddl::toString(*detail::withGoals(problem, {"(visited b)"}).goal), "(and (visited b))");
  EXPECT_TRUE(verdicts[1].proved);  // no action adds (visited d): grounding proves it
  EXPECT_FALSE(planner::plan(domain, problem, options).plan);
}

TEST(GoalTriage, GoalsReachableOnlyOneAtATimeAreEachReachable) {
  const auto domain = pddl::parseDomain(kDomain);
  std::string text = kProblem;
  text.replace(text.find("(visited d)"), 11, "(visited c)");
  const auto problem = pddl::parseProblem(text, domain);
  planner::StopConditions limits;
  limits.timeLimitSeconds = 5;
  const auto verdicts = detail::triageGoals(domain, problem, limits);
  ASSERT_EQ(verdicts.size(), 2u);
  EXPECT_TRUE(verdicts[0].reachable);
  EXPECT_TRUE(verdicts[1].reachable);  // jointly impossible, but triage only drops what is
                                       // impossible alone
}

TEST(GoalTriage, AGoalLeftOutOnOneRoadmapIsTriedAgainOnAnother) {
  const auto domain = pddl::parseDomain(kDomain);
  planner::StopConditions limits;
  limits.timeLimitSeconds = 5;
  planner::PlannerOptions options;
  options.stop = limits;
  detail::LeftOutGoals leftOut;
  const auto verdicts = detail::triageGoals(domain, pddl::parseProblem(kProblem, domain), limits);
  for (const auto& v : verdicts)
    if (!v.reachable && v.proved) leftOut.add(v.goal, v.reason, 7);
  ASSERT_EQ(leftOut.goals(), std::vector<std::string>{"(visited d)"});
  EXPECT_EQ(leftOut.reasonFor("d"), verdicts[1].reason);
  EXPECT_FALSE(leftOut.reasonFor("b"));
  // The same roadmap: nothing to try again, and the problem still leaves d out.
  EXPECT_TRUE(leftOut.readmit(7).empty());
  EXPECT_FALSE(leftOut.empty());
  // A road to d appears: the roadmap is another one, d is tried again and now reached.
  std::string text = kProblem;
  text.replace(text.find("(road a c)"), 10, "(road a c) (road b d)");
  const auto wider = pddl::parseProblem(text, domain);
  const auto readmitted = leftOut.readmit(8);
  ASSERT_EQ(readmitted.size(), 1u);
  EXPECT_EQ(readmitted[0].goal, "(visited d)");
  EXPECT_EQ(readmitted[0].roadmap, 7u);
  EXPECT_TRUE(leftOut.empty());
  EXPECT_FALSE(leftOut.reasonFor("d"));
  EXPECT_TRUE(planner::plan(domain, detail::withoutGoals(wider, leftOut.goals()), options).plan);
  // Two goals proved on different roadmaps: only the one from another roadmap comes back.
  leftOut.add("(visited d)", "no way in", 8);
  leftOut.add("(visited e)", "no way in", 9);
  const auto back = leftOut.readmit(9);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].goal, "(visited d)");
  EXPECT_EQ(leftOut.goals(), std::vector<std::string>{"(visited e)"});
}

}  // namespace
}  // namespace ontoplan::sim
