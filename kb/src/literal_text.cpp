#include "ontoplan/kb/literal_text.hpp"

#include "ontoplan/kb/term.hpp"
#include "ontoplan/kb/vocabulary.hpp"

namespace ontoplan::kb {
namespace {

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// The n hex digits at text[from], or a problem.
NumericEscapeProblem hexValue(std::string_view text, std::size_t from, std::size_t n,
                              std::uint32_t& value) {
  if (from + n > text.size()) return NumericEscapeProblem::Truncated;
  value = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const int h = hexDigit(text[from + k]);
    if (h < 0) return NumericEscapeProblem::BadHexDigit;
    value = value * 16 + static_cast<std::uint32_t>(h);
  }
  return NumericEscapeProblem::None;
}

}  // namespace

std::string NumericEscape::message(std::string_view written) const {
  switch (problem) {
    case NumericEscapeProblem::None:
      return {};
    case NumericEscapeProblem::Truncated:
      return "truncated escape " + std::string(written);
    case NumericEscapeProblem::BadHexDigit:
      return "bad hex digit in escape " + std::string(written);
    case NumericEscapeProblem::LoneSurrogate:
      return std::string(written) + " is a lone surrogate, not a character";
    case NumericEscapeProblem::OutOfRange:
      return std::string(written) + " is past U+10FFFF, not a character";
  }
  return {};
}

NumericEscape readNumericEscape(std::string_view text, std::size_t at) {
  NumericEscape e;
  const std::size_t n = text[at + 1] == 'u' ? 4 : 8;
  e.length = 2 + n;
  e.problem = hexValue(text, at + 2, n, e.codePoint);
  if (e.problem != NumericEscapeProblem::None) return e;
  if (e.codePoint >= 0xD800 && e.codePoint <= 0xDBFF && n == 4 && text.substr(at + 6, 2) == "\\u") {
    std::uint32_t low = 0;
    if (hexValue(text, at + 8, 4, low) == NumericEscapeProblem::None && low >= 0xDC00 &&
        low <= 0xDFFF) {
      e.codePoint = 0x10000 + ((e.codePoint - 0xD800) << 10) + (low - 0xDC00);
      e.length = 12;
      return e;
    }
  }
  if (e.codePoint >= 0xD800 && e.codePoint <= 0xDFFF)
    e.problem = NumericEscapeProblem::LoneSurrogate;
  else if (e.codePoint > 0x10FFFF)
    e.problem = NumericEscapeProblem::OutOfRange;
  return e;
}

std::optional<EscapeError> appendUnescaped(std::string_view body, std::string& out) {
  std::size_t i = 0;
  while (i < body.size()) {
    const std::size_t slash = body.find('\\', i);
    out.append(body.substr(i, slash == std::string_view::npos ? body.npos : slash - i));
    if (slash == std::string_view::npos) break;
    if (slash + 1 >= body.size()) return EscapeError{slash, "a backslash ends the string"};
    const char e = body[slash + 1];
    i = slash + 2;
    switch (e) {
      case 't':
        out += '\t';
        break;
      case 'b':
        out += '\b';
        break;
      case 'n':
        out += '\n';
        break;
      case 'r':
        out += '\r';
        break;
      case 'f':
        out += '\f';
        break;
      case '"':
      case '\'':
      case '\\':
        out += e;
        break;
      case 'u':
      case 'U': {
        const NumericEscape n = readNumericEscape(body, slash);
        if (n.problem != NumericEscapeProblem::None)
          return EscapeError{slash, n.message(body.substr(slash, n.length))};
        appendUtf8(out, n.codePoint);
        i = slash + n.length;
        break;
      }
      default:
        return EscapeError{slash, std::string("unknown escape \\") + e +
                                      " (a string's escapes: \\t \\b \\n \\r \\f \\\" \\' "
                                      "\\\\ \\u \\U)"};
    }
  }
  return std::nullopt;
}

std::size_t closingQuote(std::string_view text, std::size_t open) {
  const char quote = text[open];
  for (std::size_t i = open + 1; i < text.size(); ++i) {
    if (text[i] == '\\')
      ++i;
    else if (text[i] == quote)
      return i;
  }
  return std::string_view::npos;
}

std::string_view bareNumberDatatype(std::string_view token) {
  if (token.find_first_of("eE") != std::string_view::npos) return vocab::kXsdDouble;
  if (token.find('.') != std::string_view::npos) return vocab::kXsdDecimal;
  return vocab::kXsdInteger;
}

}  // namespace ontoplan::kb
