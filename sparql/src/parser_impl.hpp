#pragma once
// The recursive-descent parser of SPARQL 1.1 (internal to sparql/): parse_query.cpp holds the
// prologue, query forms and solution modifiers, parse_pattern.cpp graph patterns, triples and
// property paths, parse_expression.cpp expressions and builtin calls.
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "lexer.hpp"
#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/kb/prefix_map.hpp"
#include "ontoplan/sparql/ast.hpp"
#include "ontoplan/sparql/update.hpp"

namespace ontoplan::sparql::detail {

/// Thrown inside the parser with the offending token's offset; parseQuery turns it into a
/// base::InputError at line and column.
struct ParseError {
  std::size_t offset;
  std::string message;
};

class Parser {
 public:
  Parser(std::vector<Token> tokens, kb::PrefixMap prefixes, std::string base)
      : toks_(std::move(tokens)), prefixes_(std::move(prefixes)), base_(std::move(base)) {}

  Query query();
  UpdateRequest update();

 private:
  friend struct PatternParser;
  // Tokens.
  const Token& peek(std::size_t k = 0) const { return toks_[std::min(pos_ + k, toks_.size() - 1)]; }
  const Token& advance() { return toks_[pos_ < toks_.size() - 1 ? pos_++ : pos_]; }
  bool isPunct(std::string_view p, std::size_t k = 0) const {
    return peek(k).kind == Token::Kind::Punct && peek(k).text == p;
  }
  bool isKeyword(std::string_view word, std::size_t k = 0) const;
  bool acceptPunct(std::string_view p);
  bool acceptKeyword(std::string_view word);
  void expectPunct(std::string_view p, std::string_view what);
  void expectKeyword(std::string_view word);
  [[noreturn]] void fail(std::string message) const;
  [[noreturn]] void failAt(std::size_t offset, std::string message) const;

  // Terms.
  VarId variable(const std::string& name);
  VarId freshVariable();
  std::string resolveIri(const std::string& iri, std::size_t offset) const;
  kb::Term iri();  // an IRI or prefixed name
  bool atIri() const;
  kb::Term literal();
  bool atLiteral() const;
  Node varOrTerm();

  // parse_update.cpp
  UpdateOperation updateOperation();
  void quadPattern(std::vector<TriplePattern>& out, std::string& unsupported, bool ground);
  std::map<std::string, std::size_t> dataLabels_;  // INSERT DATA blank labels -> operation
  std::size_t operationIndex_ = 0;
  std::string graphRefAll();
  std::string graphOrDefault();
  void checkGround(const std::vector<TriplePattern>& triples, bool allowBlanks,
                   const std::string& what, std::size_t offset) const;

  // parse_query.cpp
  void prologue();
  void selectClause(Query& q);
  void datasetClauses();
  void solutionModifier(Query& q);
  void valuesClause(Query& q);
  std::shared_ptr<Query> subSelect();

  // parse_pattern.cpp
  Pattern groupGraphPattern();
  /// Whether the block ended with a '.'.
  bool triplesBlock(std::vector<TriplePattern>& out, bool allowPaths);
  void propertyList(const Node& subject, std::vector<TriplePattern>& out, bool allowPaths);
  Node graphNode(std::vector<TriplePattern>& out, bool allowPaths);
  Path path();
  Path pathSequence();
  Path pathElt();
  Path pathPrimary();
  Pattern inlineData();
  bool atTriplesStart() const;

  // parse_expression.cpp
  Expr expression();
  Expr orExpr();
  Expr andExpr();
  Expr relational();
  Expr additive();
  Expr multiplicative();
  Expr unary();
  Expr primary();
  Expr builtinCall(const std::string& name);
  Expr bracketed();
  Expr constraint();  // FILTER's argument: (expr), a builtin call or a function call
  std::vector<Expr> argList(bool allowDistinct, bool& distinct);
  Expr aggregate(const std::string& name);
  bool atBuiltin() const;

  std::vector<Token> toks_;
  std::size_t pos_ = 0;
  kb::PrefixMap prefixes_;
  std::string base_;
  Query* q_ = nullptr;    // the outermost query: variables live there
  Query* cur_ = nullptr;  // the (sub-)query being read: its aggregates live there
  std::map<std::string, VarId> vars_;
  int fresh_ = 0;
  bool aggregatesAllowed_ = false;
  // Blank node labels: each may be used in one basic graph pattern only.
  struct BlankUse {
    std::string label;
    std::size_t offset;
  };
  std::vector<BlankUse> blankUses_;
  std::map<std::string, int> blankBgp_;
  int bgpCount_ = 0;
  bool inTemplate_ = false;
  void checkBlankLabels(std::size_t from, int bgp);
  void checkGrouping(const Query& q) const;
  void checkProjectionScope(const Query& q) const;
};

/// Tokenizes `text` and runs `read` (Parser::query or Parser::update) on a parser of it; an
/// error of either becomes a base::InputError at source:line:column.
template <typename Read>
auto parseText(std::string_view text, const kb::PrefixMap& prefixes, std::string_view source,
               std::string base, Read read) {
  std::size_t errorOffset = 0;
  std::string error;
  auto tokens = tokenize(text, errorOffset, error);
  if (!error.empty())
    throw base::InputError({base::diagnosticAt(source, text, errorOffset, error)});
  try {
    Parser parser(std::move(tokens), prefixes, std::move(base));
    return (parser.*read)();
  } catch (const ParseError& e) {
    throw base::InputError({base::diagnosticAt(source, text, e.offset, e.message)});
  }
}

}  // namespace ontoplan::sparql::detail
