#pragma once
// The SPARQL algebra over a store (internal to sparql/): solutions are rows of term ids, one
// slot per query variable (kb::kAny: unbound). evaluator.cpp evaluates patterns and the query
// forms, expressions.cpp expressions and functions, paths.cpp property paths.
#include <chrono>
#include <optional>
#include <vector>

#include "ontoplan/kb/store.hpp"
#include "ontoplan/sparql/ast.hpp"
#include "ontoplan/sparql/evaluate.hpp"
#include "term_table.hpp"

namespace ontoplan::sparql::detail {

using Row = std::vector<kb::TermId>;
using Rows = std::vector<Row>;

/// The value of an expression, or none for an error (SPARQL's type errors).
using Value = std::optional<kb::TermId>;

class Evaluator {
 public:
  /// `names`: the query's variables by id (the outermost query holds them all).
  Evaluator(const kb::Store& store, const std::vector<std::string>& names)
      : store_(store), terms_(store.dictionary()), names_(names), width_(names.size()) {}

  TermTable& terms() { return terms_; }
  void setBase(std::string base) { base_ = std::move(base); }
  void setDeadline(std::chrono::steady_clock::time_point d) { deadline_ = d; }
  /// Throws QueryTimeout past the deadline (checked every so often: the clock costs).
  void checkDeadline() {
    if (++ticks_ % 1024 == 0 && std::chrono::steady_clock::now() > deadline_)
      throw QueryTimeout("the query ran past its time limit");
  }
  const std::string& base() const { return base_; }
  const kb::Store& store() const { return store_; }
  std::size_t width() const { return width_; }

  /// Solutions of `p` that extend `seed` (EXISTS evaluates its pattern with the row at hand
  /// substituted; everything else starts from the empty row).
  Rows pattern(const Pattern& p, const Row& seed);
  /// The result rows of a (sub-)query: grouped, filtered, ordered, projected, sliced.
  Rows select(const Query& q, const Row& seed, std::vector<VarId>* columns);

  Value expr(const Expr& e, const Row& row);
  /// The effective boolean value of `v` (section 17.2.2); none when it has none.
  std::optional<bool> ebv(const Value& v);
  /// SPARQL's ORDER BY order of two values (unbound first).
  int orderCompare(kb::TermId a, kb::TermId b);
  kb::TermId boolean(bool b);

  /// The (subject, object) pairs of a path; a bound end (not kAny) restricts it.
  std::vector<std::pair<kb::TermId, kb::TermId>> pathPairs(const Path& path, kb::TermId s,
                                                           kb::TermId o);

 private:
  Rows bgp(const std::vector<TriplePattern>& triples, const Row& seed);
  Value call(const Expr& e, const Row& row);
  Value compare(const std::string& op, kb::TermId a, kb::TermId b);
  Value aggregateValue(const Expr& agg, const Rows& rows);
  void group(const Query& q, Rows& rows);
  /// The variables a pattern binds that a SELECT * shows, in order of first appearance.
  void inScope(const Pattern& p, std::vector<VarId>& out) const;

  const kb::Store& store_;
  TermTable terms_;
  const std::vector<std::string>& names_;
  std::size_t width_;
  std::string base_;
  std::chrono::steady_clock::time_point deadline_ = std::chrono::steady_clock::time_point::max();
  unsigned long ticks_ = 0;
  friend struct Functions;
};

/// Whether two rows agree on every variable both bind; `merged` receives their union.
bool compatible(const Row& a, const Row& b);
Row merge(const Row& a, const Row& b);

}  // namespace ontoplan::sparql::detail
