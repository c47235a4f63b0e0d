#pragma once
// RDF terms: IRIs, blank nodes and literals, and the numeric view of literals.
#include <compare>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace ontoplan::kb {

enum class TermKind : std::uint8_t { Iri = 0, Blank = 1, Literal = 2 };

/// The value of a numeric literal. Integers stay exact; decimals and doubles are doubles.
/// Example: "3"^^xsd:integer is {Integer, 3}; "2.5"^^xsd:decimal is {Decimal, 2.5}.
struct Number {
  enum class Kind : std::uint8_t { Integer, Decimal, Double };
  Kind kind = Kind::Integer;
  std::int64_t integer = 0;
  double real = 0.0;

  static Number ofInteger(std::int64_t v) { return {Kind::Integer, v, static_cast<double>(v)}; }
  static Number ofDecimal(double v) { return {Kind::Decimal, 0, v}; }
  static Number ofDouble(double v) { return {Kind::Double, 0, v}; }
  double asDouble() const { return kind == Kind::Integer ? static_cast<double>(integer) : real; }
};

/// Numeric order of two numbers: exact on two integers, by double otherwise.
std::partial_ordering compare(const Number& a, const Number& b);

/// An RDF term held by value. A literal always has a datatype: plain literals are xsd:string,
/// language-tagged ones rdf:langString (RDF 1.1). Example: Term::literal("1.5", xsd:double).
struct Term {
  TermKind kind = TermKind::Iri;
  std::string value;     // IRI, blank-node label (without "_:"), or lexical form
  std::string datatype;  // literals only
  std::string lang;      // language-tagged literals only, lower case

  static Term iri(std::string iri);
  static Term blank(std::string label);
  static Term literal(std::string lexical, std::string datatype = {});
  static Term langLiteral(std::string lexical, std::string lang);
  static Term integer(std::int64_t v);
  static Term decimal(double v);
  static Term real(double v);
  static Term boolean(bool v);

  bool isIri() const { return kind == TermKind::Iri; }
  bool isBlank() const { return kind == TermKind::Blank; }
  bool isLiteral() const { return kind == TermKind::Literal; }

  /// The numeric value if this is a well-formed numeric literal.
  std::optional<Number> number() const;

  /// The N-Triples form: `<iri>`, `_:label`, `"lex"^^<dt>`, `"lex"@lang`, `"lex"`.
  std::string toNTriples() const;

  friend bool operator==(const Term&, const Term&) = default;
  friend auto operator<=>(const Term&, const Term&) = default;
};

/// Whether `datatype` is one of XML Schema's numeric types (integer family, decimal, double,
/// float).
bool isNumericDatatype(std::string_view datatype);

/// Parses `lexical` as a value of the numeric `datatype`; nullopt if not numeric or malformed.
std::optional<Number> parseNumber(std::string_view lexical, std::string_view datatype);

/// Formats a number as the lexical form of its datatype ("3", "2.5", "1.5E0").
std::string formatNumber(const Number& n);

/// Appends code point `cp` to `out` in UTF-8 (the caller has checked it is a character).
void appendUtf8(std::string& out, std::uint32_t cp);

/// Appends `text` to `out` with N-Triples string escapes (`\" \\ \n \r \t`).
void appendEscaped(std::string& out, std::string_view text);

}  // namespace ontoplan::kb
