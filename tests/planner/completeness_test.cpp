// The planner against a brute-force oracle on random tiny temporal tasks (tests/oracle): where
// the oracle finds a plan, the planner must find one, and both the validator and the oracle's
// own checker must accept it; where the planner says unsolvable, the oracle must find no plan.
// bench/planner/oracle_bench runs the same comparison on tens of thousands of tasks.
#include <gtest/gtest.h>

#include <cstdio>

#include "brute_force.hpp"
#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/pddl/validator.hpp"
#include "ontoplan/planner/planner.hpp"
#include "sample_count.hpp"
#include "tiny_task.hpp"

using namespace ontoplan;

namespace {

std::vector<oracle::OracleStep> toOracle(const pddl::Plan& plan) {
  std::vector<oracle::OracleStep> out;
  for (const auto& s : plan.steps)
    out.push_back({std::stoi(s.action.substr(1)), s.time, s.duration.value_or(0)});
  return out;
}

}  // namespace

TEST(PlannerCompleteness, FindsAPlanWheneverTheBruteForceOracleDoes) {
  // 300 tasks in the optimised build, 100 under the sanitisers (sample_count.hpp).
  constexpr std::uint64_t kTasks = test_support::sampleCount(300, 100);
  std::size_t bothSolve = 0, neitherSolves = 0, onlyPlanner = 0, provedUnsolvable = 0;
  std::vector<std::string> failures;
  for (std::uint64_t seed = 1; seed <= kTasks; ++seed) {
    const auto task = oracle::randomTinyTask(seed);
    const auto oracleResult = oracle::bruteForce(task);
    auto d = pddl::parseDomain(oracle::domainText(task), "tiny.pddl");
    auto p = pddl::parseProblem(oracle::problemText(task), d, "tiny-p.pddl");
    // Each task twice, the second time with the heuristic repairing the goals its relaxed
    // plan deletes (PlannerOptions::repairDeletedGoals): guidance, which must lose no plan.
    for (const bool repair : {false, true}) {
      planner::PlannerOptions o;
      o.firstPlanOnly = true;
      o.repairDeletedGoals = repair;
      o.stop.nodeBudget = 4000;  // every task the oracle solves takes far fewer
      o.stop.timeLimitSeconds = 20;
      auto r = planner::plan(d, p, o);
      const std::string label =
          "seed " + std::to_string(seed) + (repair ? " (repairing deleted goals)" : "") + ": ";
      if (r.plan) {
        auto v = pddl::validate(d, p, *r.plan);
        std::string why;
        if (!v.valid) failures.push_back(label + "the validator refuses the plan: " + v.error);
        if (!oracle::oracleAccepts(task, toOracle(*r.plan), 0.001, &why))
          failures.push_back(label + "the oracle refuses the plan: " + why);
      }
      if (r.stats.invalidPlans > 0)
        failures.push_back(label + "the planner made an invalid plan: " + r.invalidPlan);
      if (oracleResult.plan) {
        if (r.plan)
          ++bothSolve;
        else
          failures.push_back(label + "the oracle finds a plan, the planner says " +
                             planner::toString(r.status) + ": " + r.reason);
      } else if (r.plan) {
        ++onlyPlanner;
      } else {
        ++neitherSolves;
      }
      if (r.status == planner::PlanStatus::Unsolvable) ++provedUnsolvable;
      if (!failures.empty() && failures.back().starts_with(label))
        failures.back() += "\n" + oracle::domainText(task) + oracle::problemText(task);
    }
  }
  std::printf(
      "%llu tasks, each twice: both solve %zu, neither %zu (planner proves %zu unsolvable), "
      "only the planner %zu, failures %zu\n",
      static_cast<unsigned long long>(kTasks), bothSolve, neitherSolves, provedUnsolvable,
      onlyPlanner, failures.size());
  for (const auto& f : failures) std::printf("%s\n", f.c_str());
  EXPECT_TRUE(failures.empty());
  // The oracle's bound is 8 happenings: some tasks it cannot decide, most it does.
  EXPECT_GT(bothSolve, 2 * kTasks / 5);
  EXPECT_GT(neitherSolves, 2 * kTasks / 10);
}

TEST(BruteForceOracle, FindsRequiredConcurrencyAndCoincidence) {
  // b's end needs q, which a gives, and a needs r, which only b's start gives (rc2).
  oracle::TinyTask rc2;
  rc2.propositions = 3;  // r q done
  oracle::TinyAction b{.name = "a0", .endPre = 2, .startAdd = 1, .endAdd = 4, .endDel = 1};
  b.minDuration = b.maxDuration = 10;
  oracle::TinyAction a{.name = "a1", .startPre = 1, .endAdd = 2};
  a.minDuration = a.maxDuration = 3;
  rc2.actions = {b, a};
  rc2.goal = 4;
  auto r = oracle::bruteForce(rc2);
  ASSERT_TRUE(r.plan);
  EXPECT_EQ(r.plan->size(), 2u);
  EXPECT_TRUE(oracle::oracleAccepts(rc2, *r.plan, 0.001));
  // Light on (p0) for exactly the 10 s the observation (over all p0) takes: only a plan where
  // both start together and end together exists.
  oracle::TinyTask light;
  light.propositions = 2;  // lit observed
  oracle::TinyAction on{.name = "a0", .startAdd = 1, .endDel = 1};
  on.minDuration = on.maxDuration = 10;
  oracle::TinyAction look{.name = "a1", .overAll = 1, .endAdd = 2};
  look.minDuration = look.maxDuration = 10;
  light.actions = {on, look};
  light.goal = 2;
  r = oracle::bruteForce(light);
  ASSERT_TRUE(r.plan);
  ASSERT_EQ(r.plan->size(), 2u);
  EXPECT_DOUBLE_EQ((*r.plan)[0].start, (*r.plan)[1].start);
  EXPECT_TRUE(oracle::oracleAccepts(light, *r.plan, 0.001));
  // With one happening per step, 0.001 apart, it has none.
  r = oracle::bruteForce(light, {.maxSnapsPerHappening = 1});
  EXPECT_FALSE(r.plan);
  EXPECT_TRUE(r.complete);
  // The checker refuses the observation starting 0.001 after the light.
  std::string why;
  EXPECT_FALSE(oracle::oracleAccepts(light, {{0, 0, 10}, {1, 0.001, 10}}, 0.001, &why));
  EXPECT_EQ(why, "a1: invariant broken");
}

TEST(PlannerCompleteness, EndingCompressionSafeActionsAtOnceLosesNoShorterPlan) {
  // Where the search exhausts its space both with compression-safe actions ended at once and
  // without, the best makespans must agree: compression is meant to lose no plan
  // (planner/src/compression.hpp), so a longer best with it is a plan it lost.
  constexpr std::uint64_t kTasks = test_support::sampleCount(200, 60);
  std::size_t compared = 0;
  std::vector<std::string> failures;
  for (std::uint64_t seed = 1; seed <= kTasks; ++seed) {
    const auto task = oracle::randomTinyTask(seed);
    auto d = pddl::parseDomain(oracle::domainText(task), "tiny.pddl");
    auto p = pddl::parseProblem(oracle::problemText(task), d, "tiny-p.pddl");
    auto best = [&](bool compress) {
      planner::PlannerOptions o;
      o.compressSafeActions = compress;
      o.stop.nodeBudget = 20000;
      o.stop.timeLimitSeconds = 20;
      return planner::plan(d, p, o);
    };
    const auto on = best(true), off = best(false);
    if (!on.exhausted || !off.exhausted || !on.plan || !off.plan) continue;
    ++compared;
    if (on.makespan > off.makespan + 1e-6)
      failures.push_back("seed " + std::to_string(seed) + ": " + std::to_string(on.makespan) +
                         " with compression, " + std::to_string(off.makespan) + " without");
  }
  EXPECT_TRUE(failures.empty()) << ::testing::PrintToString(failures);
  // Most tiny tasks are solved and small enough to exhaust (the comparison is not empty).
  EXPECT_GT(compared, kTasks / 4);
  std::printf("compared %zu of %llu tasks\n", compared, static_cast<unsigned long long>(kTasks));
}
