#include "literals.hpp"

#include <cmath>
#include <cstdio>

#include "ontoplan/kb/vocabulary.hpp"

namespace ontoplan::sparql::detail {

bool isString(const kb::Term& t) {
  return t.isLiteral() && t.lang.empty() && t.datatype == kb::vocab::kXsdString;
}
bool isLangString(const kb::Term& t) {
  return t.isLiteral() && !t.lang.empty();
}
bool isStringLike(const kb::Term& t) {
  return isString(t) || isLangString(t);
}

std::optional<Numeric> numericOf(const kb::Term& t) {
  if (!t.isLiteral() || !kb::isNumericDatatype(t.datatype)) return std::nullopt;
  auto n = t.number();
  if (!n) return std::nullopt;
  return Numeric{*n, t.datatype == kb::vocab::kXsdFloat};
}

kb::Term numericTerm(const kb::Number& n, bool isFloat) {
  namespace v = kb::vocab;
  if (n.kind == kb::Number::Kind::Integer)
    return kb::Term::literal(std::to_string(n.integer), std::string(v::kXsdInteger));
  if (n.kind == kb::Number::Kind::Double)
    return kb::Term::literal(kb::formatNumber(n),
                             std::string(isFloat ? v::kXsdFloat : v::kXsdDouble));
  double x = n.real;
  if (std::isfinite(x) && std::fabs(x) < 1e15) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.15g", x);
    std::string s = buf;
    if (s.find('e') == std::string::npos) {
      if (s.find('.') == std::string::npos) s += ".0";
      return kb::Term::literal(s, std::string(v::kXsdDecimal));
    }
  }
  return kb::Term::literal(kb::formatNumber(n), std::string(v::kXsdDecimal));
}

}  // namespace ontoplan::sparql::detail
