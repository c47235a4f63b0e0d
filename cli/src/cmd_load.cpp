// ontoplan load FILE... --db DB
#include <iostream>

#include "commands.hpp"
#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/knowledge/knowledge_base.hpp"
#include "reasoning_limits.hpp"

namespace ontoplan::cli {

void addLoadCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("load",
                         "Load N-Triples (.nt) or Turtle (.ttl) files into a database, "
                         "all in one transaction: if any file has an error, nothing is loaded");
  auto files = std::make_shared<std::vector<std::string>>();
  auto db = std::make_shared<std::string>();
  cmd->add_option("files", *files, "RDF files (.nt, .ttl)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--db", *db, "SQLite database (created if missing)")->required();
  auto base = std::make_shared<std::string>();
  cmd->add_option("--base", *base,
                  "IRI that relative IRIs resolve against (default: each file's own file:// IRI)");
  auto limits = addReasoningLimits(cmd);
  cmd->callback([files, db, base, limits] {
    // One change: the triples and, where the database holds rules, what they derive. If
    // another process writes the database meanwhile, the load runs again on what it wrote.
    knowledge::KnowledgeBase knowledge(*db, {.reasoning = *limits});
    std::size_t parsed = 0, added = 0;
    std::vector<base::Diagnostic> warnings;
    knowledge.change([&](kb::Store& store) {
      kb::RdfLoader loader(store);
      for (const auto& f : *files) loader.addFile(f, std::nullopt, *base);
      parsed = loader.parsed();
      warnings = loader.warnings();
      added = loader.commit().added.size();
    });
    for (const auto& w : warnings) std::cerr << w.format() << '\n';
    const auto& store = knowledge.store();
    std::cout << "loaded " << parsed << " triples from " << files->size() << " file"
              << (files->size() == 1 ? "" : "s") << " (" << added << " new); " << *db << " holds "
              << store.size() << " triples at revision " << store.revision() << '\n';
  });
}

}  // namespace ontoplan::cli
