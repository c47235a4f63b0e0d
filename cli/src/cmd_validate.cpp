// ontoplan validate DOMAIN PROBLEM PLAN [--tolerance T] [--from-log]
#include <iostream>

#include "commands.hpp"
#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/pddl/validator.hpp"
#include "ontoplan/pddl/writer.hpp"

namespace ontoplan::cli {

void addValidateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "validate", "Check a temporal plan against a PDDL2.1 domain and problem (VAL's semantics)");
  auto domain = std::make_shared<std::string>();
  auto problem = std::make_shared<std::string>();
  auto plan = std::make_shared<std::string>();
  auto tolerance = std::make_shared<double>(pddl::ValidationOptions{}.tolerance);
  auto fromLog = std::make_shared<bool>(false);
  cmd->add_option("domain", *domain, "domain file")->required()->check(CLI::ExistingFile);
  cmd->add_option("problem", *problem, "problem file")->required()->check(CLI::ExistingFile);
  cmd->add_option("plan", *plan, "plan file: lines like 0.000: (action args) [duration]")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-t,--tolerance", *tolerance,
                  "VAL's -t: events closer than a tenth of it are one happening, and durations "
                  "may miss their constraints by less (default 0.001; VAL's is 0.01)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--from-log", *fromLog, "the plan file is a planner's log: check its last plan");
  auto which = std::make_shared<std::size_t>(0);
  cmd->add_option("--plan", *which, "with --from-log: check plan N of the log (1 the first)")
      ->check(CLI::PositiveNumber);
  cmd->footer("Exit status: 0 valid, 2 invalid (the reason is printed), 1 unreadable input.");
  cmd->callback([=] {
    auto d = pddl::parseDomainFile(*domain);
    auto p = pddl::parseProblemFile(*problem, d);
    if (*which > 0 && !*fromLog) throw CommandError{"--plan N needs --from-log"};
    auto steps = *fromLog ? pddl::parsePlanInLog(base::readFile(*plan), *plan, *which)
                          : pddl::parsePlanFile(*plan);
    auto r = pddl::validate(d, p, steps, {.tolerance = *tolerance});
    if (!r.valid) throw CommandError{"plan invalid: " + r.error, 2};
    std::cout << "plan valid: " << steps.steps.size() << " steps, " << r.happenings
              << " happenings, makespan " << pddl::formatTime(r.makespan);
    if (r.metric) std::cout << ", metric " << pddl::formatNumber(*r.metric);
    std::cout << '\n';
  });
}

}  // namespace ontoplan::cli
