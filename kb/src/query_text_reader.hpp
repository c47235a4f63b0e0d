#pragma once
// Lexing shared by the query languages: terms (variables, IRIs, CURIEs, literals, numbers),
// keywords and punctuation, with errors located as source:line:column.
#include <string>
#include <string_view>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/kb/dictionary.hpp"
#include "ontoplan/kb/prefix_map.hpp"
#include "ontoplan/kb/query.hpp"

namespace ontoplan::kb {

/// A cursor over query text. Terms are looked up in the dictionary (never interned), variables
/// are numbered in the query being built. `#` starts a comment when comments are enabled.
class QueryTextReader {
 public:
  QueryTextReader(std::string_view text, PrefixMap prefixes, const Dictionary& dict,
                  std::string_view source, bool comments = false)
      : text_(text),
        prefixes_(std::move(prefixes)),
        dict_(dict),
        source_(source),
        comments_(comments) {}

  [[noreturn]] void fail(std::size_t at, std::string msg) const;
  base::Diagnostic diagnostic(std::size_t at, std::string msg) const;

  void skip();
  bool atEnd() {
    skip();
    return pos_ >= text_.size();
  }
  /// The next character after white space, or '\0' at the end.
  char peek() {
    skip();
    return pos_ < text_.size() ? text_[pos_] : '\0';
  }
  bool startsWith(std::string_view s) {
    skip();
    return text_.substr(pos_, s.size()) == s;
  }
  /// Consumes `c` if it is next.
  bool accept(char c);
  void expect(char c, const char* what);
  /// Consumes the keyword (case-insensitive, whole word) if it is next.
  bool acceptKeyword(std::string_view keyword);
  /// The next word (letters, digits, '_', '-') without consuming it.
  std::string_view peekWord();
  /// Reads a word (letters, digits, '_', '-'); empty when none is next.
  std::string_view word();

  /// Reads a variable, IRI, CURIE, literal, number, true/false, or `a` (rdf:type).
  QueryTerm term(Query& query);

  std::size_t pos() const { return pos_; }
  /// The position of the next token (after white space and comments).
  std::size_t here() {
    skip();
    return pos_;
  }
  void setPos(std::size_t p) { pos_ = p; }
  std::string_view text() const { return text_; }
  PrefixMap& prefixes() { return prefixes_; }

 private:
  QueryTerm constant(Term t);

  std::string_view text_;
  PrefixMap prefixes_;
  const Dictionary& dict_;
  std::string source_;
  bool comments_;
  std::size_t pos_ = 0;
};

}  // namespace ontoplan::kb
