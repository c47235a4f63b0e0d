// ontoplan update --db DB ('SPARQL UPDATE' | --file U.ru)
#include <iostream>

#include "commands.hpp"
#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/knowledge/knowledge_base.hpp"
#include "ontoplan/sparql/update.hpp"
#include "reasoning_limits.hpp"

namespace ontoplan::cli {

void addUpdateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "update",
      "Run a SPARQL 1.1 Update request on a database (INSERT DATA, DELETE DATA, DELETE/INSERT "
      "WHERE, LOAD, CLEAR...), all in one transaction, the rules' conclusions maintained");
  auto db = std::make_shared<std::string>();
  auto text = std::make_shared<std::string>();
  auto file = std::make_shared<std::string>();
  cmd->add_option("--db", *db, "SQLite database (created if missing)")->required();
  auto* textOpt = cmd->add_option("update", *text, "SPARQL Update text");
  auto* fileOpt =
      cmd->add_option("--file", *file, "read the request from this file")->check(CLI::ExistingFile);
  textOpt->excludes(fileOpt);
  auto limits = addReasoningLimits(cmd);
  cmd->callback([=] {
    if (text->empty() && file->empty()) throw CommandError{"give an update request or --file"};
    std::string source = file->empty() ? "update" : *file;
    std::string requestText = file->empty() ? *text : base::readFile(*file);
    std::string base = file->empty() ? std::string() : kb::fileIri(*file);
    knowledge::KnowledgeBase knowledge(*db, {.reasoning = *limits});
    auto request = sparql::parseUpdate(requestText, knowledge.store().prefixes(), source, base);
    sparql::UpdateStats stats;
    knowledge.change([&](kb::Store& store) { stats = sparql::applyUpdate(store, request); });
    const auto& store = knowledge.store();
    std::cout << "update: +" << stats.inserted << " -" << stats.deleted << " asserted; " << *db
              << " holds " << store.size() << " triples at revision " << store.revision() << '\n';
  });
}

}  // namespace ontoplan::cli
