// ontoplan: the command-line front end of the knowledge engine.
#include <iostream>
#include <map>

#include "commands.hpp"
#include "data_dir.hpp"
#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/base/limits.hpp"
#include "ontoplan/base/log.hpp"
#include "ontoplan/reasoner/reasoner.hpp"
#include "usage_check.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ontoplan: a knowledge engine that couples an ontology with a temporal planner"};
  app.require_subcommand(1);
  app.set_version_flag(
      "--version",
      [] {
        std::string data;
        try {
          data = ontoplan::cli::dataDirectory("");
        } catch (const ontoplan::cli::CommandError& e) {
          data = e.message;
        }
        return std::string("ontoplan ") + ONTOPLAN_VERSION + "\ndata: " + data;
      },
      "print the version and the data folder in use, and exit");
  app.add_option_function<std::size_t>(
         "--max-nesting", [](std::size_t depth) { ontoplan::base::setMaxNesting(depth); },
         "deepest nesting of brackets the parsers accept (default 1000)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000000}));
  app.add_option_function<std::string>(
      "--log-level",
      [](const std::string& spec) {
        if (!ontoplan::base::setLogLevels(spec))
          throw CLI::ValidationError("--log-level",
                                     "'" + spec +
                                         "' is not a level spec: a level, or channel=level, "
                                         "separated by commas (levels trace, debug, info, "
                                         "warning, error, off; channels planner, sim)");
      },
      "diagnostic log on stderr: a level for every channel, or channel=level (planner, sim), "
      "e.g. planner=debug; default warning, or the environment's ONTOPLAN_LOG");
  ontoplan::cli::addLoadCommand(app);
  ontoplan::cli::addExportCommand(app);
  ontoplan::cli::addQueryCommand(app);
  ontoplan::cli::addUpdateCommand(app);
  ontoplan::cli::addServeCommand(app);
  ontoplan::cli::addReasonCommand(app);
  ontoplan::cli::addReplCommand(app);
  ontoplan::cli::addValidateCommand(app);
  ontoplan::cli::addPddlCommand(app);
  ontoplan::cli::addPlanCommand(app);
  ontoplan::cli::addMissionCommand(app);
  ontoplan::cli::addExperimentCommand(app);
  ontoplan::cli::addReplayCommand(app);
  ontoplan::cli::addRulesCommand(app);
  // One table of exit codes for every subcommand, in its --help: what 2 and 3 mean for it.
  const std::map<std::string, std::pair<std::string, std::string>> meanings = {
      {"load",
       {"",
        "reasoning with the database's rules hit its derivation or memory limit "
        "(nothing loaded)"}},
      {"rules",
       {"", "--max-derived or --memory stopped the reasoning (the database is unchanged)"}},
      {"reason", {"", "--max-derived or --memory stopped the reasoning"}},
      {"validate", {"the plan is invalid (the step, time and condition are printed)", ""}},
      {"plan",
       {"the problem is proved unsolvable",
        "--time-limit, --nodes or --memory stopped it (grounding included) before a "
        "plan or a proof"}},
      {"mission", {"a goal was not achieved", ""}},
      {"experiment", {"a goal of a run was not achieved", ""}},
  };
  for (auto* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    std::string footer = sub->get_footer();
    if (auto at = footer.find("Exit status:"); at != std::string::npos) {
      auto end = footer.find('\n', at);
      footer.erase(at, end == std::string::npos ? std::string::npos : end - at + 1);
    }
    while (!footer.empty() && (footer.back() == '\n' || footer.back() == ' ')) footer.pop_back();
    auto it = meanings.find(sub->get_name());
    const auto& [no, limit] =
        it == meanings.end() ? std::pair<std::string, std::string>{} : it->second;
    sub->footer((footer.empty() ? "" : footer + "\n") + ontoplan::cli::exitStatusFooter(no, limit));
  }
  if (auto mistake = ontoplan::cli::usageMistake(app, argc, argv)) {
    std::cerr << "ontoplan: " << *mistake << '\n';
    return 1;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every usage error exits 1, the code of bad input.
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "ontoplan: " << e.what() << " (see --help)\n";
    return 1;
  } catch (const ontoplan::base::InputError& e) {
    for (const auto& d : e.diagnostics()) std::cerr << d.format() << '\n';
    return 1;
  } catch (const ontoplan::reasoner::DerivationLimitExceeded& e) {
    std::cerr << "ontoplan: " << e.what() << '\n';
    return 3;
  } catch (const ontoplan::cli::CommandError& e) {
    std::cerr << "ontoplan: " << e.message << '\n';
    return e.code;
  } catch (const std::exception& e) {
    std::cerr << "ontoplan: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
