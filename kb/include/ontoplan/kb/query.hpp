#pragma once
// Basic graph patterns with filters, and their evaluation over a store.
#include <array>
#include <compare>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ontoplan/kb/store.hpp"

namespace ontoplan::kb {

/// One position of a triple pattern or one filter operand: a variable, or a constant term.
/// A constant keeps the term as written, and its id in the store (kNoTerm when unknown).
struct QueryTerm {
  static QueryTerm variable(std::uint32_t index) { return {true, index, kNoTerm, {}}; }
  static QueryTerm constant(TermId id, Term term) { return {false, 0, id, std::move(term)}; }
  bool isVariable = false;
  std::uint32_t var = 0;
  TermId id = kNoTerm;
  Term term;
};

struct QueryAtom {
  QueryTerm s, p, o;
};

enum class CompareOp { Equal, NotEqual, Less, Greater, LessEqual, GreaterEqual };

/// A comparison's name in Jena's rule syntax, which the query patterns use too.
struct NamedComparison {
  std::string_view name;
  CompareOp op;
};
/// Jena's six comparison builtins: equal, notEqual, lessThan, greaterThan, le, ge.
inline constexpr std::array<NamedComparison, 6> kNamedComparisons = {
    {{"equal", CompareOp::Equal},
     {"notEqual", CompareOp::NotEqual},
     {"lessThan", CompareOp::Less},
     {"greaterThan", CompareOp::Greater},
     {"le", CompareOp::LessEqual},
     {"ge", CompareOp::GreaterEqual}}};

/// Whether `order` (of a left against a right operand) satisfies `op`.
bool holds(CompareOp op, std::partial_ordering order);

/// A comparison filter. Two numeric literals compare as numbers ("2"^^xsd:integer equals
/// "2.0"^^xsd:decimal); otherwise equality is term identity, two literals are ordered by their
/// lexical forms, and IRIs and blank nodes are neither less nor greater than anything. The
/// reasoner's comparison builtins follow the same rules.
struct QueryFilter {
  CompareOp op = CompareOp::Equal;
  QueryTerm lhs, rhs;
};

/// A conjunction of triple patterns over named variables, with filters.
/// Example: (?x rdf:type :Pillar) (?x :radius ?r) lessThan(?r, 2)
class Query {
 public:
  /// The index of variable `name` (without '?'), creating it on first use.
  std::uint32_t variable(const std::string& name);
  void addAtom(QueryAtom atom) { atoms_.push_back(std::move(atom)); }
  void addFilter(QueryFilter filter) { filters_.push_back(std::move(filter)); }
  const std::vector<std::string>& variables() const { return variables_; }
  const std::vector<QueryAtom>& atoms() const { return atoms_; }
  const std::vector<QueryFilter>& filters() const { return filters_; }

 private:
  std::vector<std::string> variables_;
  std::vector<QueryAtom> atoms_;
  std::vector<QueryFilter> filters_;
};

/// The order in which atoms are joined, and after which atom each filter runs.
struct JoinPlan {
  std::vector<std::size_t> order;                   // atom indexes
  std::vector<std::vector<std::size_t>> filtersAt;  // per step: filter indexes ready there
  std::vector<std::size_t> filtersFirst;            // filters over constants only
};

/// Greedy join order from index statistics: at each step the atom with the fewest expected
/// matches given the variables bound so far (exact range sizes for constant-only atoms,
/// per-predicate averages otherwise), preferring atoms connected to bound variables.
JoinPlan planJoin(const Store& store, const Query& query);

/// Evaluates the filter on bindings (kAny marks an unbound variable: the filter fails).
bool evaluateFilter(const Dictionary& dict, const QueryFilter& f, std::span<const TermId> row);

/// Calls `onRow` with the bindings of every solution (indexed by variable); stop by returning
/// false. Returns the number of solutions delivered. Index nested-loop join; no allocation per
/// matched triple.
std::size_t evaluate(const Store& store, const Query& query,
                     const std::function<bool(std::span<const TermId>)>& onRow);

/// All solutions, each a row of ids in variable order.
std::vector<std::vector<TermId>> solve(const Store& store, const Query& query);

}  // namespace ontoplan::kb
