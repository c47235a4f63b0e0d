// SPARQL 1.1's lexical grammar (section 19.8): IRIs, prefixed names, variables, literals,
// keywords and punctuation; # comments and white space between tokens.
#include "lexer.hpp"

#include <cctype>
#include <cstdint>

#include "ontoplan/kb/literal_text.hpp"
#include "ontoplan/kb/term.hpp"

namespace ontoplan::sparql::detail {

namespace {

bool isNameStart(unsigned char c) {
  return std::isalpha(c) || c == '_' || c >= 0x80;
}
bool isNameChar(unsigned char c) {
  return isNameStart(c) || std::isdigit(c) || c == '-' || c == 0xB7;
}

class Lexer {
 public:
  Lexer(std::string_view text, std::size_t& errorOffset, std::string& error)
      : t_(text), errorOffset_(errorOffset), error_(error) {}

  std::vector<Token> run() {
    std::vector<Token> out;
    while (true) {
      skipSpace();
      Token tok;
      tok.offset = i_;
      if (i_ >= t_.size()) {
        out.push_back(tok);
        return out;
      }
      if (!next(tok)) {
        if (error_.empty()) fail(tok.offset, "unexpected character");
        tok = Token{};
        tok.offset = errorOffset_;
        out.push_back(tok);
        return out;
      }
      out.push_back(std::move(tok));
    }
  }

 private:
  char peek(std::size_t k = 0) const { return i_ + k < t_.size() ? t_[i_ + k] : '\0'; }
  void fail(std::size_t at, std::string message) {
    if (!error_.empty()) return;
    errorOffset_ = at;
    error_ = std::move(message);
  }

  void skipSpace() {
    while (i_ < t_.size()) {
      char c = t_[i_];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        ++i_;
      } else if (c == '#') {
        while (i_ < t_.size() && t_[i_] != '\n') ++i_;
      } else {
        break;
      }
    }
  }

  bool iri(Token& tok) {
    // < followed by an IRI's characters and >; otherwise the operator <.
    std::size_t j = i_ + 1;
    std::string value;
    while (j < t_.size()) {
      unsigned char c = static_cast<unsigned char>(t_[j]);
      if (c == '>') {
        tok.kind = Token::Kind::Iri;
        tok.text = value;
        i_ = j + 1;
        return true;
      }
      if (c <= 0x20 || c == '<' || c == '"' || c == '{' || c == '}' || c == '|' || c == '^' ||
          c == '`')
        return false;
      if (c == '\\') {  // only numeric escapes in an IRI
        if (j + 1 >= t_.size() || (t_[j + 1] != 'u' && t_[j + 1] != 'U')) return false;
        const kb::NumericEscape e = kb::readNumericEscape(t_, j);
        if (e.problem != kb::NumericEscapeProblem::None) {
          fail(j, e.message(t_.substr(j, e.length)));
          return false;
        }
        kb::appendUtf8(value, e.codePoint);
        j += e.length;
        continue;
      }
      value += static_cast<char>(c);
      ++j;
    }
    return false;
  }

  bool string(Token& tok) {
    char q = peek();
    bool longForm = peek(1) == q && peek(2) == q;
    i_ += longForm ? 3 : 1;
    const std::size_t begin = i_;
    while (true) {  // find the closing quote(s); escapes are read below
      if (i_ >= t_.size()) {
        fail(tok.offset, "unterminated string");
        return false;
      }
      char c = t_[i_];
      if (longForm ? c == q && peek(1) == q && peek(2) == q : c == q) break;
      if (!longForm && (c == '\n' || c == '\r')) {
        fail(i_, "line end inside a string (use a long string \"\"\"...\"\"\")");
        return false;
      }
      i_ += c == '\\' ? 2 : 1;
    }
    std::string value;
    if (auto bad = kb::appendUnescaped(t_.substr(begin, i_ - begin), value)) {
      fail(begin + bad->offset, bad->message + " in a string");
      return false;
    }
    i_ += longForm ? 3 : 1;
    tok.kind = Token::Kind::String;
    tok.text = std::move(value);
    return true;
  }

  bool number(Token& tok) {
    std::size_t j = i_;
    while (j < t_.size() && std::isdigit(static_cast<unsigned char>(t_[j]))) ++j;
    bool dot = false;
    if (j < t_.size() && t_[j] == '.' && j + 1 < t_.size() &&
        std::isdigit(static_cast<unsigned char>(t_[j + 1]))) {
      dot = true;
      ++j;
      while (j < t_.size() && std::isdigit(static_cast<unsigned char>(t_[j]))) ++j;
    }
    bool exp = false;
    if (j < t_.size() && (t_[j] == 'e' || t_[j] == 'E')) {
      std::size_t k = j + 1;
      if (k < t_.size() && (t_[k] == '+' || t_[k] == '-')) ++k;
      if (k < t_.size() && std::isdigit(static_cast<unsigned char>(t_[k]))) {
        exp = true;
        j = k;
        while (j < t_.size() && std::isdigit(static_cast<unsigned char>(t_[j]))) ++j;
      }
    }
    if (j == i_) return false;
    tok.kind = exp ? Token::Kind::Double : dot ? Token::Kind::Decimal : Token::Kind::Integer;
    tok.text = std::string(t_.substr(i_, j - i_));
    i_ = j;
    return true;
  }

  // A prefixed name's local part (after ':'), with \-escapes and %XX kept as written.
  void localName(std::string& out) {
    while (i_ < t_.size()) {
      unsigned char c = static_cast<unsigned char>(t_[i_]);
      if (isNameChar(c) || c == ':' || std::isdigit(c)) {
        out += static_cast<char>(c);
        ++i_;
      } else if (c == '%' && std::isxdigit(static_cast<unsigned char>(peek(1))) &&
                 std::isxdigit(static_cast<unsigned char>(peek(2)))) {
        out += t_.substr(i_, 3);
        i_ += 3;
      } else if (c == '\\' &&
                 std::string_view("_~.-!$&'()*+,;=/?#@%").find(peek(1)) != std::string_view::npos &&
                 peek(1) != '\0') {
        out += peek(1);
        i_ += 2;
      } else if (c == '.' && (isNameChar(static_cast<unsigned char>(peek(1))) || peek(1) == ':' ||
                              peek(1) == '%' || peek(1) == '\\')) {
        out += '.';
        ++i_;
      } else {
        break;
      }
    }
  }

  bool next(Token& tok) {
    char c = peek();
    unsigned char uc = static_cast<unsigned char>(c);
    if (c == '<' && iri(tok)) return true;
    if (!error_.empty()) return false;
    if (c == '"' || c == '\'') return string(tok);
    if (c == '?' || c == '$') {
      if (isNameChar(static_cast<unsigned char>(peek(1))) || std::isdigit(peek(1))) {
        std::size_t j = i_ + 1;
        while (j < t_.size() && (isNameChar(static_cast<unsigned char>(t_[j])))) ++j;
        tok.kind = Token::Kind::Var;
        tok.text = std::string(t_.substr(i_ + 1, j - i_ - 1));
        i_ = j;
        return true;
      }
    }
    if (c == '@' && std::isalpha(static_cast<unsigned char>(peek(1)))) {
      std::size_t j = i_ + 1;
      while (j < t_.size() && (std::isalnum(static_cast<unsigned char>(t_[j])) || t_[j] == '-'))
        ++j;
      tok.kind = Token::Kind::LangTag;
      tok.text = std::string(t_.substr(i_ + 1, j - i_ - 1));
      i_ = j;
      return true;
    }
    if (std::isdigit(uc) || (c == '.' && std::isdigit(static_cast<unsigned char>(peek(1)))))
      return number(tok);
    if (c == '_' && peek(1) == ':') {
      std::size_t j = i_ + 2;
      std::string label;
      while (j < t_.size() && (isNameChar(static_cast<unsigned char>(t_[j])) ||
                               (t_[j] == '.' && j + 1 < t_.size() &&
                                isNameChar(static_cast<unsigned char>(t_[j + 1])))))
        label += t_[j++];
      if (label.empty()) {
        fail(i_, "empty blank node label");
        return false;
      }
      tok.kind = Token::Kind::Blank;
      tok.text = label;
      i_ = j;
      return true;
    }
    if (isNameStart(uc) || c == ':') {
      std::size_t j = i_;
      while (j < t_.size() && (isNameChar(static_cast<unsigned char>(t_[j])) ||
                               (t_[j] == '.' && j + 1 < t_.size() &&
                                isNameChar(static_cast<unsigned char>(t_[j + 1])))))
        ++j;
      if (j < t_.size() && t_[j] == ':') {
        std::string text(t_.substr(i_, j - i_ + 1));
        i_ = j + 1;
        localName(text);
        tok.kind = Token::Kind::PName;
        tok.text = std::move(text);
        return true;
      }
      tok.kind = Token::Kind::Name;
      tok.text = std::string(t_.substr(i_, j - i_));
      i_ = j;
      return true;
    }
    if (c == '(' || c == '[') {
      std::size_t j = i_ + 1;
      while (j < t_.size() && (t_[j] == ' ' || t_[j] == '\t' || t_[j] == '\n' || t_[j] == '\r'))
        ++j;
      if (j < t_.size() && t_[j] == (c == '(' ? ')' : ']')) {
        tok.kind = c == '(' ? Token::Kind::Nil : Token::Kind::Anon;
        tok.text = c == '(' ? "()" : "[]";
        i_ = j + 1;
        return true;
      }
    }
    static const char* const two[] = {"!=", "<=", ">=", "&&", "||", "^^"};
    for (const char* p : two)
      if (c == p[0] && peek(1) == p[1]) {
        tok.kind = Token::Kind::Punct;
        tok.text = p;
        i_ += 2;
        return true;
      }
    if (std::string_view("{}()[].,;*/|^?+-!=<>").find(c) != std::string_view::npos) {
      tok.kind = Token::Kind::Punct;
      tok.text = std::string(1, c);
      ++i_;
      return true;
    }
    return false;
  }

  std::string_view t_;
  std::size_t i_ = 0;
  std::size_t& errorOffset_;
  std::string& error_;
};

}  // namespace

std::vector<Token> tokenize(std::string_view text, std::size_t& errorOffset, std::string& error) {
  return Lexer(text, errorOffset, error).run();
}

}  // namespace ontoplan::sparql::detail
