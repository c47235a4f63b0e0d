#pragma once
// From the list tree of a PDDL file to the AST (internal to pddl/): structure only; names and
// types are checked afterwards (check.cpp).
#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/pddl/ast.hpp"
#include "sexpr.hpp"

namespace ontoplan::pddl::detail {

/// Walks the node array of one file, building AST pieces; an error in one section or action is
/// recorded and the reader goes on with the next one, so that a file's errors come together.
class Reader {
 public:
  Reader(const SExprFile& f, std::string_view file);

  Domain domain();
  Problem problem();
  std::vector<base::Diagnostic>& errors() { return errors_; }
  /// The position of byte `offset` (for the checker).
  SourcePos positionOf(std::uint32_t offset) const;

 private:
  using Index = std::uint32_t;
  const SNode& node(Index i) const { return f_.nodes[i]; }
  bool isList(Index i) const { return node(i).kind == SNode::Kind::List; }
  std::string_view text(Index i) const { return f_.text.substr(node(i).offset, node(i).length); }
  std::vector<Index> children(Index list) const;
  SourcePos pos(Index i) const { return positionOf(node(i).offset); }
  [[noreturn]] void fail(Index i, std::string message) const;
  /// The value of number token i (-?digits[.digits]); fails when no double holds it.
  double number(Index i) const;
  void record(const base::Diagnostic& d) { errors_.push_back(d); }

  std::string lower(std::string_view s) const;
  std::string symbol(Index i, const char* what) const;  // a name, lower-cased
  std::string keyword(Index i) const;                   // a keyword without ':', lower-cased
  std::vector<Index> defineHeader(Index top, const char* kind, std::string& name);

  std::vector<std::string> requirements(const std::vector<Index>& items);
  std::vector<TypedName> typedList(const std::vector<Index>& items, bool variables);
  Term term(Index i) const;
  Atom atom(Index list, bool allowVariables) const;
  Expr expr(Index i) const;
  Condition condition(Index i, bool durative) const;
  Effect effect(Index i, bool durative) const;
  std::vector<DurationConstraint> durationConstraints(Index i) const;
  Action action(Index list, bool durative);
  InitElement initElement(Index i) const;

  const SExprFile& f_;
  std::string file_;
  std::vector<std::uint32_t> lineStarts_;
  std::vector<bool> asciiLine_;  // a line without multi-byte characters: column = byte + 1
  std::vector<base::Diagnostic> errors_;
  mutable std::size_t lastLine_ = 0;  // positions are mostly asked in increasing order
};

}  // namespace ontoplan::pddl::detail
