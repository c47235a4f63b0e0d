#include "query_result_table.hpp"

#include <ostream>

#include "ontoplan/sparql/results.hpp"
#include "table.hpp"
#include "term_format.hpp"

namespace ontoplan::cli {

void printQueryResult(const kb::Store& store, const sparql::QueryResult& r, std::size_t limit,
                      std::ostream& out) {
  if (r.form == sparql::Query::Form::Ask) {
    out << (r.boolean ? "yes" : "no") << '\n';
    return;
  }
  if (r.form != sparql::Query::Form::Select) {
    sparql::writeResult(r, sparql::ResultFormat::NTriples, out);
    out << r.triples.size() << (r.triples.size() == 1 ? " triple" : " triples") << '\n';
    return;
  }
  std::vector<std::string> header;
  for (const auto& c : r.columns) header.push_back("?" + c);
  Table t(header);
  std::size_t shown = 0;
  for (const auto& row : r.rows) {
    if (limit && shown == limit) break;
    std::vector<std::string> cells;
    for (const auto& cell : row) cells.push_back(displayTerm(store, cell));
    t.addRow(std::move(cells));
    ++shown;
  }
  t.print(out);
  out << r.rows.size() << (r.rows.size() == 1 ? " row" : " rows") << '\n';
}

}  // namespace ontoplan::cli
