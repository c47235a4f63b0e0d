// ontoplan reason --rules R... --data D... [-o out.nt] [--derived-only]
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "ontoplan/kb/memory.hpp"
#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/reasoner/reasoner.hpp"
#include "rule_files.hpp"

namespace ontoplan::cli {

void addReasonCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "reason", "Compute the closure of data files under rule files and write it as N-Triples");
  auto rulesFiles = std::make_shared<std::vector<std::string>>();
  auto dataFiles = std::make_shared<std::vector<std::string>>();
  auto output = std::make_shared<std::string>();
  auto derivedOnly = std::make_shared<bool>(false);
  auto limit = std::make_shared<std::size_t>(reasoner::ReasonerOptions{}.maxDerived);
  cmd->add_option("--rules", *rulesFiles, "rule file (Jena syntax); repeat for more")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--data", *dataFiles, "data file (.nt, .ttl); repeat for more")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", *output, "output file (default: standard output)");
  cmd->add_flag("--derived-only", *derivedOnly, "write only the derived triples");
  cmd->add_option("--max-derived", *limit, "stop with an error past this many derived triples");
  auto memory = std::make_shared<std::size_t>(kb::defaultMemoryLimitMB());
  cmd->add_option("--memory", *memory,
                  "stop with an error once the process holds this many MB (default: half the "
                  "machine's memory)");
  cmd->callback([=] {
    rules::RuleSet all = loadRuleFiles(*rulesFiles);
    kb::Store store;
    kb::RdfLoader loader(store);
    for (const auto& f : *dataFiles) loader.addFile(f);
    loader.commit();
    reasoner::Reasoner r(store, std::move(all), reasoner::BuiltinRegistry::standard(),
                         {.maxDerived = *limit, .memoryLimitMB = *memory});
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
