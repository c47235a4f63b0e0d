// Applying snaps: what a step reads and changes (its footprint), and that steps with the same
// footprint share one.
#include "../../planner/src/snap_transition.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/planner/grounder.hpp"

namespace ontoplan::planner {
namespace {

// A lamp switched on by a press that also marks it pressed (whether or not it was before), a
// counter that each press increases, and wires that can be cut (so that they are no static
// fact, which grounding would fold away).
constexpr const char* kPressDomain = R"(
(define (domain lamp)
  (:requirements :typing :durative-actions :fluents)
  (:types lamp)
  (:predicates (on ?l - lamp) (pressed ?l - lamp) (wired ?l - lamp))
  (:functions (presses))
  (:durative-action press
    :parameters (?l - lamp)
    :duration (= ?duration 2)
    :condition (and (at start (wired ?l)) (over all (wired ?l)))
    :effect (and (at start (pressed ?l)) (at end (on ?l)) (at end (increase (presses) 1))))
  (:action unpress
    :parameters (?l - lamp)
    :precondition (pressed ?l)
    :effect (and (not (pressed ?l)) (not (on ?l))))
  (:action cut
    :parameters (?l - lamp)
    :precondition (wired ?l)
    :effect (not (wired ?l))))
)";
constexpr const char* kPressProblem = R"(
(define (problem p) (:domain lamp)
  (:objects a b - lamp)
  (:init (wired a) (wired b) (pressed b) (= (presses) 0))
  (:goal (and (on a) (on b))))
)";

class SnapTransitionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    domain_ = pddl::parseDomain(kPressDomain);
    problem_ = pddl::parseProblem(kPressProblem, domain_);
    grounded_ = ground(domain_, problem_);
  }
  const Task& task() const { return grounded_.task; }
  std::uint32_t action(const std::string& text) const {
    for (std::uint32_t a = 0; a < task().actions.size(); ++a)
      if (task().actions[a].text() == text) return a;
    ADD_FAILURE() << "no ground action " << text;
    return 0;
  }
  FactId fact(const std::string& text) const {
    for (FactId f = 0; f < task().facts.size(); ++f)
      if (task().facts[f] == text) return f;
    ADD_FAILURE() << "no fact " << text;
    return 0;
  }
  static bool has(const std::vector<FactId>& v, FactId f) {
    return std::find(v.begin(), v.end(), f) != v.end();
  }

  pddl::Domain domain_;
  pddl::Problem problem_;
  GroundingResult grounded_;
};

TEST_F(SnapTransitionTest, AStepReadsItsConditionsAndChangesOnlyWhatItsEffectsChange) {
  detail::SnapTransition transition(task());
  const detail::State init = detail::initialState(task());
  detail::State afterA, afterB;
  detail::Step a, b;
  ASSERT_TRUE(transition.apply(init, detail::StepKind::Start, action("(press a)"), 0, afterA, a));
  ASSERT_TRUE(transition.apply(init, detail::StepKind::Start, action("(press b)"), 0, afterB, b));
  // (press a) makes a pressed; b was pressed already: its effect only touches the fact.
  EXPECT_TRUE(has(a.changes(), fact("pressed a")));
  EXPECT_FALSE(has(a.reads(), fact("pressed a")));
  EXPECT_TRUE(has(a.reads(), fact("wired a")));
  EXPECT_FALSE(has(b.changes(), fact("pressed b")));
  EXPECT_TRUE(has(b.reads(), fact("pressed b")));
  EXPECT_TRUE(has(b.touches(), fact("pressed b")));
  EXPECT_TRUE(a.invariantReads().empty());  // (wired a) is an at-start condition too

  // The end increases the counter: an additive write, no fluent read.
  detail::State ended;
  detail::Step end;
  ASSERT_TRUE(transition.apply(afterA, detail::StepKind::End, 0, 1, ended, end));
  EXPECT_TRUE(has(end.changes(), fact("on a")));
  EXPECT_EQ(end.additiveWrites().size(), 1u);
  EXPECT_TRUE(end.otherWrites().empty());
  EXPECT_TRUE(end.fluentReads().empty());
  EXPECT_TRUE(has(end.invariantReads(), fact("wired a")));
  EXPECT_EQ(end.minDuration, 2);
}

TEST_F(SnapTransitionTest, StepsOfOneSnapThatChangeTheSameFactsShareOneFootprint) {
  detail::SnapTransition transition(task());
  const detail::State init = detail::initialState(task());
  const auto press = action("(press a)");
  detail::State s1, s2, s3;
  detail::Step first, again, touching;
  ASSERT_TRUE(transition.apply(init, detail::StepKind::Start, press, 0, s1, first));
  // The same snap in the same kind of state (a not pressed; here after b's unpress).
  detail::State unpressed;
  detail::Step u;
  ASSERT_TRUE(
      transition.apply(init, detail::StepKind::Instant, action("(unpress b)"), 0, unpressed, u));
  ASSERT_TRUE(transition.apply(unpressed, detail::StepKind::Start, press, 1, s2, again));
  EXPECT_EQ(first.footprint.get(), again.footprint.get());
  // Where a is pressed already, the start changes nothing: another footprint, and the first
  // one is left as it was.
  detail::State pressed = init;
  pressed.facts.set(fact("pressed a"));
  ASSERT_TRUE(transition.apply(pressed, detail::StepKind::Start, press, 0, s3, touching));
  EXPECT_NE(first.footprint.get(), touching.footprint.get());
  EXPECT_TRUE(has(touching.touches(), fact("pressed a")));
  EXPECT_TRUE(has(first.changes(), fact("pressed a")));
  EXPECT_TRUE(first.touches().empty());
  // A step never made (the root's) reads and changes nothing.
  const detail::Step none;
  EXPECT_TRUE(none.reads().empty());
  EXPECT_TRUE(none.changes().empty());
}

}  // namespace
}  // namespace ontoplan::planner
