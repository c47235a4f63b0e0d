// Enforced hill-climbing on the heuristic alone, as a restart runs it: its seed orders the
// states of equal heuristic on a plateau, so restarts try other plans, each one reproducible.
#include "../../planner/src/hill_climbing.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <set>
#include <string>

#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/pddl/validator.hpp"
#include "ontoplan/planner/grounder.hpp"

namespace ontoplan::planner {
namespace {

struct Climb {
  bool found = false;
  std::string plan;
  bool valid = false;
};

/// One climb on the heuristic alone from the initial state, with a fresh search space and no
/// plan to beat; `seed` 0 is the plain climb; `plateauLimit` 0 never gives up a plateau.
Climb climbAlone(const pddl::Domain& d, const pddl::Problem& p, const Task& task,
                 std::uint64_t seed, std::size_t plateauLimit = 0) {
  PlannerOptions options;
  options.stop.nodeBudget = 200000;
  detail::SearchSpace space(task, options, std::chrono::steady_clock::now());
  detail::Incumbent incumbent(task, d, p, options);
  space.begin();
  using Order = detail::HillClimbing::PlateauOrder;
  auto o = detail::HillClimbing(
               space, incumbent,
               {Order::Estimate, false, 0, seed, detail::AchieverChoice::Earliest, plateauLimit})
               .step();
  Climb c;
  c.found = o == detail::Outcome::Found;
  if (c.found) {
    c.plan = pddl::writePlan(*incumbent.plan());
    c.valid = pddl::validate(d, p, *incumbent.plan()).valid;
  }
  return c;
}

/// Two AUVs and twelve inspection points (tests/data/planner/auv_twelve_points.pddl), ground.
struct TwelvePoints {
  pddl::Domain d =
      pddl::parseDomainFile(std::string(ONTOPLAN_SOURCE) + "/pddl/domains/auv_inspection.pddl");
  pddl::Problem p = pddl::parseProblemFile(
      std::string(ONTOPLAN_TEST_DATA) + "/planner/auv_twelve_points.pddl", d);
  GroundingResult g = ground(d, p);
};

// Two AUVs and twelve inspection points (tests/data/planner/auv_twelve_points.pddl): on the
// heuristic alone the climb meets plateaus where many interleavings of both vehicles' snaps
// tie. A seeded climb must be reproducible, and the seeds must not all give one plan (a seed
// that changed nothing would make every restart repeat the first climb).
TEST(HillClimbing, ASeedOrdersPlateausReproduciblyAndDifferently) {
  const TwelvePoints t;
  ASSERT_TRUE(t.g.unsolvableReason.empty()) << t.g.unsolvableReason;
  const auto& [d, p, g] = t;
  std::set<std::string> plans;
  for (std::uint64_t seed : {0, 1, 2, 3, 4}) {
    const Climb a = climbAlone(d, p, g.task, seed);
    ASSERT_TRUE(a.found) << "seed " << seed;
    EXPECT_TRUE(a.valid) << "seed " << seed << "\n" << a.plan;
    EXPECT_EQ(climbAlone(d, p, g.task, seed).plan, a.plan) << "seed " << seed;
    plans.insert(a.plan);
  }
  EXPECT_GE(plans.size(), 2u);
}

// The same problem: the climb's plateaus there take more than one evaluation, so with a
// plateau limit of one it gives up (where the pipeline then hands over to the next climb);
// a limit no plateau reaches changes nothing.
TEST(HillClimbing, APlateauLimitGivesUpTheClimbAndALargeOneChangesNothing) {
  const TwelvePoints t;
  ASSERT_TRUE(t.g.unsolvableReason.empty()) << t.g.unsolvableReason;
  const auto& [d, p, g] = t;
  const Climb unlimited = climbAlone(d, p, g.task, 0);
  ASSERT_TRUE(unlimited.found);
  EXPECT_FALSE(climbAlone(d, p, g.task, 0, 1).found);
  const Climb large = climbAlone(d, p, g.task, 0, 1000000);
  ASSERT_TRUE(large.found);
  EXPECT_EQ(large.plan, unlimited.plan);
}

}  // namespace
}  // namespace ontoplan::planner
