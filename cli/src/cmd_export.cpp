// ontoplan export --db DB [--format nt|ttl|rdf] [-o FILE]
#include <filesystem>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/kb/sqlite_store.hpp"

namespace ontoplan::cli {

void addExportCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "export", "Write a database's triples, sorted, as N-Triples, Turtle or RDF/XML");
  auto db = std::make_shared<std::string>();
  auto format = std::make_shared<std::string>("nt");
  auto output = std::make_shared<std::string>();
  cmd->add_option("--db", *db, "SQLite database")->required()->check(CLI::ExistingFile);
  cmd->add_option("--format", *format, "nt (N-Triples), ttl (Turtle) or rdf (RDF/XML)")
      ->check(CLI::IsMember({"nt", "ttl", "rdf"}));
  cmd->add_option("-o,--output", *output, "output file (default: standard output)");
  cmd->callback([db, format, output] {
    kb::Store store;
    kb::SqliteStore persisted(*db, store);
    auto write = [&](std::ostream& out) {
      if (*format == "ttl")
        kb::writeTurtle(store, out);
      else if (*format == "rdf")
        kb::writeRdfXml(store, out);
      else
        kb::writeNTriples(store, out);
    };
    if (output->empty()) {
      write(std::cout);
      return;
    }
    std::ofstream out(*output, std::ios::binary);
    if (!out) throw CommandError{"cannot write " + *output};
    write(out);
    if (!out) throw CommandError{"error writing " + *output};
  });
}

}  // namespace ontoplan::cli
