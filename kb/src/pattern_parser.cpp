#include "ontoplan/kb/pattern_parser.hpp"

#include <array>

#include "ontoplan/kb/diagnostic.hpp"
#include "ontoplan/kb/vocabulary.hpp"

namespace ontoplan::kb {

namespace {

struct Builtin {
  std::string_view name;
  CompareOp op;
};
constexpr std::array<Builtin, 6> kBuiltins = {{{"equal", CompareOp::Equal},
                                               {"notEqual", CompareOp::NotEqual},
                                               {"lessThan", CompareOp::Less},
                                               {"greaterThan", CompareOp::Greater},
                                               {"le", CompareOp::LessEqual},
                                               {"ge", CompareOp::GreaterEqual}}};

bool isNameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-' || c == '.' || static_cast<unsigned char>(c) >= 0x80;
}

class PatternParser {
 public:
  PatternParser(std::string_view text, const PrefixMap& prefixes, const Dictionary& dict,
                std::string_view source)
      : text_(text), prefixes_(prefixes), dict_(dict), source_(source) {}

  Query parse() {
    skip();
    while (pos_ < text_.size()) {
      try {
        item();
      } catch (const Diagnostic& d) {
        errors_.push_back(d);
        recover();
      }
      skip();
      if (pos_ < text_.size() && text_[pos_] == ',') {
        ++pos_;
        skip();
      }
    }
    if (!errors_.empty()) throw InputError(errors_);
    return std::move(query_);
  }

 private:
  [[noreturn]] void fail(std::size_t at, std::string msg) const {
    throw diagnosticAt(source_, text_, at, std::move(msg));
  }
  void skip() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' ||
                                   text_[pos_] == '\n' || text_[pos_] == '\r'))
      ++pos_;
  }
  // After an error: continue after the next ')' so that later items are checked too.
  void recover() {
    auto close = text_.find(')', pos_);
    pos_ = close == std::string_view::npos ? text_.size() : close + 1;
  }
  void expect(char c, const char* what) {
    skip();
    if (pos_ >= text_.size() || text_[pos_] != c) fail(pos_, std::string("expected ") + what);
    ++pos_;
  }

  void item() {
    if (text_[pos_] == '(') {
      ++pos_;
      QueryAtom a;
      a.s = term();
      a.p = term();
      a.o = term();
      expect(')', "')' after the three terms of a triple pattern");
      if (!a.p.isVariable && a.p.term.kind != TermKind::Iri)
        fail(pos_, "the predicate of a triple pattern must be an IRI or a variable");
      query_.addAtom(std::move(a));
      return;
    }
    std::size_t start = pos_;
    while (pos_ < text_.size() && isNameChar(text_[pos_])) ++pos_;
    std::string_view name = text_.substr(start, pos_ - start);
    if (name.empty()) fail(start, std::string("unexpected '") + text_[start] + "'");
    skip();
    if (pos_ >= text_.size() || text_[pos_] != '(')
      fail(start, "expected '(' to start a triple pattern or a builtin call");
    const Builtin* builtin = nullptr;
    for (const auto& b : kBuiltins)
      if (b.name == name) builtin = &b;
    if (!builtin)
      fail(start, "unknown builtin '" + std::string(name) +
                      "' (queries support equal, notEqual, lessThan, greaterThan, le, ge)");
    ++pos_;
    std::vector<QueryTerm> args;
    skip();
    while (pos_ < text_.size() && text_[pos_] != ')') {
      args.push_back(term());
      skip();
      if (pos_ < text_.size() && text_[pos_] == ',') ++pos_;
      skip();
    }
    expect(')', "')' to close the builtin call");
    if (args.size() != 2)
      fail(start, std::string(name) + " takes 2 arguments, got " + std::to_string(args.size()));
    query_.addFilter({builtin->op, std::move(args[0]), std::move(args[1])});
  }

  QueryTerm constant(Term t) {
    TermId id = dict_.find(t).value_or(kNoTerm);
    return QueryTerm::constant(id, std::move(t));
  }

  QueryTerm term() {
    skip();
    if (pos_ >= text_.size()) fail(pos_, "expected a term, found the end of the pattern");
    std::size_t start = pos_;
    char c = text_[pos_];
    if (c == '?') {
      ++pos_;
      while (pos_ < text_.size() && isNameChar(text_[pos_])) ++pos_;
      if (pos_ == start + 1) fail(start, "empty variable name after '?'");
      return QueryTerm::variable(
          query_.variable(std::string(text_.substr(start + 1, pos_ - start - 1))));
    }
    if (c == '<') {
      auto close = text_.find('>', pos_);
      if (close == std::string_view::npos) fail(start, "unterminated IRI (missing '>')");
      std::string iri(text_.substr(pos_ + 1, close - pos_ - 1));
      pos_ = close + 1;
      return constant(Term::iri(iri));
    }
    if (c == '"' || c == '\'') {
      std::string lex;
      ++pos_;
      while (true) {
        if (pos_ >= text_.size()) fail(start, "unterminated string literal");
        char d = text_[pos_];
        if (d == c) break;
        if (d == '\\' && pos_ + 1 < text_.size()) {
          char e = text_[++pos_];
          lex += e == 'n' ? '\n' : e == 't' ? '\t' : e == 'r' ? '\r' : e;
        } else {
          lex += d;
        }
        ++pos_;
      }
      ++pos_;
      if (text_.substr(pos_, 2) == "^^") {
        pos_ += 2;
        QueryTerm dt = term();
        if (dt.isVariable || dt.term.kind != TermKind::Iri) fail(pos_, "datatype must be an IRI");
        return constant(Term::literal(lex, dt.term.value));
      }
      if (pos_ < text_.size() && text_[pos_] == '@') {
        std::size_t ls = ++pos_;
        while (pos_ < text_.size() && (isNameChar(text_[pos_]) && text_[pos_] != '.')) ++pos_;
        if (pos_ == ls) fail(ls, "empty language tag");
        return constant(Term::langLiteral(lex, std::string(text_.substr(ls, pos_ - ls))));
      }
      return constant(Term::literal(lex));
    }
    if (c == '_' && text_.substr(pos_, 2) == "_:") {
      pos_ += 2;
      std::size_t ls = pos_;
      while (pos_ < text_.size() && isNameChar(text_[pos_])) ++pos_;
      if (pos_ == ls) fail(start, "empty blank node label");
      return constant(Term::blank(std::string(text_.substr(ls, pos_ - ls))));
    }
    if ((c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.') {
      while (pos_ < text_.size() &&
             (isNameChar(text_[pos_]) || text_[pos_] == '+' || text_[pos_] == '-'))
        ++pos_;
      std::string lex(text_.substr(start, pos_ - start));
      bool exp = lex.find_first_of("eE") != std::string::npos;
      bool dot = lex.find('.') != std::string::npos;
      std::string dt(exp ? vocab::kXsdDouble : dot ? vocab::kXsdDecimal : vocab::kXsdInteger);
      if (!parseNumber(lex, dt)) fail(start, "malformed number '" + lex + "'");
      return constant(Term::literal(lex, dt));
    }
    // prefix:local, or a keyword.
    while (pos_ < text_.size() && (isNameChar(text_[pos_]) || text_[pos_] == ':')) ++pos_;
    std::string_view word = text_.substr(start, pos_ - start);
    while (!word.empty() && word.back() == '.') {  // a trailing '.' ends a statement, not a name
      word.remove_suffix(1);
      --pos_;
    }
    if (word.empty()) fail(start, std::string("unexpected '") + c + "' where a term was expected");
    if (word == "true" || word == "false")
      return constant(Term::literal(std::string(word), std::string(vocab::kXsdBoolean)));
    if (word == "a") return constant(Term::iri(std::string(vocab::kRdfType)));
    auto colon = word.find(':');
    if (colon == std::string_view::npos)
      fail(start,
           "'" + std::string(word) + "' is not a term (use ?var, <iri>, prefix:name or a literal)");
    auto iri = prefixes_.expand(word);
    if (!iri) fail(start, "unknown prefix '" + std::string(word.substr(0, colon + 1)) + "'");
    return constant(Term::iri(*iri));
  }

  std::string_view text_;
  const PrefixMap& prefixes_;
  const Dictionary& dict_;
  std::string source_;
  std::size_t pos_ = 0;
  Query query_;
  std::vector<Diagnostic> errors_;
};

}  // namespace

Query parsePattern(std::string_view text, const PrefixMap& prefixes, const Dictionary& dict,
                   std::string_view source) {
  return PatternParser(text, prefixes, dict, source).parse();
}

}  // namespace ontoplan::kb
