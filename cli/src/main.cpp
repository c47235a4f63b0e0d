// ontoplan: the command-line front end of the knowledge engine.
#include <iostream>

#include "commands.hpp"
#include "ontoplan/kb/diagnostic.hpp"
#include "ontoplan/kb/limits.hpp"
#include "ontoplan/reasoner/reasoner.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ontoplan: a knowledge engine that couples an ontology with a temporal planner"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "ontoplan 0.1.0");
  app.add_option_function<std::size_t>(
         "--max-nesting", [](std::size_t depth) { ontoplan::kb::setMaxNesting(depth); },
         "deepest nesting of brackets the parsers accept (default 1000)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000000}));
  ontoplan::cli::addLoadCommand(app);
  ontoplan::cli::addExportCommand(app);
  ontoplan::cli::addQueryCommand(app);
  ontoplan::cli::addReasonCommand(app);
  ontoplan::cli::addReplCommand(app);
  ontoplan::cli::addValidateCommand(app);
  ontoplan::cli::addPddlCommand(app);
  ontoplan::cli::addPlanCommand(app);
  ontoplan::cli::addMissionCommand(app);
  ontoplan::cli::addExperimentCommand(app);
  ontoplan::cli::addReplayCommand(app);
  ontoplan::cli::addRulesCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const ontoplan::kb::InputError& e) {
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
