#pragma once
// Literals as SPARQL's operators see them (internal to sparql/): string kinds, and numeric
// results as literals: XPath's promotion
// integer < decimal < float < double, decimals computed in double precision and written with
// 15 significant digits (so 5.5 + 5.6 is 11.1, not 11.100000000000001).
#include "ontoplan/kb/term.hpp"

namespace ontoplan::sparql::detail {

/// A simple literal or xsd:string; a language-tagged string; either.
bool isString(const kb::Term& t);
bool isLangString(const kb::Term& t);
bool isStringLike(const kb::Term& t);

/// A numeric operand: its value and whether it is an xsd:float (kb::Number has no float).
struct Numeric {
  kb::Number value;
  bool isFloat = false;
};

/// The operand of a numeric literal; empty for anything else.
std::optional<Numeric> numericOf(const kb::Term& t);

/// The literal of a result, of type integer, decimal, float or double.
kb::Term numericTerm(const kb::Number& n, bool isFloat = false);

}  // namespace ontoplan::sparql::detail
