// ontoplan reason --rules R... --data D... [-o out.nt] [--derived-only]
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/reasoner/reasoner.hpp"
#include "reasoning_limits.hpp"
#include "rule_files.hpp"

namespace ontoplan::cli {

void addReasonCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "reason", "Compute the closure of data files under rule files and write it as N-Triples");
  auto rulesFiles = std::make_shared<std::vector<std::string>>();
  auto dataFiles = std::make_shared<std::vector<std::string>>();
  auto output = std::make_shared<std::string>();
  auto derivedOnly = std::make_shared<bool>(false);
  cmd->add_option("--rules", *rulesFiles, "rule file (Jena syntax); repeat for more")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--data", *dataFiles, "data file (.nt, .ttl); repeat for more")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", *output, "output file (default: standard output)");
  cmd->add_flag("--derived-only", *derivedOnly, "write only the derived triples");
  auto limits = addReasoningLimits(cmd);
  cmd->callback([=] {
    rules::RuleSet all = loadRuleFiles(*rulesFiles);
    kb::Store store;
    kb::RdfLoader loader(store);
    for (const auto& f : *dataFiles) loader.addFile(f);
    loader.commit();
    reasoner::Reasoner r(store, std::move(all), reasoner::BuiltinRegistry::standard(), *limits);
    auto st = r.materialize();
    std::cerr << "reason: " << store.graph(kb::Graph::Asserted).size() << " asserted, "
              << st.derivedAdded << " derived triples in " << st.seconds << " s (" << st.rounds
              << " rounds)\n";
    auto graph = *derivedOnly ? std::optional(kb::Graph::Derived) : std::nullopt;
    if (output->empty()) {
      kb::writeNTriples(store, std::cout, graph);
      return;
    }
    std::ofstream out(*output, std::ios::binary);
    if (!out) throw CommandError{"cannot write " + *output};
    kb::writeNTriples(store, out, graph);
    if (!out) throw CommandError{"error writing " + *output};
  });
}

}  // namespace ontoplan::cli
