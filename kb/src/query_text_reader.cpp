#include "query_text_reader.hpp"

#include <cctype>

#include "ontoplan/kb/literal_text.hpp"
#include "ontoplan/kb/vocabulary.hpp"

namespace ontoplan::kb {

namespace {

bool isNameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-' || c == '.' || static_cast<unsigned char>(c) >= 0x80;
}

bool isWordChar(char c) {
  return isNameChar(c) && c != '.';
}

bool sameLetters(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

}  // namespace

base::Diagnostic QueryTextReader::diagnostic(std::size_t at, std::string msg) const {
  return base::diagnosticAt(source_, text_, at, std::move(msg));
}

void QueryTextReader::fail(std::size_t at, std::string msg) const {
  throw diagnostic(at, std::move(msg));
}

void QueryTextReader::skip() {
  while (pos_ < text_.size()) {
    char c = text_[pos_];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      ++pos_;
    } else if (comments_ && c == '#') {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    } else {
      break;
    }
  }
}

bool QueryTextReader::accept(char c) {
  if (peek() != c) return false;
  ++pos_;
  return true;
}

void QueryTextReader::expect(char c, const char* what) {
  if (!accept(c)) {
    std::string found = pos_ < text_.size() ? base::quotedCharAt(text_, pos_) : "the end";
    fail(pos_, std::string("expected ") + what + ", found " + found);
  }
}

std::string_view QueryTextReader::peekWord() {
  skip();
  std::size_t end = pos_;
  while (end < text_.size() && isWordChar(text_[end])) ++end;
  return text_.substr(pos_, end - pos_);
}

std::string_view QueryTextReader::word() {
  auto w = peekWord();
  pos_ += w.size();
  return w;
}

bool QueryTextReader::acceptKeyword(std::string_view keyword) {
  auto w = peekWord();
  if (!sameLetters(w, keyword)) return false;
  // "PREFIX" must not be the start of "prefix:name".
  if (pos_ + w.size() < text_.size() && text_[pos_ + w.size()] == ':') return false;
  pos_ += w.size();
  return true;
}

QueryTerm QueryTextReader::constant(Term t) {
  TermId id = dict_.find(t).value_or(kNoTerm);
  return QueryTerm::constant(id, std::move(t));
}

QueryTerm QueryTextReader::term(Query& query) {
  skip();
  if (pos_ >= text_.size()) fail(pos_, "expected a term, found the end of the query");
  std::size_t start = pos_;
  char c = text_[pos_];
  if (c == '?' || c == '$') {
    ++pos_;
    while (pos_ < text_.size() && isWordChar(text_[pos_])) ++pos_;
    if (pos_ == start + 1) fail(start, std::string("empty variable name after '") + c + "'");
    return QueryTerm::variable(
        query.variable(std::string(text_.substr(start + 1, pos_ - start - 1))));
  }
  if (c == '<') {
    auto close = text_.find('>', pos_);
    auto space = text_.find_first_of(" \t\n\r", pos_);
    if (close == std::string_view::npos || (space != std::string_view::npos && space < close))
      fail(start, "unterminated IRI (missing '>')");
    std::string iri(text_.substr(pos_ + 1, close - pos_ - 1));
    pos_ = close + 1;
    return constant(Term::iri(iri));
  }
  if (c == '"' || c == '\'') {
    const std::size_t close = closingQuote(text_, start);
    const std::size_t lineEnd = text_.find('\n', start);
    if (close == std::string_view::npos || lineEnd < close)
      fail(start, "unterminated string literal");
    std::string lex;
    if (auto bad = appendUnescaped(text_.substr(start + 1, close - start - 1), lex))
      fail(start + 1 + bad->offset, bad->message);
    pos_ = close + 1;
    if (text_.substr(pos_, 2) == "^^") {
      pos_ += 2;
      std::size_t at = pos_;
      QueryTerm dt = term(query);
      if (dt.isVariable || dt.term.kind != TermKind::Iri) fail(at, "datatype must be an IRI");
      return constant(Term::literal(lex, dt.term.value));
    }
    if (pos_ < text_.size() && text_[pos_] == '@') {
      std::size_t ls = ++pos_;
      while (pos_ < text_.size() && isWordChar(text_[pos_])) ++pos_;
      if (pos_ == ls) fail(ls, "empty language tag");
      return constant(Term::langLiteral(lex, std::string(text_.substr(ls, pos_ - ls))));
    }
    return constant(Term::literal(lex));
  }
  if (c == '_' && text_.substr(pos_, 2) == "_:") {
    pos_ += 2;
    std::size_t ls = pos_;
    while (pos_ < text_.size() && isWordChar(text_[pos_])) ++pos_;
    if (pos_ == ls) fail(start, "empty blank node label");
    return constant(Term::blank(std::string(text_.substr(ls, pos_ - ls))));
  }
  if ((c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.') {
    ++pos_;
    while (pos_ < text_.size()) {
      char d = text_[pos_];
      bool exponentSign =
          (d == '+' || d == '-') && (text_[pos_ - 1] == 'e' || text_[pos_ - 1] == 'E');
      bool dotDigit =
          d == '.' && pos_ + 1 < text_.size() && text_[pos_ + 1] >= '0' && text_[pos_ + 1] <= '9';
      if (!(isWordChar(d) || exponentSign || dotDigit)) break;
      ++pos_;
    }
    std::string lex(text_.substr(start, pos_ - start));
    std::string dt(bareNumberDatatype(lex));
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
  if (word.empty())
    fail(start, "unexpected " + base::quotedCharAt(text_, start) + " where a term was expected");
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

}  // namespace ontoplan::kb
