#pragma once
// How RDF's text syntaxes write a literal's parts: the escapes inside a quoted string and the
// datatype a bare number has. N-Triples, Turtle, SPARQL, the rule files and the query patterns
// all read them here, so the same text means the same term everywhere.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace ontoplan::kb {

/// A malformed escape: the offset of its backslash in the text that was read, and why.
struct EscapeError {
  std::size_t offset = 0;
  std::string message;
};

/// What is wrong with a numeric escape (`\uXXXX`, `\UXXXXXXXX`), if anything.
enum class NumericEscapeProblem { None, Truncated, BadHexDigit, LoneSurrogate, OutOfRange };

/// One numeric escape read: the character it stands for and how many bytes of text it took
/// (from the backslash on; 12 for a UTF-16 surrogate pair written as two `\u` escapes).
struct NumericEscape {
  std::uint32_t codePoint = 0;
  std::size_t length = 0;
  NumericEscapeProblem problem = NumericEscapeProblem::None;
  /// What is wrong, naming the escape as `written` (empty when nothing is).
  std::string message(std::string_view written) const;
};

/// Reads the numeric escape whose backslash is text[at] (text[at + 1] is 'u' or 'U'). A high
/// surrogate followed by a low one in a second `\u` escape is one character (UTF-16's way, which
/// Turtle files written by Java tools use); a lone surrogate or a code point past U+10FFFF is
/// no character.
NumericEscape readNumericEscape(std::string_view text, std::size_t at);

/// Appends the body of a quoted string (the text between its quotes) to `out` with its escapes
/// read: a backslash before t, b, n, r, f, a quote or a backslash (Turtle's ECHAR) and the
/// numeric escapes. Any other escape, or a numeric one that is no character, is an error at its
/// backslash (what was read before it stays appended).
std::optional<EscapeError> appendUnescaped(std::string_view body, std::string& out);

/// The offset of the quote that closes a short string whose opening quote is text[open]
/// (backslash escapes skipped), or npos when the text ends first.
std::size_t closingQuote(std::string_view text, std::size_t open);

/// The XML Schema datatype a bare number has in Turtle, SPARQL and the rule files: double
/// with an exponent, decimal with a '.', integer otherwise. (The caller checks the syntax.)
std::string_view bareNumberDatatype(std::string_view token);

}  // namespace ontoplan::kb
