// The N-Triples fast path: a hand-written line parser, since serd alone parses about 780k
// triples/s here and a bulk load must beat 1M/s. It interns straight from the input buffer and
// caches the previous subject and predicate, which repeat on consecutive lines.
#include <array>
#include <cstring>

#include "ontoplan/kb/literal_text.hpp"
#include "ontoplan/kb/rdf_parse.hpp"

namespace ontoplan::kb {

namespace {

struct SyntaxError {
  std::size_t offset;  // byte offset within the line
  std::string message;
};

// Bytes that end the fast scan of an IRI: forbidden characters and the escape backslash.
constexpr auto kIriSpecial = [] {
  std::array<bool, 256> t{};
  for (int c = 0; c <= 0x20; ++c) t[c] = true;
  for (unsigned char c : std::string_view("<\"{}|^`\\")) t[c] = true;
  return t;
}();

bool isAlpha(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}
bool isDigit(char c) {
  return c >= '0' && c <= '9';
}

/// Parses one line. Terms are views into the line when they have no escapes, else into the
/// parser's scratch strings.
class LineParser {
 public:
  LineParser(std::string_view line) : line_(line) {}

  void skipSpace() {
    while (pos_ < line_.size() && (line_[pos_] == ' ' || line_[pos_] == '\t')) ++pos_;
  }
  bool atEndOrComment() {
    skipSpace();
    return pos_ >= line_.size() || line_[pos_] == '#';
  }
  char peek() const { return pos_ < line_.size() ? line_[pos_] : '\0'; }
  std::size_t pos() const { return pos_; }
  [[noreturn]] void fail(std::string msg) const { throw SyntaxError{pos_, std::move(msg)}; }
  [[noreturn]] void failAt(std::size_t at, std::string msg) const {
    throw SyntaxError{at, std::move(msg)};
  }

  // Appends the character of the numeric escape whose backslash is raw[i] (raw starts at
  // `base` in the line); returns how many bytes it took.
  std::size_t numericEscape(std::string_view raw, std::size_t i, std::size_t base,
                            std::string& out) const {
    const NumericEscape e = readNumericEscape(raw, i);
    if (e.problem != NumericEscapeProblem::None)
      failAt(base + i, e.message(raw.substr(i, e.length)));
    appendUtf8(out, e.codePoint);
    return e.length;
  }

  // '<' IRI '>' ; returns the IRI text (unescaped).
  std::string_view iri(std::string& scratch) {
    std::size_t start = pos_;
    ++pos_;  // '<'
    std::size_t begin = pos_;
    auto close = line_.find('>', pos_);
    if (close == std::string_view::npos) failAt(start, "unterminated IRI (missing '>')");
    bool escaped = false;
    for (; pos_ < close; ++pos_) {
      auto c = static_cast<unsigned char>(line_[pos_]);
      if (!kIriSpecial[c]) continue;
      if (c == '\\') {
        escaped = true;
        continue;
      }
      fail(std::string("invalid character ") +
           (c <= 0x20 ? std::string("(space or control)") : std::string("'") + char(c) + "'") +
           " in IRI");
    }
    std::string_view raw = line_.substr(begin, pos_ - begin);
    ++pos_;  // '>'
    std::string_view value = raw;
    if (escaped) {
      scratch.clear();
      for (std::size_t i = 0; i < raw.size(); ++i) {
        if (raw[i] != '\\') {
          scratch += raw[i];
          continue;
        }
        if (i + 1 >= raw.size() || (raw[i + 1] != 'u' && raw[i + 1] != 'U'))
          failAt(begin + i, "only \\u and \\U escapes are allowed in IRIs");
        i += numericEscape(raw, i, begin, scratch) - 1;  // i: the escape's last byte
      }
      value = scratch;
    }
    // N-Triples IRIs are absolute: scheme ':' ...
    std::size_t k = 0;
    if (value.empty() || !isAlpha(value[0]))
      failAt(start, "relative IRI <" + std::string(value) + "> (N-Triples needs absolute IRIs)");
    while (k < value.size() && (isAlpha(value[k]) || isDigit(value[k]) || value[k] == '+' ||
                                value[k] == '-' || value[k] == '.'))
      ++k;
    if (k >= value.size() || value[k] != ':')
      failAt(start, "relative IRI <" + std::string(value) + "> (N-Triples needs absolute IRIs)");
    return value;
  }

  // '_:' label
  std::string_view blank() {
    std::size_t start = pos_;
    if (pos_ + 1 >= line_.size() || line_[pos_ + 1] != ':') fail("expected '_:' of a blank node");
    pos_ += 2;
    std::size_t begin = pos_;
    while (pos_ < line_.size()) {
      char c = line_[pos_];
      bool ok = isAlpha(c) || isDigit(c) || c == '_' || c == '-' || c == '.' ||
                (static_cast<unsigned char>(c) >= 0x80);
      if (!ok) break;
      ++pos_;
    }
    while (pos_ > begin && line_[pos_ - 1] == '.') --pos_;  // a label cannot end with '.'
    if (pos_ == begin) failAt(start, "empty blank node label");
    if (line_[begin] == '-' || line_[begin] == '.')
      failAt(begin, "blank node label cannot start with '-' or '.'");
    return line_.substr(begin, pos_ - begin);
  }

  // '"' ... '"' ; returns the unescaped lexical form
  std::string_view quoted(std::string& scratch) {
    std::size_t start = pos_;
    ++pos_;
    std::size_t begin = pos_;
    bool escaped = false;
    while (true) {
      if (pos_ >= line_.size()) failAt(start, "unterminated string literal");
      char c = line_[pos_];
      if (c == '"') break;
      if (c == '\\') {
        escaped = true;
        pos_ += 2;
        continue;
      }
      if (c == '\n' || c == '\r') fail("line break inside a string literal");
      ++pos_;
    }
    if (pos_ > line_.size()) failAt(start, "unterminated string literal");
    std::string_view raw = line_.substr(begin, pos_ - begin);
    ++pos_;
    if (!escaped) return raw;
    scratch.clear();
    if (auto bad = appendUnescaped(raw, scratch)) failAt(begin + bad->offset, bad->message);
    return scratch;
  }

  void expectDoubleCaret() {
    if (pos_ + 1 >= line_.size() || line_[pos_ + 1] != '^') fail("expected '^^' before a datatype");
    pos_ += 2;
  }

  std::string_view langTag() {
    ++pos_;  // '@'
    std::size_t begin = pos_;
    while (pos_ < line_.size() && isAlpha(line_[pos_])) ++pos_;
    if (pos_ == begin) fail("empty language tag");
    while (pos_ < line_.size() && line_[pos_] == '-') {
      std::size_t seg = ++pos_;
      while (pos_ < line_.size() && (isAlpha(line_[pos_]) || isDigit(line_[pos_]))) ++pos_;
      if (pos_ == seg) fail("empty language subtag");
    }
    return line_.substr(begin, pos_ - begin);
  }

 private:
  std::string_view line_;
  std::size_t pos_ = 0;
};

/// Raw IRI text -> id for the few IRIs that repeat on most lines (predicates, datatypes,
/// classes): a small direct-mapped cache in front of the dictionary.
class RecentIris {
 public:
  explicit RecentIris(Dictionary& dict) : dict_(dict) {}
  TermId intern(std::string_view iri) {
    std::size_t h = (iri.size() * 31 + static_cast<unsigned char>(iri.back()) * 7 +
                     static_cast<unsigned char>(iri[iri.size() / 2])) &
                    (kSize - 1);
    Entry& e = entries_[h];
    if (e.id != kNoTerm && e.text == iri) return e.id;
    e.text.assign(iri);
    e.id = dict_.internIri(iri);
    return e.id;
  }

 private:
  static constexpr std::size_t kSize = 64;
  struct Entry {
    std::string text;
    TermId id = kNoTerm;
  };
  Dictionary& dict_;
  std::array<Entry, kSize> entries_;
};

}  // namespace

std::vector<base::Diagnostic> parseNTriples(std::string_view text, std::string_view fileName,
                                            ParseTarget target, std::size_t maxErrors) {
  std::vector<base::Diagnostic> errors;
  Dictionary& dict = target.dictionary;
  std::string sScratch, pScratch, oScratch, dtScratch, blankKey;
  std::string lastSubjectText;
  TermId lastSubject = kNoTerm;
  RecentIris recent(dict);
  target.triples.reserve(target.triples.size() + text.size() / 80);

  unsigned lineNo = 0;
  std::size_t cursor = 0;
  while (cursor < text.size()) {
    ++lineNo;
    const char* nl =
        static_cast<const char*>(std::memchr(text.data() + cursor, '\n', text.size() - cursor));
    std::size_t end = nl ? static_cast<std::size_t>(nl - text.data()) : text.size();
    std::string_view line = text.substr(cursor, end - cursor);
    cursor = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    LineParser lp(line);
    if (lp.atEndOrComment()) continue;
    try {
      // Subject.
      TermId s;
      if (lp.peek() == '<') {
        auto v = lp.iri(sScratch);
        if (v == lastSubjectText && lastSubject != kNoTerm) {
          s = lastSubject;
        } else {
          s = dict.internIri(v);
          lastSubjectText.assign(v);
          lastSubject = s;
        }
      } else if (lp.peek() == '_') {
        auto v = lp.blank();
        blankKey = target.blankPrefix;
        blankKey += v;
        s = dict.internBlank(blankKey);
        lastSubject = kNoTerm;
      } else {
        lp.fail("expected a subject (IRI or blank node)");
      }
      lp.skipSpace();
      // Predicate.
      if (lp.peek() != '<') lp.fail("expected a predicate IRI");
      TermId p = recent.intern(lp.iri(pScratch));
      lp.skipSpace();
      // Object.
      TermId o;
      char c = lp.peek();
      if (c == '<') {
        o = dict.internIri(lp.iri(oScratch));
      } else if (c == '_') {
        auto v = lp.blank();
        blankKey = target.blankPrefix;
        blankKey += v;
        o = dict.internBlank(blankKey);
      } else if (c == '"') {
        auto lex = lp.quoted(oScratch);
        if (lp.peek() == '^') {
          lp.expectDoubleCaret();
          if (lp.peek() != '<') lp.fail("expected a datatype IRI after '^^'");
          auto dt = lp.iri(dtScratch);
          recent.intern(dt);  // keeps the datatype's namespace and suffix hot
          o = dict.internLiteral(lex, dt);
        } else if (lp.peek() == '@') {
          auto lang = lp.langTag();
          o = dict.internLiteral(lex, {}, lang);
        } else {
          o = dict.internLiteral(lex, {});
        }
      } else {
        lp.fail("expected an object (IRI, blank node or literal)");
      }
      lp.skipSpace();
      if (lp.peek() != '.') lp.fail("expected '.' at the end of the triple");
      LineParser last(line.substr(lp.pos() + 1));
      if (!last.atEndOrComment())
        throw SyntaxError{lp.pos() + 1 + last.pos(), "unexpected text after '.'"};
      target.triples.push_back({s, p, o});
    } catch (SyntaxError& e) {
      errors.push_back({std::string(fileName), lineNo, base::columnOf(line, e.offset), e.message});
      if (errors.size() >= maxErrors) {
        errors.push_back({std::string(fileName), lineNo, 0, "too many errors, giving up"});
        break;
      }
    }
  }
  return errors;
}

}  // namespace ontoplan::kb
