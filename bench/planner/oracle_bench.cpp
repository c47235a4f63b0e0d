// The planner against the brute-force oracle (tests/oracle) on many random tiny temporal
// tasks: the counts of the completeness property test, at scale, and optionally VAL's verdict
// on every plan the planner returns.
//
//   oracle_bench [--tasks N] [--first-seed S] [--happenings H] [--nodes N] [--val PATH]
//
// With --val (VAL's Validate), each plan is also written out and checked by
// `Validate -t 0.001`. Prints the counts and every disagreement (seed and what happened).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "brute_force.hpp"
#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/pddl/plan.hpp"
#include "ontoplan/pddl/validator.hpp"
#include "ontoplan/planner/planner.hpp"
#include "tiny_task.hpp"

#include <unistd.h>

using namespace ontoplan;

namespace {

std::vector<oracle::OracleStep> toOracle(const pddl::Plan& plan) {
  std::vector<oracle::OracleStep> out;
  for (const auto& s : plan.steps)
    out.push_back({std::stoi(s.action.substr(1)), s.time, s.duration.value_or(0)});
  return out;
}

/// The oracle's plan in the planners' format (actions a0, a1, ... as the task's domain names them).
pddl::Plan fromOracle(const std::vector<oracle::OracleStep>& plan) {
  pddl::Plan out;
  for (const auto& s : plan)
    out.steps.push_back({s.start, "a" + std::to_string(s.action), {}, s.duration, 0});
  return out;
}

/// Whether two steps of the plan overlap in time (the plan runs actions concurrently).
bool concurrent(const std::vector<oracle::OracleStep>& plan) {
  for (std::size_t i = 0; i < plan.size(); ++i)
    for (std::size_t j = i + 1; j < plan.size(); ++j)
      if (plan[i].start < plan[j].start + plan[j].duration &&
          plan[j].start < plan[i].start + plan[i].duration)
        return true;
  return false;
}

bool valAccepts(const std::string& val, const std::filesystem::path& dir, const oracle::TinyTask& t,
                const pddl::Plan& plan) {
  std::ofstream(dir / "d.pddl") << oracle::domainText(t);
  std::ofstream(dir / "p.pddl") << oracle::problemText(t);
  std::ofstream(dir / "plan.txt") << pddl::writePlan(plan);
  std::string cmd = val + " -t 0.001 " + (dir / "d.pddl").string() + " " +
                    (dir / "p.pddl").string() + " " + (dir / "plan.txt").string() + " > " +
                    (dir / "out.txt").string() + " 2>&1";
  if (std::system(cmd.c_str()) == -1) return false;
  std::ifstream in(dir / "out.txt");
  std::string line;
  while (std::getline(in, line))
    if (line == "Plan valid") return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t tasks = 10000, firstSeed = 1;
  std::size_t nodes = 20000;
  oracle::OracleLimits limits;
  std::string val;
  for (int i = 1; i < argc; i += 2) {
    std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      std::printf(
          "usage: oracle_bench [--tasks N] [--first-seed S] [--happenings H] [--nodes N] "
          "[--val PATH]\n");
      return 0;
    }
    if (i + 1 >= argc) {
      std::fprintf(stderr, "option %s needs a value\n", a.c_str());
      return 1;
    }
    if (a == "--tasks")
      tasks = std::stoull(argv[i + 1]);
    else if (a == "--first-seed")
      firstSeed = std::stoull(argv[i + 1]);
    else if (a == "--happenings")
      limits.maxHappenings = std::stoi(argv[i + 1]);
    else if (a == "--nodes")
      nodes = std::stoull(argv[i + 1]);
    else if (a == "--val")
      val = argv[i + 1];
    else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 1;
    }
  }
  // One folder per process: two runs at once must not check each other's files with VAL.
  const auto dir = std::filesystem::temp_directory_path() /
                   ("ontoplan-oracle-bench-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::size_t both = 0, neither = 0, onlyPlanner = 0, unsolvable = 0, oracleConcurrent = 0,
              oracleUndecided = 0, valChecked = 0, valRefused = 0;
  std::vector<std::string> failures;
  const auto started = std::chrono::steady_clock::now();
  for (std::uint64_t seed = firstSeed; seed < firstSeed + tasks; ++seed) {
    const auto task = oracle::randomTinyTask(seed);
    const auto o = oracle::bruteForce(task, limits);
    auto d = pddl::parseDomain(oracle::domainText(task), "tiny.pddl");
    auto p = pddl::parseProblem(oracle::problemText(task), d, "tiny-p.pddl");
    planner::PlannerOptions po;
    po.firstPlanOnly = true;
    po.stop.nodeBudget = nodes;
    po.stop.timeLimitSeconds = 30;
    auto r = planner::plan(d, p, po);
    const std::string label = "seed " + std::to_string(seed) + ": ";
    if (o.plan && concurrent(*o.plan)) ++oracleConcurrent;
    if (!o.plan && !o.complete) ++oracleUndecided;
    if (r.status == planner::PlanStatus::Unsolvable) ++unsolvable;
    if (r.plan) {
      std::string why;
      auto v = pddl::validate(d, p, *r.plan);
      if (!v.valid) failures.push_back(label + "validator refuses: " + v.error);
      if (!oracle::oracleAccepts(task, toOracle(*r.plan), 0.001, &why))
        failures.push_back(label + "oracle refuses: " + why);
      if (!val.empty()) {
        ++valChecked;
        if (!valAccepts(val, dir, task, *r.plan)) {
          ++valRefused;
          failures.push_back(label + "VAL refuses the plan");
        }
      }
    }
    if (r.stats.invalidPlans > 0) failures.push_back(label + "invalid plan: " + r.invalidPlan);
    if (o.plan && !r.plan) {
      // Kept for a reproduction: the task and the oracle's plan, by seed.
      const auto stem = dir / ("seed-" + std::to_string(seed));
      std::ofstream(stem.string() + "-domain.pddl") << oracle::domainText(task);
      std::ofstream(stem.string() + "-problem.pddl") << oracle::problemText(task);
      std::ofstream(stem.string() + "-oracle.plan") << pddl::writePlan(fromOracle(*o.plan));
      failures.push_back(label + "oracle finds a plan, planner: " + planner::toString(r.status) +
                         ": " + r.reason + " (task and oracle plan in " + stem.string() + "-*)");
    } else if (o.plan)
      ++both;
    else if (r.plan)
      ++onlyPlanner;
    else
      ++neither;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::printf(
      "tasks %llu (seeds %llu..%llu), oracle bound %d happenings, planner budget %zu nodes\n",
      static_cast<unsigned long long>(tasks), static_cast<unsigned long long>(firstSeed),
      static_cast<unsigned long long>(firstSeed + tasks - 1), limits.maxHappenings, nodes);
  std::printf(
      "both solve %zu (oracle's plan concurrent: %zu), neither %zu (planner proves %zu "
      "unsolvable; oracle stopped by its state limit on %zu), only the planner %zu\n",
      both, oracleConcurrent, neither, unsolvable, oracleUndecided, onlyPlanner);
  if (!val.empty()) std::printf("VAL: %zu plans checked, %zu refused\n", valChecked, valRefused);
  std::printf("disagreements %zu, %.1f s\n", failures.size(), seconds);
  for (const auto& f : failures) std::printf("  %s\n", f.c_str());
  return failures.empty() ? 0 : 2;
}
