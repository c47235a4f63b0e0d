// SPARQL 1.1 expressions (section 17): operators with XPath's numeric promotion, RDF term
// equality, the effective boolean value, ORDER BY's order, and the builtin functions.
#include <cmath>
#include <cstdio>
#include <random>

#include "evaluator.hpp"
#include "literals.hpp"
#include "ontoplan/kb/vocabulary.hpp"
#include "string_functions.hpp"

namespace ontoplan::sparql::detail {

namespace {

namespace vocab = kb::vocab;
using kb::Number;

Number::Kind widest(const Number& a, const Number& b) {
  if (a.kind == Number::Kind::Double || b.kind == Number::Kind::Double) return Number::Kind::Double;
  if (a.kind == Number::Kind::Decimal || b.kind == Number::Kind::Decimal)
    return Number::Kind::Decimal;
  return Number::Kind::Integer;
}

// An xsd:dateTime or xsd:date as seconds since 1970 (UTC when it has a zone, else local), and
// whether it has a zone.
std::optional<std::pair<double, bool>> instantOf(const kb::Term& t) {
  bool isDate = t.datatype == "http://www.w3.org/2001/XMLSchema#date";
  if (t.datatype != vocab::kXsdDateTime && !isDate) return std::nullopt;
  const std::string& s = t.value;
  int y = 0, mo = 0, d = 0, h = 0, mi = 0, n = 0;
  double sec = 0;
  std::size_t i = 0;
  if (isDate) {
    if (std::sscanf(s.c_str(), "%d-%d-%d%n", &y, &mo, &d, &n) < 3) return std::nullopt;
  } else {
    if (std::sscanf(s.c_str(), "%d-%d-%dT%d:%d:%lf%n", &y, &mo, &d, &h, &mi, &sec, &n) < 6)
      return std::nullopt;
  }
  i = static_cast<std::size_t>(n);
  // Days from the civil date (proleptic Gregorian).
  int yy = mo <= 2 ? y - 1 : y;
  int era = (yy >= 0 ? yy : yy - 399) / 400;
  int yoe = yy - era * 400;
  int doy = (153 * (mo + (mo > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  int doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  double days = era * 146097.0 + doe - 719468;
  double value = days * 86400 + h * 3600 + mi * 60 + sec;
  std::string zone = s.substr(i);
  if (zone.empty()) return std::make_pair(value, false);
  if (zone == "Z") return std::make_pair(value, true);
  int zh = 0, zm = 0;
  if (std::sscanf(zone.c_str() + 1, "%d:%d", &zh, &zm) < 2) return std::nullopt;
  double offset = (zh * 3600 + zm * 60) * (zone[0] == '-' ? -1 : 1);
  return std::make_pair(value - offset, true);
}

}  // namespace

std::optional<bool> Evaluator::ebv(const Value& v) {
  if (!v) return std::nullopt;
  kb::Term t = terms_.term(*v);
  if (!t.isLiteral()) return std::nullopt;
  if (t.datatype == vocab::kXsdBoolean) {
    if (t.value == "true" || t.value == "1") return true;
    if (t.value == "false" || t.value == "0") return false;
    return false;  // an ill-formed boolean is false
  }
  if (kb::isNumericDatatype(t.datatype)) {
    auto n = t.number();
    if (!n) return false;
    return n->asDouble() != 0 && !std::isnan(n->asDouble());
  }
  if (isString(t)) return !t.value.empty();
  return std::nullopt;
}

int Evaluator::orderCompare(kb::TermId a, kb::TermId b) {
  if (a == b) return 0;
  if (a == kb::kAny) return -1;
  if (b == kb::kAny) return 1;
  kb::Term x = terms_.term(a), y = terms_.term(b);
  auto rank = [](const kb::Term& t) { return t.isBlank() ? 0 : t.isIri() ? 1 : 2; };
  if (rank(x) != rank(y)) return rank(x) < rank(y) ? -1 : 1;
  if (x.isLiteral()) {
    auto n = x.number(), m = y.number();
    if (n && m) {
      auto c = kb::compare(*n, *m);
      if (c < 0) return -1;
      if (c > 0) return 1;
    }
    if (x.value != y.value) return x.value < y.value ? -1 : 1;
    if (x.datatype != y.datatype) return x.datatype < y.datatype ? -1 : 1;
    if (x.lang != y.lang) return x.lang < y.lang ? -1 : 1;
    return 0;
  }
  return x.value < y.value ? -1 : x.value > y.value ? 1 : 0;
}

Value Evaluator::compare(const std::string& op, kb::TermId a, kb::TermId b) {
  kb::Term x = terms_.term(a), y = terms_.term(b);
  int c = 0;
  bool ordered = true;
  if (x.isLiteral() && y.isLiteral() && kb::isNumericDatatype(x.datatype) &&
      kb::isNumericDatatype(y.datatype)) {
    auto n = x.number(), m = y.number();
    if (!n || !m) {
      if (x == y && (op == "=" || op == "!=")) return boolean(op == "=");
      return std::nullopt;
    }
    auto o = kb::compare(*n, *m);
    if (o == std::partial_ordering::unordered) return boolean(op == "!=");
    c = o < 0 ? -1 : o > 0 ? 1 : 0;
  } else if (isString(x) && isString(y)) {
    c = x.value.compare(y.value);
  } else if (x.isLiteral() && y.isLiteral() && x.datatype == y.datatype &&
             x.datatype == vocab::kXsdBoolean) {
    auto bv = [](const std::string& s) { return s == "true" || s == "1"; };
    c = static_cast<int>(bv(x.value)) - static_cast<int>(bv(y.value));
  } else if (auto tx = instantOf(x), ty = instantOf(y); tx && ty && x.datatype == y.datatype) {
    if (tx->second != ty->second) {
      // One with a zone, one without: equal or ordered only beyond 14 hours (XPath).
      double gap = tx->first - ty->first;
      if (std::fabs(gap) <= 14 * 3600) return std::nullopt;
      c = gap < 0 ? -1 : 1;
    } else {
      c = tx->first < ty->first ? -1 : tx->first > ty->first ? 1 : 0;
    }
  } else if (isLangString(x) && isLangString(y) && x.lang == y.lang) {
    c = x.value.compare(y.value);
    ordered = op == "=" || op == "!=";
  } else {
    // RDF term equality (the operator table's fallback): the same term is equal; two
    // different literals of types without a comparison here may still be equal values, so
    // their (in)equality is an error; other different terms are unequal.
    ordered = false;
    if (op != "=" && op != "!=") return std::nullopt;
    bool same = x == y;
    auto known = [](const kb::Term& t) {
      return isStringLike(t) || t.datatype == vocab::kXsdBoolean || instantOf(t) ||
             (kb::isNumericDatatype(t.datatype) && t.number());
    };
    // A language-tagged string is never the value of a typed literal.
    if (!same && x.isLiteral() && y.isLiteral() && isLangString(x) != isLangString(y))
      return boolean(op == "!=");
    if (!same && x.isLiteral() && y.isLiteral() && (!known(x) || !known(y))) return std::nullopt;
    return boolean((op == "=") == same);
  }
  if (!ordered && op != "=" && op != "!=") return std::nullopt;
  if (op == "=") return boolean(c == 0);
  if (op == "!=") return boolean(c != 0);
  if (op == "<") return boolean(c < 0);
  if (op == ">") return boolean(c > 0);
  if (op == "<=") return boolean(c <= 0);
  return boolean(c >= 0);
}

Value Evaluator::expr(const Expr& e, const Row& row) {
  switch (e.kind) {
    case Expr::Kind::Leaf:
      if (e.leaf.isVar) {
        kb::TermId v = row[e.leaf.var];
        if (v == kb::kAny) return std::nullopt;
        return v;
      }
      return terms_.intern(e.leaf.term);
    case Expr::Kind::Exists:
    case Expr::Kind::NotExists: {
      bool any = !pattern(*e.pattern, row).empty();
      return boolean(any == (e.kind == Expr::Kind::Exists));
    }
    case Expr::Kind::Aggregate:
      return std::nullopt;  // replaced by its slot when parsed
    case Expr::Kind::Call:
      return call(e, row);
  }
  return std::nullopt;
}

Value Evaluator::call(const Expr& e, const Row& row) {
  const std::string& op = e.op;
  auto arg = [&](std::size_t i) { return expr(e.args[i], row); };
  if (op == "||" || op == "&&") {
    auto a = ebv(arg(0)), b = ebv(arg(1));
    bool isOr = op == "||";
    if (a && b) return boolean(isOr ? (*a || *b) : (*a && *b));
    if (isOr && ((a && *a) || (b && *b))) return boolean(true);
    if (!isOr && ((a && !*a) || (b && !*b))) return boolean(false);
    return std::nullopt;
  }
  if (op == "!") {
    auto a = ebv(arg(0));
    if (!a) return std::nullopt;
    return boolean(!*a);
  }
  if (op == "=" || op == "!=" || op == "<" || op == ">" || op == "<=" || op == ">=") {
    auto a = arg(0), b = arg(1);
    if (!a || !b) return std::nullopt;
    return compare(op, *a, *b);
  }
  if (op == "in" || op == "notin") {
    auto a = arg(0);
    if (!a) return std::nullopt;
    bool error = false;
    for (std::size_t i = 1; i < e.args.size(); ++i) {
      auto b = arg(i);
      if (!b) {
        error = true;
        continue;
      }
      auto eq = compare("=", *a, *b);
      if (!eq) {
        error = true;
        continue;
      }
      if (ebv(eq).value_or(false)) return boolean(op == "in");
    }
    if (error) return std::nullopt;
    return boolean(op == "notin");
  }
  if (op == "+" || op == "-" || op == "*" || op == "/" || op == "neg" || op == "plus") {
    auto num = [&](std::size_t i) -> std::optional<Numeric> {
      auto v = arg(i);
      if (!v) return std::nullopt;
      return numericOf(terms_.term(*v));
    };
    if (op == "neg" || op == "plus") {
      auto a = num(0);
      if (!a) return std::nullopt;
      if (op == "plus") return *arg(0);
      Number r = a->value;
      r.integer = -r.integer;
      r.real = -r.real;
      return terms_.intern(numericTerm(r, a->isFloat));
    }
    auto a = num(0), b = num(1);
    if (!a || !b) return std::nullopt;
    auto k = widest(a->value, b->value);
    // float op float (or float op decimal/integer) stays float; double wins over float.
    bool isFloat = (a->isFloat || b->isFloat) &&
                   !(a->value.kind == Number::Kind::Double && !a->isFloat) &&
                   !(b->value.kind == Number::Kind::Double && !b->isFloat);
    if (op == "/") {
      if (k == Number::Kind::Integer) k = Number::Kind::Decimal;
      if (b->value.asDouble() == 0 && k != Number::Kind::Double) return std::nullopt;
      double r = a->value.asDouble() / b->value.asDouble();
      return terms_.intern(numericTerm(
          k == Number::Kind::Double ? Number::ofDouble(r) : Number::ofDecimal(r), isFloat));
    }
    if (k == Number::Kind::Integer) {
      std::int64_t r = 0;
      const auto &x = a->value.integer, &y = b->value.integer;
      bool overflow = op == "+"   ? __builtin_add_overflow(x, y, &r)
                      : op == "-" ? __builtin_sub_overflow(x, y, &r)
                                  : __builtin_mul_overflow(x, y, &r);
      if (!overflow) return terms_.intern(numericTerm(Number::ofInteger(r)));
      k = Number::Kind::Double;
    }
    double x = a->value.asDouble(), y = b->value.asDouble();
    double r = op == "+" ? x + y : op == "-" ? x - y : x * y;
    return terms_.intern(numericTerm(
        k == Number::Kind::Double ? Number::ofDouble(r) : Number::ofDecimal(r), isFloat));
  }
  return callFunction(*this, e, row);
}

}  // namespace ontoplan::sparql::detail
