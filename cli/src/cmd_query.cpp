// ontoplan query (--db DB | --data F... [--rules R...]) ('PATTERN' | 'SPARQL' | --file Q.rq)
//                [--format table|csv|tsv|json|xml] [--limit N]
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/base/file_contents.hpp"
#include "ontoplan/kb/pattern_parser.hpp"
#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/kb/sqlite_store.hpp"
#include "ontoplan/reasoner/reasoner.hpp"
#include "ontoplan/sparql/evaluate.hpp"
#include "ontoplan/sparql/parser.hpp"
#include "ontoplan/sparql/results.hpp"
#include "query_result_table.hpp"
#include "store_source.hpp"
#include "table.hpp"
#include "term_format.hpp"
#include "usage_check.hpp"

namespace ontoplan::cli {

namespace {

// The solutions of the pattern language as a SELECT result (for the machine formats).
sparql::QueryResult patternResult(const kb::Store& store, const kb::Query& q, std::size_t limit) {
  sparql::QueryResult r;
  r.columns = q.variables();
  kb::evaluate(store, q, [&](std::span<const kb::TermId> row) {
    std::vector<std::optional<kb::Term>> cells;
    for (auto id : row) cells.push_back(store.dictionary().term(id));
    r.rows.push_back(std::move(cells));
    return limit == 0 || r.rows.size() < limit;
  });
  return r;
}

}  // namespace

void addQueryCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "query",
      "Run a SPARQL 1.1 query (SELECT, ASK, CONSTRUCT, DESCRIBE) or match a pattern such as "
      "'(?x rdf:type ex:Pillar) (?x ex:radius ?r) lessThan(?r, 2)'");
  auto db = std::make_shared<std::string>();
  auto data = std::make_shared<std::vector<std::string>>();
  auto rulesFiles = std::make_shared<std::vector<std::string>>();
  auto text = std::make_shared<std::string>();
  auto file = std::make_shared<std::string>();
  auto format = std::make_shared<std::string>("table");
  auto limit = std::make_shared<std::size_t>(0);
  auto* dbOpt = cmd->add_option("--db", *db, "SQLite database")->check(CLI::ExistingFile);
  auto* dataOpt = cmd->add_option("--data", *data,
                                  "data file (.ttl, .nt) to query instead of a "
                                  "database; repeat for more")
                      ->check(CLI::ExistingFile)
                      ->allow_extra_args(false)
                      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  dbOpt->excludes(dataOpt);
  cmd->add_option("--rules", *rulesFiles, "with --data: rule file to reason with first")
      ->check(CLI::ExistingFile)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  auto* textOpt = cmd->add_option("query", *text, "SPARQL text, or triple patterns and builtins");
  auto* fileOpt =
      cmd->add_option("--file", *file, "read the query from this file")->check(CLI::ExistingFile);
  textOpt->excludes(fileOpt);
  cmd->add_option("--format", *format, "table (default), csv, tsv, json or xml")
      ->check(CLI::IsMember({"table", "csv", "tsv", "json", "xml"}));
  cmd->add_option("--limit", *limit, "with table: print at most this many rows (0: all)")
      ->check(countOf("rows"));
  cmd->callback([=] {
    if (db->empty() && data->empty()) throw CommandError{"give --db or --data"};
    if (text->empty() && file->empty()) throw CommandError{"give a query or --file"};
    kb::Store store;
    std::unique_ptr<kb::SqliteStore> persisted;
    openStore(store, persisted, *db, *data, db->empty() ? *rulesFiles : std::vector<std::string>{});
    std::string source = file->empty() ? "query" : *file;
    std::string queryText = file->empty() ? *text : base::readFile(*file);
    sparql::QueryResult result;
    if (sparql::looksLikeSparql(queryText)) {
      std::string base = file->empty() ? std::string() : kb::fileIri(*file);
      auto q = sparql::parseQuery(queryText, store.prefixes(), source, base);
      result = sparql::runQuery(store, q);
    } else {
      kb::Query q = kb::parsePattern(queryText, store.prefixes(), store.dictionary(),
                                     file->empty() ? "pattern" : *file);
      if (*format == "table") {
        std::size_t total = 0;
        Table out = patternTable(store, q, *limit, total);
        out.print(std::cout);
        std::cout << total << (total == 1 ? " row" : " rows") << '\n';
        return;
      }
      result = patternResult(store, q, *limit);
    }
    if (*format == "table") {
      printQueryResult(store, result, *limit, std::cout);
      return;
    }
    sparql::writeResult(result, *sparql::resultFormatNamed(*format), std::cout);
  });
}

}  // namespace ontoplan::cli
