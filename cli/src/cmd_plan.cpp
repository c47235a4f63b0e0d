// ontoplan plan DOMAIN PROBLEM [--time-limit S] [--first] [-o PLAN] [--nodes N] [--memory MB]
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "interrupt.hpp"
#include "ontoplan/pddl/check.hpp"
#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/pddl/plan.hpp"
#include "ontoplan/pddl/writer.hpp"
#include "ontoplan/planner/grounder.hpp"
#include "ontoplan/planner/planner.hpp"
#include "usage_check.hpp"

namespace ontoplan::cli {

namespace {

void writeFileAtomically(const std::string& path, const std::string& text) {
  std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) throw CommandError{"cannot write " + tmp};
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw CommandError{"cannot write " + path};
}

}  // namespace

void addPlanCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "plan", "Solve a PDDL2.1 temporal planning problem with the integrated planner");
  struct Args {
    std::string domain, problem, output;
    double timeLimit = 10;
    bool first = false, printTask = false, allowEmptyGoal = false, noHillClimbing = false,
         noCompression = false, repairDeletedGoals = false;
    std::size_t nodes = 0, memory = 2048;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("domain", a->domain, "domain file")->required()->check(CLI::ExistingFile);
  cmd->add_option("problem", a->problem, "problem file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--time-limit", a->timeLimit,
                  "seconds to search, improving the plan (default 10)")
      ->check(CLI::Validator(
          [](std::string& text) {
            // CLI11's NonNegativeNumber names its range's upper end, DBL_MAX, in full.
            char* end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            if (end == text.c_str() || *end != '\0' || std::isnan(v))
              return "not a number of seconds: " + text;
            return v >= 0 ? std::string() : "a time limit cannot be negative: " + text;
          },
          "SECONDS"));
  cmd->add_flag("--first", a->first, "stop at the first plan instead of improving it");
  cmd->add_flag("--no-hill-climbing", a->noHillClimbing,
                "search with lazy best-first search alone (systematic from the start; slower on "
                "large problems)");
  cmd->add_flag("--no-compression", a->noCompression,
                "choose when every durative action ends, even where its end could come at once "
                "after its start (compression-safe actions)");
  cmd->add_flag("--repair-deleted-goals", a->repairDeletedGoals,
                "count in the heuristic the goals that hold but that its relaxed plan takes "
                "away (under evaluation; off by default)");
  cmd->add_option("-o,--output", a->output,
                  "write the best plan to this file (rewritten on each "
                  "improvement)");
  cmd->add_option("--nodes", a->nodes, "stop after generating this many search nodes (0: none)")
      ->check(countOf("nodes"));
  cmd->add_option("--memory", a->memory, "stop when the search holds this many MB (default 2048)")
      ->check(countOf("MB"));
  cmd->add_flag("--allow-empty-goal", a->allowEmptyGoal,
                "plan for a problem whose goal is empty (refused otherwise: the empty plan "
                "achieves it)");
  cmd->add_flag("--print-task", a->printTask,
                "print the ground task (facts, init, goal, ground actions) and stop");
  cmd->footer(
      "Prints each better plan as it is found (validated), and search statistics on stderr.\n"
      "Exit status: 0 plan found, 2 proved unsolvable, 3 no plan within the limits, 1 bad input.");
  cmd->callback([a] {
    auto d = pddl::parseDomainFile(a->domain);
    auto p = pddl::parseProblemFile(a->problem, d);
    std::vector<base::Diagnostic> problems = pddl::checkDomain(d);
    auto more = pddl::checkProblem(p, d);
    problems.insert(problems.end(), more.begin(), more.end());
    if (!problems.empty()) throw base::InputError(problems);
    if (!a->allowEmptyGoal && pddl::hasEmptyGoal(p))
      throw CommandError{a->problem +
                         ": the goal is empty, so the empty plan achieves it (a problem compiled "
                         "with no goal pattern matching?); --allow-empty-goal plans anyway"};
    if (a->printTask) {
      auto g = planner::ground(d, p);
      std::cout << planner::describe(g.task);
      if (!g.unsolvableReason.empty()) std::cout << "unsolvable: " << g.unsolvableReason << '\n';
      return;
    }
    planner::PlannerOptions o;
    o.stop.timeLimitSeconds = a->timeLimit;
    o.stop.nodeBudget = a->nodes;
    o.stop.memoryLimitMB = a->memory;
    o.firstPlanOnly = a->first;
    o.hillClimbing = !a->noHillClimbing;
    o.compressSafeActions = !a->noCompression;
    o.repairDeletedGoals = a->repairDeletedGoals;
    o.stop.orWhen(whenInterrupted());  // Ctrl-C: the best plan so far
    o.onPlan = [&](const pddl::Plan& plan, double makespan, double metric) {
      std::cout << "; plan: makespan " << pddl::formatTime(makespan) << ", metric "
                << pddl::formatNumber(metric) << ", " << plan.steps.size() << " actions\n"
                << pddl::writePlan(plan) << std::flush;
      if (!a->output.empty()) writeFileAtomically(a->output, pddl::writePlan(plan));
    };
    auto r = planner::plan(d, p, o);
    for (const auto& w : r.warnings) std::cerr << w.format() << '\n';
    const auto& s = r.stats;
    std::cerr << "ground: " << s.facts << " facts, " << s.fluents << " fluents, " << s.groundActions
              << " actions in " << pddl::formatNumber(s.groundingSeconds)
              << " s\nsearch: " << s.expanded << " expanded, " << s.generated << " generated, "
              << s.evaluated << " evaluated, initial h " << s.initialHeuristic << ", "
              << s.plansFound << " plans, peak " << s.peakMemoryMB << " MB, "
              << pddl::formatNumber(s.totalSeconds) << " s";
    if (s.firstPlanSeconds >= 0)
      std::cerr << ", first plan at " << pddl::formatNumber(s.firstPlanSeconds) << " s";
    if (s.redundantSteps > 0) std::cerr << ", " << s.redundantSteps << " redundant steps removed";
    if (s.goalOrderDeadEnds > 0)
      std::cerr << ", " << s.goalOrderDeadEnds << " dead ends by goal order";
    std::cerr << '\n';
    if (s.invalidPlans > 0)
      std::cerr << "ontoplan: PLANNER BUG: " << s.invalidPlans
                << " plan(s) failed validation and were discarded; the first: " << r.invalidPlan;
    if (r.status == planner::PlanStatus::Solved) {
      std::cerr << "best makespan " << pddl::formatTime(r.makespan)
                << (r.exhausted
                        ? " (search space exhausted under the planner's pruning: no shorter plan "
                          "found)"
                        : "")
                << (r.stoppedBy == planner::PlanStatus::Cancelled ? " (" + r.reason + ")" : "")
                << '\n';
      return;
    }
    if (r.status == planner::PlanStatus::Unsolvable)
      throw CommandError{"unsolvable: " + r.reason, 2};
    throw CommandError{"no plan found: " + r.reason, 3};
  });
}

}  // namespace ontoplan::cli
