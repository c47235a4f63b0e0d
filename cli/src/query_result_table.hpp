#pragma once
// A SPARQL result for people: solutions as an aligned table, ASK as yes or no, a graph as
// N-Triples, each followed by its count.
#include <iosfwd>

#include "ontoplan/kb/store.hpp"
#include "ontoplan/sparql/evaluate.hpp"

namespace ontoplan::cli {

/// At most `limit` rows (0: all); the count printed is of every row.
void printQueryResult(const kb::Store& store, const sparql::QueryResult& r, std::size_t limit,
                      std::ostream& out);

}  // namespace ontoplan::cli
