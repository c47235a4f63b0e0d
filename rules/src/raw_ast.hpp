#pragma once
// The syntax tree straight out of the grammar (internal to rules/): tokens as text with their
// byte offsets; the resolver turns it into the checked ast.hpp form.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace ontoplan::rules::raw {

struct Token {
  std::string text;
  std::size_t offset = 0;
};

struct Clause {
  bool builtin = false;
  Token name;  // builtin name
  std::vector<Token> terms;
  std::size_t offset = 0;
  /// A backward rule in a forward rule's head, `-> [ head <- body ]` (Jena's hybrid form):
  /// its clauses (plain ones: these do not nest further).
  bool nested = false;
  std::vector<Clause> nestedHead, nestedBody;
};

struct Rule {
  Token name;  // empty text when unnamed
  std::vector<Clause> body, head;
  bool backward = false;
  std::size_t offset = 0;
};

struct Directive {
  enum class Kind { Prefix, Include } kind = Kind::Prefix;
  Token prefix;  // "ex" (Prefix)
  Token iri;     // "<...>" text
  std::size_t offset = 0;
};

struct Item {
  bool isRule = true;
  Rule rule;
  Directive directive;
};

struct SyntaxError {
  std::size_t offset;
  std::string message;
};

struct Document {
  std::vector<Item> items;
  std::vector<SyntaxError> errors;
};

/// A functor token `name(arg, ...)` split into its name and argument tokens (offsets stay those
/// of the document); empty when `tok` is not a functor.
struct Functor {
  Token name;
  std::vector<Token> args;
};
std::optional<Functor> splitFunctor(const Token& tok);

/// Parses a rule file's text; syntax errors are collected (the parser resynchronises after
/// each), never thrown.
Document parseDocument(std::string_view text);

}  // namespace ontoplan::rules::raw
