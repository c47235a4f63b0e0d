#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/pddl/validator.hpp"
#include "ontoplan/planner/grounder.hpp"
#include "ontoplan/planner/planner.hpp"
#include "shared_benchmarks.hpp"

using namespace ontoplan;

namespace {

const std::string kData = std::string(ONTOPLAN_TEST_DATA) + "/planner/";

struct Files {
  pddl::Domain domain;
  pddl::Problem problem;
};

Files load(const std::string& domain, const std::string& problem) {
  Files f;
  f.domain = pddl::parseDomainFile(kData + domain);
  f.problem = pddl::parseProblemFile(kData + problem, f.domain);
  return f;
}

/// Plans until the search space is exhausted (small problems) and checks the plan
/// independently with the validator.
planner::PlanResult solve(const Files& f, planner::PlannerOptions o = {}) {
  o.stop.timeLimitSeconds = 20;
  auto r = planner::plan(f.domain, f.problem, o);
  EXPECT_EQ(r.stats.invalidPlans, 0u) << r.invalidPlan;
  if (r.plan) {
    auto v = pddl::validate(f.domain, f.problem, *r.plan);
    EXPECT_TRUE(v.valid) << v.error;
    EXPECT_NEAR(v.makespan, r.makespan, 1e-6);  // one definition: timed literals do not count
  }
  return r;
}

/// Each problem is solved with the default options and with `other`, both exhaust the search
/// space, and at the same best makespan.
void expectTheSameBestMakespan(const std::vector<std::pair<std::string, std::string>>& problems,
                               const planner::PlannerOptions& other) {
  for (const auto& [domain, problem] : problems) {
    const auto f = load(domain, problem);
    const auto byDefault = solve(f);
    const auto otherwise = solve(f, other);
    ASSERT_EQ(byDefault.status, planner::PlanStatus::Solved) << problem << ": " << byDefault.reason;
    ASSERT_EQ(otherwise.status, planner::PlanStatus::Solved) << problem << ": " << otherwise.reason;
    EXPECT_TRUE(byDefault.exhausted && otherwise.exhausted) << problem;
    EXPECT_NEAR(byDefault.makespan, otherwise.makespan, 1e-9) << problem;
  }
}

const pddl::PlanStep* find(const pddl::Plan& p, const std::string& action,
                           const std::string& arg0 = "") {
  for (const auto& s : p.steps)
    if (s.action == action && (arg0.empty() || (!s.args.empty() && s.args[0] == arg0))) return &s;
  return nullptr;
}

// rc2: b's end needs q, which only a gives, and a needs r, which only b's start gives. Taken
// as a whole (every condition before any effect), b is unreachable and the problem looks
// unsolvable; over snap actions (b's start at once, its end once q holds) it is solved by
// running a inside b.
TEST(Planner, AnEndThatNeedsWhatAnEnclosedActionGivesIsPlanned) {
  auto f = load("rc2_domain.pddl", "rc2_problem.pddl");
  auto g = planner::ground(f.domain, f.problem);
  EXPECT_EQ(g.unsolvableReason, "");
  EXPECT_EQ(g.task.actions.size(), 2u);
  auto r = solve(f);
  ASSERT_EQ(r.status, planner::PlanStatus::Solved) << r.reason;
  ASSERT_EQ(r.plan->steps.size(), 2u);
  const auto* b = find(*r.plan, "b");
  const auto* a = find(*r.plan, "a");
  ASSERT_TRUE(a && b);
  EXPECT_LT(b->time, a->time);
  EXPECT_LE(a->time + *a->duration, b->time + *b->duration);
}

// Ending compression-safe actions at once loses no plan and no makespan on the small domains,
// required concurrency (match, envelope, mutual: a start let in pending whose invariant another
// start at the same time gives) and timed windows included: with and without it the search
// space is exhausted at the same best makespan.
TEST(Planner, EndingSafeActionsAtOnceFindsTheSameBestMakespan) {
  planner::PlannerOptions every;
  every.compressSafeActions = false;
  expectTheSameBestMakespan({{"match_domain.pddl", "match_problem.pddl"},
                             {"rovers_domain.pddl", "rovers_two.pddl"},
                             {"envelope_domain.pddl", "envelope_problem.pddl"},
                             {"mutual_domain.pddl", "mutual_problem.pddl"},
                             {"kiln_domain.pddl", "kiln_two_firings.pddl"},
                             {"window_domain.pddl", "window_problem.pddl"},
                             {"rc2_domain.pddl", "rc2_problem.pddl"}},
                            every);
}

// 40 objects and one action over 6 of them: four billion bindings. Grounding once ran past
// every limit (5.5 GB, no output); the stop conditions bound it as they bound search.
TEST(Planner, GroundingStopsAtTheStopConditions) {
  std::string objects;
  for (int i = 0; i < 40; ++i) objects += " o" + std::to_string(i);
  const auto d = pddl::parseDomain(
      "(define (domain big) (:requirements :strips) (:predicates (p ?a ?b ?c ?d ?e ?f))\n"
      "  (:action a :parameters (?a ?b ?c ?d ?e ?f) :precondition (and)\n"
      "    :effect (p ?a ?b ?c ?d ?e ?f)))",
      "big.pddl");
  const auto p = pddl::parseProblem("(define (problem big-1) (:domain big) (:objects" + objects +
                                        ") (:init) (:goal (p o1 o2 o3 o4 o5 o6)))",
                                    d, "big-1.pddl");
  std::atomic<bool> cancel{true};
  planner::PlannerOptions o;
  o.stop.orWhen(planner::whenSet(cancel));
  auto r = planner::plan(d, p, o);
  EXPECT_EQ(r.status, planner::PlanStatus::Cancelled);
  EXPECT_TRUE(r.reason.starts_with("grounding stopped: cancelled by the caller")) << r.reason;
  o.stop.conditions.clear();
  o.stop.memoryLimitMB = 1;  // this process holds more than that already
  r = planner::plan(d, p, o);
  EXPECT_EQ(r.status, planner::PlanStatus::MemoryLimit);
  EXPECT_TRUE(r.reason.starts_with("grounding stopped: memory limit of 1 MB reached")) << r.reason;
  EXPECT_FALSE(r.plan);
}

TEST(Planner, IndependentVehiclesDriveAtOnceAndTheShortestRouteIsFound) {
  auto r = solve(load("rovers_domain.pddl", "rovers_two.pddl"));
  ASSERT_EQ(r.status, planner::PlanStatus::Solved) << r.reason;
  EXPECT_TRUE(r.exhausted);
  // r1: a -> b (3), b -> c (4) after 0.001; r2: d -> e (5) from time 0 alongside.
  EXPECT_NEAR(r.makespan, 7.001, 1e-6);
  ASSERT_EQ(r.plan->steps.size(), 3u);
  const auto* r2 = find(*r.plan, "drive", "r2");
  ASSERT_TRUE(r2);
  EXPECT_NEAR(r2->time, 0, 1e-9);
}

TEST(Planner, RequiredConcurrencyMendsEachFuseWhileAMatchBurns) {
  auto r = solve(load("match_domain.pddl", "match_problem.pddl"));
  ASSERT_EQ(r.status, planner::PlanStatus::Solved) << r.reason;
  EXPECT_TRUE(r.exhausted);
  // One light at a time: match 0-8 with a fuse 0-5 (the mend's over-all (light) holds from
  // the match's start on: PDDL2.1's open interval), the second match from 8.001 (its start
  // adds what the first one's end deletes: apart) with the other fuse from 8.001 to 13.001; the
  // second match burns until 16.001.
  EXPECT_NEAR(r.makespan, 16.001, 1e-6);
  for (const auto& s : r.plan->steps)
    if (s.action == "mend_fuse") {
      bool enclosed = false;
      for (const auto& m : r.plan->steps)
        if (m.action == "light_match" && m.time <= s.time + 1e-9 &&
            m.time + *m.duration >= s.time + 5 - 1e-9)
          enclosed = true;
      EXPECT_TRUE(enclosed) << "fuse " << s.args[0] << " at " << s.time;
    }
}

TEST(Planner, ChoosesADurationLongEnoughToEncloseTheWork) {
  auto r = solve(load("envelope_domain.pddl", "envelope_problem.pddl"));
  ASSERT_EQ(r.status, planner::PlanStatus::Solved) << r.reason;
  const auto* cover = find(*r.plan, "cover");
  const auto* work = find(*r.plan, "work");
  ASSERT_TRUE(cover && work);
  // The work's over-all (covered) holds on the open interval: the cover may start with the
  // work and end with it (it used to be 0.001 before and after: 4.002).
  EXPECT_NEAR(cover->time, 0, 1e-9);
  EXPECT_NEAR(work->time, 0, 1e-9);
  EXPECT_NEAR(*cover->duration, 4, 1e-6);
  EXPECT_NEAR(r.makespan, 4, 1e-6);
}

TEST(Planner, KeepsAnEffectThatChangesNothingApartFromAConditionOnTheSameFact) {
  // PDDL2.1's no moving targets: the second firing's start adds (ready k), already true, and
  // may not happen together with a bake's start, whose invariant reads it. The schedule once
  // put them together and the plans failed validation.
  auto r = solve(load("kiln_domain.pddl", "kiln_two_firings.pddl"));
  ASSERT_EQ(r.status, planner::PlanStatus::Solved) << r.reason;
  // Both firings overlap and both bakes run inside them: 20 s, plus at most one separation.
  EXPECT_GE(r.makespan, 20 - 1e-9);
  EXPECT_LE(r.makespan, 20.001 + 1e-9);
}

TEST(Planner, NumericGoalIsMetBySamplesOfTwoRoversInParallel) {
  auto r = solve(load("rovers_domain.pddl", "rovers_samples.pddl"));
  ASSERT_EQ(r.status, planner::PlanStatus::Solved) << r.reason;
  EXPECT_TRUE(r.exhausted);
  // Each rover samples twice in a row (no self-overlap); both rovers at once.
  EXPECT_EQ(r.plan->steps.size(), 4u);
  EXPECT_NEAR(r.makespan, 4.001, 1e-6);
}

TEST(Planner, TimedLiteralsOpenAWindowTheActionMustFitIn) {
  auto r = solve(load("window_domain.pddl", "window_problem.pddl"));
  ASSERT_EQ(r.status, planner::PlanStatus::Solved) << r.reason;
  ASSERT_EQ(r.plan->steps.size(), 1u);
  // The gate opens at 5: the pass, which needs it over all, may start then.
  EXPECT_NEAR(r.plan->steps[0].time, 5, 1e-6);
  EXPECT_NEAR(r.makespan, 8, 1e-6);
}

// Oracle seed 7878 (bench/planner/oracle_bench, 20,000 tasks): "unsolvable: search space
// exhausted" for a solvable task. Each start gives the other's invariant, so they must happen
// together; the second start's add of p1, already true, was kept 0.001 after the first's add
// of it, and the happening could never form.
TEST(Planner, TwoStartsThatBothAddAFactCanHappenTogether) {
  auto f = load("mutual_domain.pddl", "mutual_problem.pddl");
  auto r = solve(f);
  ASSERT_TRUE(r.plan) << planner::toString(r.status) << ": " << r.reason;
  ASSERT_EQ(r.plan->steps.size(), 2u);
  EXPECT_EQ(r.plan->steps[0].time, r.plan->steps[1].time);
  EXPECT_NEAR(r.makespan, 7.0, 1e-9);
}

TEST(Planner, ProvesUnsolvableWhenTheWindowIsTooShort) {
  auto r = solve(load("window_domain.pddl", "window_too_short.pddl"));
  EXPECT_EQ(r.status, planner::PlanStatus::Unsolvable) << r.reason;
  EXPECT_FALSE(r.plan);
}

TEST(Planner, ProvesUnsolvableWhenOnlyDeletesMakeTheGoalUnreachable) {
  auto r = solve(load("rovers_domain.pddl", "rovers_one_key.pddl"));
  EXPECT_EQ(r.status, planner::PlanStatus::Unsolvable);
  EXPECT_NE(r.reason.find("exhausted"), std::string::npos) << r.reason;
}

// A camera adds what each view shows of a target; a view is used up by looking from it
// (nothing restores it), a sweep can be repeated.
constexpr const char* kViewsDomain = R"((define (domain views)
  (:requirements :typing :durative-actions :fluents)
  (:types view)
  (:predicates (fresh ?v - view) (sweeping))
  (:functions (seen) (quality ?v - view))
  (:durative-action look
    :parameters (?v - view)
    :duration (= ?duration 2)
    :condition (at start (fresh ?v))
    :effect (and (at start (not (fresh ?v))) (at end (increase (seen) (quality ?v)))))
  (:durative-action sweep
    :parameters ()
    :duration (= ?duration 5)
    :condition (at start (sweeping))
    :effect (at end (increase (seen) 0.25)))))";

planner::PlanResult planViews(const std::string& views, const std::string& extra) {
  const auto d = pddl::parseDomain(kViewsDomain, "views.pddl");
  std::string objects, init;
  for (const auto& v :
       {std::string("v1"), std::string("v2"), std::string("v3"), std::string("v4")}) {
    if (views.find(v) == std::string::npos) continue;
    objects += " " + v;
    init += " (fresh " + v + ") (= (quality " + v + ") 0.3)";
  }
  const auto p = pddl::parseProblem("(define (problem p) (:domain views) (:objects" + objects +
                                        " - view) (:init (= (seen) 0)" + init + extra +
                                        ") (:goal (>= (seen) 1)))",
                                    d, "p.pddl");
  planner::PlannerOptions o;
  o.stop.timeLimitSeconds = 20;
  auto r = planner::plan(d, p, o);
  if (r.plan) {
    const auto v = pddl::validate(d, p, *r.plan);
    EXPECT_TRUE(v.valid) << v.error;
  }
  return r;
}

TEST(Planner, UpdatesOfActionsThatRunOnceAreNotRepeatedToMeetANumericGoal) {
  // Two views of 0.3 cannot make 1: proved before any search (the relaxation used to repeat
  // them and search the whole space).
  auto r = planViews("v1 v2", "");
  EXPECT_EQ(r.status, planner::PlanStatus::Unsolvable) << r.reason;
  EXPECT_EQ(r.stats.expanded, 0u);
  EXPECT_NE(r.reason.find("relaxed planning graph"), std::string::npos) << r.reason;
  // Four views of 0.3 can: each is looked from once.
  r = planViews("v1 v2 v3 v4", "");
  ASSERT_EQ(r.status, planner::PlanStatus::Solved) << r.reason;
  EXPECT_EQ(r.plan->steps.size(), 4u);
  // With a sweep that can be repeated, two views are enough again.
  r = planViews("v1 v2", " (sweeping)");
  ASSERT_EQ(r.status, planner::PlanStatus::Solved) << r.reason;
  std::size_t sweeps = 0;
  for (const auto& step : r.plan->steps) sweeps += step.action == "sweep";
  EXPECT_GE(sweeps, 2u);  // 0.6 from the views, 0.4 more: two sweeps at least
}

TEST(Planner, ReportsAGoalNoActionReaches) {
  auto r = solve(load("rovers_domain.pddl", "rovers_unreachable.pddl"));
  EXPECT_EQ(r.status, planner::PlanStatus::Unsolvable);
  EXPECT_NE(r.reason.find("(at r1 e)"), std::string::npos) << r.reason;
  EXPECT_EQ(r.stats.expanded, 0u);
}

TEST(Planner, RejectsConditionalEffectsByNameWithTheirPosition) {
  auto d = pddl::parseDomainFile(kData + "conditional_domain.pddl");
  auto p = pddl::parseProblem("(define (problem c) (:domain conditional) (:init (p)) (:goal (q)))",
                              d, "c.pddl");
  try {
    planner::plan(d, p);
    FAIL() << "no error";
  } catch (const base::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_NE(e.diagnostics()[0].message.find("conditional effects (when)"), std::string::npos);
    EXPECT_EQ(e.diagnostics()[0].line, 7u);
  }
}

// Without hill climbing the planner searches with lazy best-first search alone (what the
// ONTOPLAN_PLANNER_NO_EHC environment switch did): the same problems solved, and where both
// exhaust the search space (both do on these), the same best makespan.
TEST(Planner, LazyBestFirstAloneFindsTheSameBestMakespan) {
  planner::PlannerOptions lazy;
  lazy.hillClimbing = false;
  expectTheSameBestMakespan(
      {{"match_domain.pddl", "match_problem.pddl"}, {"rovers_domain.pddl", "rovers_two.pddl"}},
      lazy);
}

TEST(Planner, StopsAtTheNodeBudgetAndOnCancellation) {
  auto f = load("match_domain.pddl", "match_problem.pddl");
  planner::PlannerOptions o;
  o.stop.nodeBudget = 1;
  auto r = planner::plan(f.domain, f.problem, o);
  EXPECT_EQ(r.status, planner::PlanStatus::NodeBudget);
  std::atomic<bool> cancel{true};
  planner::PlannerOptions c;
  c.stop.orWhen(planner::whenSet(cancel));
  r = planner::plan(f.domain, f.problem, c);
  EXPECT_EQ(r.status, planner::PlanStatus::Cancelled);
}

namespace {

/// The shipped inspection domain with tests/data/planner/auv_twelve_points.pddl.
Files loadTwelvePoints() {
  Files f;
  f.domain =
      pddl::parseDomainFile(std::string(ONTOPLAN_SOURCE) + "/pddl/domains/auv_inspection.pddl");
  f.problem = pddl::parseProblemFile(kData + "auv_twelve_points.pddl", f.domain);
  return f;
}

}  // namespace

// Two AUVs, twelve inspection points on a wall seen from 40 waypoints (bench/planner/gen_auv.py
// --pillars 0 --points 12 --waypoints 40 --seed 3). Moving along the relaxed plan's tree of
// routes leaves the heuristic level (the way back to the other branches is added), and an
// observation does too (the vehicle must then correct its position): the climb heads for the
// goal the relaxed graph reaches first instead. Before, it needed 1,117 nodes and its plan
// moved vehicles back and forth 4 times.
TEST(Planner, HeadsForTheNearestInspectionPointInsteadOfWandering) {
  const auto f = loadTwelvePoints();
  planner::PlannerOptions o;
  o.firstPlanOnly = true;
  o.stop.nodeBudget = 500;
  auto r = solve(f, o);
  ASSERT_EQ(r.status, planner::PlanStatus::Solved) << r.reason;
  std::map<std::string, std::pair<std::string, std::string>> lastMove;
  std::size_t backAndForth = 0;
  auto steps = r.plan->steps;
  for (const auto& s : steps) {
    if (s.action.rfind("do_hover", 0) != 0) {
      lastMove.erase(s.args[0]);
      continue;
    }
    auto it = lastMove.find(s.args[0]);
    if (it != lastMove.end() && it->second == std::pair{s.args[2], s.args[1]}) ++backAndForth;
    lastMove[s.args[0]] = {s.args[1], s.args[2]};
  }
  EXPECT_EQ(backAndForth, 0u) << pddl::writePlan(*r.plan);
}

// After the first plan, climbs toward the goals that now and then take the second or third
// goal the relaxed graph reaches find shorter plans: 227.228 -> 214.153 within 40,000 nodes
// (345.083 -> 293.510 when the relaxed plan took a point's views in the order the graph
// reached them; without the restarts the anytime search found none better in that budget).
TEST(Planner, RestartsTowardOtherGoalsShortenTheInspection) {
  const auto f = loadTwelvePoints();
  planner::PlannerOptions o;
  o.stop.nodeBudget = 40000;
  std::vector<double> seen;
  o.onPlan = [&](const pddl::Plan&, double makespan, double) { seen.push_back(makespan); };
  auto r = solve(f, o);
  ASSERT_EQ(r.status, planner::PlanStatus::Solved) << r.reason;
  ASSERT_GE(seen.size(), 2u);
  EXPECT_LT(r.makespan, 0.95 * seen.front());
}

TEST(Planner, FirstPlansAreDeterministic) {
  auto f = load("match_domain.pddl", "match_problem.pddl");
  planner::PlannerOptions o;
  o.firstPlanOnly = true;
  auto a = planner::plan(f.domain, f.problem, o);
  auto b = planner::plan(f.domain, f.problem, o);
  ASSERT_TRUE(a.plan && b.plan);
  EXPECT_EQ(pddl::writePlan(*a.plan), pddl::writePlan(*b.plan));
}

TEST(Planner, ReportsEachBetterPlanAsItIsFound) {
  auto f = load("rovers_domain.pddl", "rovers_two.pddl");
  planner::PlannerOptions o;
  std::vector<double> seen;
  o.onPlan = [&](const pddl::Plan&, double makespan, double) { seen.push_back(makespan); };
  auto r = solve(f, o);
  ASSERT_FALSE(seen.empty());
  for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_LT(seen[i], seen[i - 1]);
  EXPECT_DOUBLE_EQ(seen.back(), r.makespan);
}

TEST(Grounder, FoldsStaticFactsAndFluentsIntoConstants) {
  auto f = load("rovers_domain.pddl", "rovers_two.pddl");
  auto g = planner::ground(f.domain, f.problem);
  // Only the drives along roads from reachable places; durations are numbers.
  ASSERT_EQ(g.task.actions.size(), 4u) << planner::describe(g.task);
  for (const auto& a : g.task.actions) {
    ASSERT_EQ(a.duration.size(), 1u);
    EXPECT_TRUE(a.duration[0].second.isConstant());
    EXPECT_TRUE(a.overAll.negative.empty());  // (blocked ?b) never holds
  }
  for (const auto& fact : g.task.facts) EXPECT_EQ(fact.rfind("road", 0), std::string::npos);
}

TEST(Grounder, SplitsADisjunctivePreconditionIntoOneActionPerCase) {
  auto f = load("rovers_domain.pddl", "rovers_samples.pddl");
  auto g = planner::ground(f.domain, f.problem);
  std::size_t samples = 0;
  for (const auto& a : g.task.actions) samples += a.name == "sample";
  // (or (lamp ?p) (sun)): lamp is static and true at a and b; sun never holds.
  EXPECT_EQ(samples, 2u) << planner::describe(g.task);
}

}  // namespace

namespace {

// Found by fuzz_planner: an action fixed to last 0 s was scheduled, and its plan failed
// validation (a durative action must last a positive time).
TEST(Planner, NeverSchedulesADurativeActionOfZeroDuration) {
  std::string text =
      base::readFile(std::string(ONTOPLAN_TEST_DATA) + "/fuzz/planner_zero_duration.txt");
  auto cut = text.find("\n----\n");
  ASSERT_NE(cut, std::string::npos);
  auto d = pddl::parseDomain(text.substr(0, cut), "d.pddl");
  auto p = pddl::parseProblem(text.substr(cut + 6), d, "p.pddl");
  auto r = planner::plan(d, p);
  EXPECT_EQ(r.stats.invalidPlans, 0u) << r.invalidPlan;
  EXPECT_EQ(r.status, planner::PlanStatus::Unsolvable);
}

}  // namespace

namespace {

TEST(Planner, SaysWhichActionsItLeftOutForFluentsWithNoValue) {
  auto d = pddl::parseDomainFile(kData + "rovers_domain.pddl");
  auto p = pddl::parseProblem(R"((define (problem nolength) (:domain rovers)
    (:objects r1 - rover a b - place)
    (:init (at r1 a) (road a b) (= (speed r1) 1) (= (samples) 0))
    (:goal (at r1 b))))",
                              d, "nolength.pddl");
  auto r = planner::plan(d, p);
  EXPECT_EQ(r.status, planner::PlanStatus::Unsolvable);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].message.find("(drive r1 a b) reads (length a b), which has no value"),
            std::string::npos)
      << r.warnings[0].message;
  EXPECT_EQ(r.warnings[0].format().find("warning: 1 ground action(s) left out"), 0u)
      << r.warnings[0].format();
}

}  // namespace

namespace {

using test_support::sharedBenchmarks;

// Conformance on real benchmarks of ../shared (skipped without it): IPC and
// required-concurrency problems that the reference planners solve quickly, each solved with
// a first plan that the validator accepts.
TEST(PlannerConformance, SolvesRealTemporalBenchmarks) {
  namespace fs = std::filesystem;
  const fs::path root = sharedBenchmarks();
  if (!fs::exists(root / "ipc")) GTEST_SKIP() << "no ../shared/benchmarks";
  const std::pair<const char*, const char*> cases[] = {
      {"ipc/ipc-2011/match-cellar-temporal-satisficing/domain.pddl",
       "ipc/ipc-2011/match-cellar-temporal-satisficing/instances/instance-5.pddl"},
      {"ipc/required-concurrency/Cushing/domain/domain.pddl",
       "ipc/required-concurrency/Cushing/problems/pfile5.pddl"},
      {"ipc/required-concurrency/DriverlogShift/domain/domain.pddl",
       "ipc/required-concurrency/DriverlogShift/problems/pfile3.pddl"},
      {"ipc/ipc-2002/rovers-time-automatic/domain.pddl",
       "ipc/ipc-2002/rovers-time-automatic/instances/instance-1.pddl"},
      {"ipc/ipc-2011/crew-planning-temporal-satisficing/domain.pddl",
       "ipc/ipc-2011/crew-planning-temporal-satisficing/instances/instance-1.pddl"},
  };
  for (auto [domain, problem] : cases) {
    auto d = pddl::parseDomainFile((root / domain).string());
    auto p = pddl::parseProblemFile((root / problem).string(), d);
    planner::PlannerOptions o;
    o.firstPlanOnly = true;
    o.stop.timeLimitSeconds = 30;
    auto r = planner::plan(d, p, o);
    ASSERT_EQ(r.status, planner::PlanStatus::Solved) << problem << ": " << r.reason;
    EXPECT_EQ(r.stats.invalidPlans, 0u) << problem;
    auto v = pddl::validate(d, p, *r.plan);
    EXPECT_TRUE(v.valid) << problem << ": " << v.error;
  }
}

/// Instance n of the IPC domain in `folder` of ../shared/benchmarks/ipc, parsed; none without
/// ../shared.
struct DomainAndProblem {
  pddl::Domain domain;
  pddl::Problem problem;
};
std::optional<DomainAndProblem> ipcInstance(const std::string& folder, int n) {
  const auto root = sharedBenchmarks() / "ipc" / folder;
  if (!std::filesystem::exists(root / "domain.pddl")) return std::nullopt;
  auto d = pddl::parseDomainFile((root / "domain.pddl").string());
  auto p = pddl::parseProblemFile(
      (root / "instances" / ("instance-" + std::to_string(n) + ".pddl")).string(), d);
  return DomainAndProblem{std::move(d), std::move(p)};
}
std::optional<DomainAndProblem> elevators2011(int n) {
  return ipcInstance("ipc-2011/elevator-temporal-satisficing", n);
}

/// The first plan is found within `budget` generated nodes, and the validator accepts it.
void expectAValidFirstPlanWithin(const pddl::Domain& d, const pddl::Problem& p,
                                 std::size_t budget) {
  planner::PlannerOptions o;
  o.firstPlanOnly = true;
  o.stop.nodeBudget = budget;
  o.stop.timeLimitSeconds = 300;  // a safety net only: the budget decides
  auto r = planner::plan(d, p, o);
  ASSERT_EQ(r.status, planner::PlanStatus::Solved) << r.reason;
  auto v = pddl::validate(d, p, *r.plan);
  EXPECT_TRUE(v.valid) << v.error;
}

// IPC elevators-2011 1 (5,072 ground actions): the climb toward the goals by first achievers
// gives up; the same climb by cheapest achievers finds the first plan within 8,300 generated
// nodes. Without it the climb on the heuristic alone took 92,000 (0c3693f), past this budget.
TEST(PlannerConformance, TheClimbByCheapestAchieversFindsTheFirstElevatorPlanSoon) {
  const auto loaded = elevators2011(1);
  if (!loaded) GTEST_SKIP() << "no ../shared/benchmarks";
  const auto& [d, p] = *loaded;
  expectAValidFirstPlanWithin(d, p, 30000);
}

// IPC elevators-2011 2: both climbs toward the goals give up, and the climb on the heuristic
// alone by cheapest achievers finds the first plan (makespan 706.016, 172 actions). Restarts
// by the same achievers shorten it within 40,000 generated nodes (566.010); with the
// improving climbs by the first achievers (d56d57e) it stayed 706.016 for 60 s.
TEST(PlannerConformance, WhereTheCheapestAchieversFoundTheFirstPlanTheirRestartsShortenIt) {
  const auto loaded = elevators2011(2);
  if (!loaded) GTEST_SKIP() << "no ../shared/benchmarks";
  const auto& [d, p] = *loaded;
  planner::PlannerOptions o;
  o.stop.nodeBudget = 40000;
  o.stop.timeLimitSeconds = 600;  // a safety net only: the budget decides
  std::vector<double> makespans;
  o.onPlan = [&](const pddl::Plan&, double makespan, double) { makespans.push_back(makespan); };
  auto r = planner::plan(d, p, o);
  ASSERT_EQ(r.status, planner::PlanStatus::Solved) << r.reason;
  ASSERT_GE(makespans.size(), 2u);
  EXPECT_LT(makespans.back(), makespans.front() - 1);
  auto v = pddl::validate(d, p, *r.plan);
  EXPECT_TRUE(v.valid) << v.error;
}

// IPC rovers-2002 20 (4,040 ground actions, 8 fluents): every climb by the earliest or the
// cheapest achievers gives up by 3 s, and best-first search found no plan in 60 s (1.18
// million generated nodes, 5549c33). The climb on the heuristic alone by the first-fired
// achievers, after them, finds one: not with compression-safe actions ended at once (every
// climb gives up so), but in the climbs that follow choosing every end, within 15,000.
TEST(PlannerConformance, WhereEveryOtherClimbGivesUpTheClimbByTheFirstFiredFindsARoversPlan) {
  const auto loaded = ipcInstance("ipc-2002/rovers-time-automatic", 20);
  if (!loaded) GTEST_SKIP() << "no ../shared/benchmarks";
  const auto& [d, p] = *loaded;
  expectAValidFirstPlanWithin(d, p, 30000);
}

}  // namespace

// Stop conditions compose: the first that holds ends the search, with its own status and
// words. Set while the anytime phase improves the first plan (here by the plan callback, as
// the executor does when its knowledge changes), they end it with the plan found so far.
TEST(Planner, ComposedStopConditionsEndTheAnytimeSearchWithThePlanSoFar) {
  const auto f = loadTwelvePoints();  // its anytime phase runs to the time limit
  std::atomic<bool> never{false}, cancel{false};
  std::atomic<std::uint64_t> revision{7};
  planner::PlannerOptions o;
  o.stop.timeLimitSeconds = 600;  // only the conditions can end it soon
  o.stop.orWhen(planner::whenSet(never, "never"))
      .orWhen(planner::whenChanged([&] { return revision.load(); }, "the test's store"));
  std::size_t plans = 0;
  o.onPlan = [&](const pddl::Plan&, double, double) {
    ++plans;
    ++revision;
  };
  auto r = planner::plan(f.domain, f.problem, o);
  ASSERT_EQ(r.status, planner::PlanStatus::Solved) << r.reason;
  EXPECT_LE(plans, 2u);  // the condition is asked every millisecond or so
  EXPECT_EQ(r.stoppedBy, planner::PlanStatus::Cancelled);
  EXPECT_EQ(r.reason, "the test's store changed under the plan");

  // Set from another thread while the search runs.
  planner::PlannerOptions t;
  t.stop.timeLimitSeconds = 600;
  t.stop.orWhen(planner::whenSet(cancel));
  std::thread setter;
  t.onPlan = [&](const pddl::Plan&, double, double) {
    if (!setter.joinable()) setter = std::thread([&] { cancel = true; });
  };
  r = planner::plan(f.domain, f.problem, t);
  setter.join();
  ASSERT_EQ(r.status, planner::PlanStatus::Solved) << r.reason;
  EXPECT_EQ(r.stoppedBy, planner::PlanStatus::Cancelled);
  EXPECT_EQ(r.reason, "cancelled by the caller");
}
