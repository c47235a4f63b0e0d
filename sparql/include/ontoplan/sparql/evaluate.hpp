#pragma once
// Running a parsed SPARQL query over a store.
#include <array>
#include <chrono>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "ontoplan/kb/store.hpp"
#include "ontoplan/sparql/ast.hpp"

namespace ontoplan::sparql {

/// What a query gives: solutions (SELECT), a boolean (ASK) or a graph (CONSTRUCT, DESCRIBE).
/// Terms are held by value: a query may make terms the store does not have.
struct QueryResult {
  Query::Form form = Query::Form::Select;
  std::vector<std::string> columns;                        // SELECT: variable names
  std::vector<std::vector<std::optional<kb::Term>>> rows;  // SELECT: empty cell = unbound
  bool ordered = false;                                    // SELECT with ORDER BY
  bool boolean = false;                                    // ASK
  std::vector<std::array<kb::Term, 3>> triples;            // CONSTRUCT, DESCRIBE
};

/// Thrown when a query runs past its deadline.
class QueryTimeout : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct QueryOptions {
  /// Stop with QueryTimeout once this time has passed (default: never).
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

/// Evaluates `query` over both graphs of `store` (the asserted and the derived triples) as one
/// default graph, by SPARQL 1.1's algebra (section 18). Throws std::runtime_error for what
/// the evaluator cannot do.
QueryResult runQuery(const kb::Store& store, const Query& query, const QueryOptions& options = {});

}  // namespace ontoplan::sparql
