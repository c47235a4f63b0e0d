// ontoplan pddl --domain D (--db DB | --data F...) [--rules R...] --map M [-o P]
#include <fstream>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "ontoplan/compiler/kb_compiler.hpp"
#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/kb/sqlite_store.hpp"
#include "ontoplan/pddl/check.hpp"
#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/reasoner/reasoner.hpp"
#include "store_source.hpp"

namespace ontoplan::cli {

void addPddlCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "pddl", "Compile the knowledge base (after reasoning) into a PDDL problem for a domain");
  auto domain = std::make_shared<std::string>();
  auto db = std::make_shared<std::string>();
  auto data = std::make_shared<std::vector<std::string>>();
  auto rulesFiles = std::make_shared<std::vector<std::string>>();
  auto map = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  auto name = std::make_shared<std::string>("mission");
  cmd->add_option("--domain", *domain, "PDDL domain file")->required()->check(CLI::ExistingFile);
  auto* dbOpt = cmd->add_option("--db", *db, "SQLite knowledge base")->check(CLI::ExistingFile);
  auto* dataOpt = cmd->add_option("--data", *data, "data file (.ttl, .nt); repeat for more")
                      ->check(CLI::ExistingFile);
  dbOpt->excludes(dataOpt);
  cmd->add_option("--rules", *rulesFiles, "rule file to reason with first; repeat for more")
      ->check(CLI::ExistingFile);
  cmd->add_option("--map", *map, "mapping file (see the README)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", *output, "problem file (default: standard output)");
  cmd->add_option("--name", *name, "the problem's name (default: mission)");
  cmd->callback([=] {
    if (db->empty() && data->empty()) throw CommandError{"give --db or --data"};
    auto d = pddl::parseDomainFile(*domain);
    auto mapping = pddl::parseMappingFile(*map, d);
    kb::Store store;
    std::unique_ptr<kb::SqliteStore> persisted;
    openStore(store, persisted, *db, *data, *rulesFiles);
    auto compiled = pddl::compileProblem(store, d, mapping, *name);
    for (const auto& w : compiled.warnings) std::cerr << w.format() << '\n';
    if (pddl::hasEmptyGoal(compiled.problem))
      std::cerr << "warning: no goal pattern of the mapping matched, so the goal is empty (were "
                   "the rules given with --rules?)\n";
    std::cerr << "pddl: " << compiled.problem.objects.size() << " objects, "
              << compiled.problem.init.size() << " init facts and values\n";
    if (output->empty()) {
      std::cout << compiled.text;
      return;
    }
    std::ofstream out(*output, std::ios::binary);
    if (!(out << compiled.text)) throw CommandError{"cannot write " + *output};
  });
}

}  // namespace ontoplan::cli
