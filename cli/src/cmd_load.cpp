// ontoplan load FILE... --db DB
#include <iostream>

#include "commands.hpp"
#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/kb/sqlite_store.hpp"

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
  cmd->callback([files, db] {
    kb::Store store;
    kb::SqliteStore persisted(*db, store);
    kb::RdfLoader loader(store);
    for (const auto& f : *files) loader.addFile(f);
    std::size_t parsed = loader.parsed();
    auto change = loader.commit();
    std::cout << "loaded " << parsed << " triples from " << files->size() << " file"
              << (files->size() == 1 ? "" : "s") << " (" << change.added.size() << " new); " << *db
              << " holds " << store.size() << " triples at revision " << store.revision() << '\n';
  });
}

}  // namespace ontoplan::cli
