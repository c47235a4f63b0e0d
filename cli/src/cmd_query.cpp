// ontoplan query --db DB 'PATTERN'
#include <iostream>

#include "commands.hpp"
#include "ontoplan/kb/pattern_parser.hpp"
#include "ontoplan/kb/sqlite_store.hpp"
#include "table.hpp"
#include "term_format.hpp"

namespace ontoplan::cli {

void addQueryCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "query",
      "Match a pattern such as '(?x rdf:type ex:Pillar) (?x ex:radius ?r) lessThan(?r, 2)'");
  auto db = std::make_shared<std::string>();
  auto pattern = std::make_shared<std::string>();
  auto limit = std::make_shared<std::size_t>(0);
  cmd->add_option("--db", *db, "SQLite database")->required()->check(CLI::ExistingFile);
  cmd->add_option("pattern", *pattern, "triple patterns and comparison builtins")->required();
  cmd->add_option("--limit", *limit, "print at most this many rows (0: all)");
  cmd->callback([db, pattern, limit] {
    kb::Store store;
    kb::SqliteStore persisted(*db, store);
    kb::Query q = kb::parsePattern(*pattern, store.prefixes(), store.dictionary(), "pattern");
    std::size_t total = 0;
    Table out = patternTable(store, q, *limit, total);
    out.print(std::cout);
    std::cout << total << (total == 1 ? " row" : " rows") << '\n';
  });
}

}  // namespace ontoplan::cli
