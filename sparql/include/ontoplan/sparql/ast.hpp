#pragma once
// SPARQL 1.1 queries as the parser hands them to the evaluator: expressions, graph patterns in
// the algebra's shape (joins, optionals, unions, minus, filters, binds, values, sub-selects,
// property paths), solution modifiers and the four query forms.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ontoplan/kb/term.hpp"

namespace ontoplan::sparql {

using VarId = std::uint32_t;

/// A triple-pattern position or an expression leaf: a variable or a constant RDF term.
struct Node {
  bool isVar = false;
  VarId var = 0;
  kb::Term term;
  static Node variable(VarId v) { return {true, v, {}}; }
  static Node constant(kb::Term t) { return {false, 0, std::move(t)}; }
};

struct Pattern;

/// An expression: a leaf, an operator or a function call over sub-expressions.
/// `op` names the operator ("||", "&&", "=", "!=", "<", ">", "<=", ">=", "+", "-", "*", "/",
/// "!", "neg", "plus", "in", "notin") or the upper-case builtin ("STR", "REGEX", "COUNT"...);
/// `iri` is set for a call of an IRI function (an XSD cast or an unknown extension).
struct Expr {
  enum class Kind { Leaf, Call, Exists, NotExists, Aggregate } kind = Kind::Leaf;
  Node leaf;
  std::string op;
  std::string iri;
  std::vector<Expr> args;
  std::shared_ptr<Pattern> pattern;  // EXISTS / NOT EXISTS
  bool distinct = false;             // aggregates
  bool star = false;                 // COUNT(*)
  std::string separator = " ";       // GROUP_CONCAT
  static Expr leafOf(Node n) {
    Expr e;
    e.leaf = std::move(n);
    return e;
  }
};

/// A property path (SPARQL 1.1 section 9): an IRI, an inverse, a sequence, an alternative,
/// a repetition (*, +, ?) or a negated property set !(p | ^q).
struct Path {
  enum class Kind {
    Iri,
    Inverse,
    Sequence,
    Alternative,
    ZeroOrMore,
    OneOrMore,
    ZeroOrOne,
    Negated
  };
  Kind kind = Kind::Iri;
  kb::Term iri;
  std::vector<Path> parts;
  std::vector<kb::Term> negatedForward, negatedInverse;
};

struct TriplePattern {
  Node s, p, o;
  std::optional<Path> path;  // set when the predicate is a path other than one IRI
};

/// A graph pattern in algebra form.
struct Pattern {
  enum class Kind {
    Bgp,          // triples
    Join,         // children
    LeftJoin,     // children[0] OPTIONAL children[1] with filter `filters` (scoped to the optional)
    Union,        // children
    Minus,        // children[0] MINUS children[1]
    Filter,       // children[0] filtered by every expression of `filters`
    Extend,       // children[0] with var = expr (BIND)
    Values,       // vars and rows (kb::Term; an unbound cell is nullopt)
    SubSelect,    // query
    Empty,        // the one empty solution
    Unsupported,  // GRAPH or SERVICE: read, refused when evaluated (`unsupported` says why)
  };
  Kind kind = Kind::Empty;
  std::vector<TriplePattern> triples;
  std::vector<Pattern> children;
  std::vector<Expr> filters;
  VarId var = 0;
  Expr expr;
  std::vector<VarId> valueVars;
  std::vector<std::vector<std::optional<kb::Term>>> valueRows;
  std::shared_ptr<struct Query> query;
  std::string unsupported;
};

struct OrderKey {
  Expr expr;
  bool descending = false;
};

/// A projected column: a variable, or (expr AS ?var).
struct Projection {
  VarId var = 0;
  std::optional<Expr> expr;
  std::size_t offset = 0;  // of the variable in the text, for errors
};

struct Query {
  enum class Form { Select, Construct, Ask, Describe } form = Form::Select;
  std::vector<std::string> variables;  // every variable of the query by index (names without ?)
  Pattern where;
  bool distinct = false, reduced = false, selectAll = false;
  std::vector<Projection> projection;
  std::vector<Expr> groupBy;
  std::vector<std::optional<VarId>> groupAs;  // (expr AS ?v) in GROUP BY
  bool grouped = false;                       // GROUP BY or an aggregate in SELECT/HAVING
  std::vector<Expr> having;
  std::vector<OrderKey> orderBy;
  std::optional<std::size_t> limit;
  std::size_t offset = 0;
  std::vector<TriplePattern> construct;  // CONSTRUCT template
  std::vector<Node> describe;            // DESCRIBE targets (empty with `selectAll`: *)
  std::vector<std::string> from;         // FROM and FROM NAMED IRIs: read, refused when run
  std::string base;                      // what IRI() resolves a relative IRI against
  /// The aggregates of SELECT, HAVING and ORDER BY: the parser replaces each by a variable
  /// (`slot`) that holds its value for the group.
  struct Aggregate {
    VarId slot = 0;
    Expr call;
  };
  std::vector<Aggregate> aggregates;
};

}  // namespace ontoplan::sparql
