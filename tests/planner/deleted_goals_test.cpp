// Goals that hold in the state and that the relaxed plan deletes: with repairDeletedGoals the
// relaxed plan gives them again (TemporalRpg::repairDeletedGoals).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/pddl/validator.hpp"
#include "ontoplan/planner/grounder.hpp"
#include "ontoplan/planner/planner.hpp"
#include "rpg_scene.hpp"

namespace ontoplan::planner {
namespace {

// A walker who must end at home and work at a site: walking there takes `at home` away, as a
// driver who boards a truck leaves the place he must end at.
constexpr const char* kWalkerDomain = R"(
(define (domain walker)
  (:requirements :typing :durative-actions)
  (:types place)
  (:predicates (at ?p - place) (road ?a ?b - place) (site ?p - place) (done ?p - place))
  (:durative-action walk
    :parameters (?a ?b - place)
    :duration (= ?duration 2)
    :condition (and (at start (at ?a)) (at start (road ?a ?b)))
    :effect (and (at start (not (at ?a))) (at end (at ?b))))
  (:durative-action work
    :parameters (?p - place)
    :duration (= ?duration 1)
    :condition (and (over all (at ?p)) (at start (site ?p)))
    :effect (at end (done ?p))))
)";

/// The walker at home, with this goal.
struct Walker : test::RpgScene {
  explicit Walker(const std::string& goal)
      : RpgScene(kWalkerDomain,
                 "(define (problem p) (:domain walker) (:objects home field far - place)"
                 " (:init (at home) (site field) (road home field) (road field home)"
                 " (road field far) (road far home))"
                 " (:goal (and " +
                     goal + ")))") {}
  /// Walks from a to b, start and end.
  void walk(const std::string& a, const std::string& b) {
    const std::string text = "(walk " + a + " " + b + ")";
    start(text);
    end(text);
  }
};

TEST(DeletedGoals, AGoalTheRelaxedPlanTakesAwayIsGivenAgain) {
  Walker w("(at home) (done field)");
  // Without the repair: walk to the field and work there (4 snaps), `at home` counted as
  // done though the walk takes it away.
  const auto plain = w.evaluate(false);
  EXPECT_EQ(plain.h, 4);
  EXPECT_EQ(w.relaxedStarts(plain),
            (std::vector<std::string>{"(walk home field)", "(work field)"}));
  // With it, the walk back as well: the first walk the graph saw reaching home again.
  const auto repaired = w.evaluate(true);
  EXPECT_EQ(repaired.h, 6);
  auto starts = w.relaxedStarts(repaired);
  std::sort(starts.begin(), starts.end());
  EXPECT_EQ(starts,
            (std::vector<std::string>{"(walk field home)", "(walk home field)", "(work field)"}));
}

TEST(DeletedGoals, TheWayOutIsNoLongerAPlateau) {
  // At home the repaired estimate is 6, at the field (home no longer held, so nothing to
  // repair) 4: walking out lowers it. Without the repair both are 4.
  Walker w("(at home) (done field)");
  const double atHome = w.evaluate(true).h, atHomePlain = w.evaluate(false).h;
  w.walk("home", "field");
  EXPECT_EQ(w.evaluate(true).h, 4);
  EXPECT_EQ(w.evaluate(false).h, 4);
  EXPECT_GT(atHome, w.evaluate(true).h);
  EXPECT_EQ(atHomePlain, w.evaluate(false).h);
}

TEST(DeletedGoals, NothingChangesWhereNoHeldGoalIsDeleted) {
  // The goal at home is not held (the walker is at the field), or no goal is deleted.
  Walker away("(at home) (done field)");
  away.walk("home", "field");
  EXPECT_EQ(away.evaluate(true).h, away.evaluate(false).h);
  Walker stay("(at home)");
  EXPECT_EQ(stay.evaluate(true).h, 0);
  EXPECT_EQ(stay.evaluate(false).h, 0);
}

TEST(DeletedGoals, ThePlannerWithTheRepairFindsTheShortestPlan) {
  // Out to the field (2), work (1), back by the short road (2), one after the other: 5, the
  // shortest (the work starts as the walk gives its invariant, the walk back as the work
  // ends), for both settings; the plans are checked by the validator.
  for (bool repair : {false, true}) {
    Walker w("(at home) (done field)");
    PlannerOptions o;
    o.repairDeletedGoals = repair;
    const auto r = plan(w.domain, w.parsed, o);
    ASSERT_EQ(r.status, PlanStatus::Solved) << r.reason;
    ASSERT_TRUE(r.plan);
    const auto v = pddl::validate(w.domain, w.parsed, *r.plan);
    EXPECT_TRUE(v.valid) << v.error;
    EXPECT_NEAR(r.makespan, 5.0, 1e-9) << "repair " << repair;
    EXPECT_EQ(r.plan->steps.size(), 3u);
  }
}

}  // namespace
}  // namespace ontoplan::planner
