// SPARQL 1.1's set functions (section 18.5.1.5): COUNT, SUM, AVG, MIN, MAX, SAMPLE,
// GROUP_CONCAT, over the rows of one group.
#include <set>

#include "evaluator.hpp"
#include "literals.hpp"
#include "ontoplan/kb/vocabulary.hpp"

namespace ontoplan::sparql::detail {

namespace {

using kb::Number;

Number add(const Number& a, const Number& b) {
  if (a.kind == Number::Kind::Integer && b.kind == Number::Kind::Integer) {
    std::int64_t r = 0;
    if (!__builtin_add_overflow(a.integer, b.integer, &r)) return Number::ofInteger(r);
    return Number::ofDouble(a.asDouble() + b.asDouble());
  }
  double r = a.asDouble() + b.asDouble();
  if (a.kind == Number::Kind::Double || b.kind == Number::Kind::Double) return Number::ofDouble(r);
  return Number::ofDecimal(r);
}

}  // namespace

Value Evaluator::aggregateValue(const Expr& agg, const Rows& rows) {
  const std::string& op = agg.op;
  if (op == "COUNT" && agg.star) {
    if (!agg.distinct)
      return terms_.intern(kb::Term::integer(static_cast<std::int64_t>(rows.size())));
    std::set<Row> distinct(rows.begin(), rows.end());
    return terms_.intern(kb::Term::integer(static_cast<std::int64_t>(distinct.size())));
  }
  // The values of the argument, errors left out (COUNT) or making the result an error (others).
  std::vector<kb::TermId> values;
  bool error = false;
  for (const auto& r : rows) {
    Value v = expr(agg.args[0], r);
    if (v)
      values.push_back(*v);
    else
      error = true;
  }
  if (agg.distinct) {
    std::vector<kb::TermId> unique;
    std::set<kb::TermId> seen;
    for (auto v : values)
      if (seen.insert(v).second) unique.push_back(v);
    values = std::move(unique);
  }
  if (op == "COUNT")
    return terms_.intern(kb::Term::integer(static_cast<std::int64_t>(values.size())));
  if (op == "SAMPLE") {
    if (values.empty()) return std::nullopt;
    return values.front();
  }
  if (op == "MIN" || op == "MAX") {
    if (values.empty()) return std::nullopt;
    kb::TermId best = values.front();
    for (auto v : values) {
      int c = orderCompare(v, best);
      if ((op == "MIN" && c < 0) || (op == "MAX" && c > 0)) best = v;
    }
    return best;
  }
  if (op == "GROUP_CONCAT") {
    if (error) return std::nullopt;
    std::string out;
    for (std::size_t i = 0; i < values.size(); ++i) {
      kb::Term t = terms_.term(values[i]);
      if (!t.isLiteral()) return std::nullopt;
      if (i) out += agg.separator;
      out += t.value;
    }
    return terms_.intern(kb::Term::literal(out));
  }
  // SUM and AVG.
  if (error) return std::nullopt;
  Number sum = Number::ofInteger(0);
  for (auto v : values) {
    kb::Term t = terms_.term(v);
    auto n = t.isLiteral() && kb::isNumericDatatype(t.datatype) ? t.number() : std::nullopt;
    if (!n) return std::nullopt;
    sum = add(sum, *n);
  }
  if (op == "SUM") return terms_.intern(numericTerm(sum));
  if (values.empty()) return terms_.intern(kb::Term::integer(0));
  double avg = sum.asDouble() / static_cast<double>(values.size());
  return terms_.intern(numericTerm(sum.kind == Number::Kind::Double ? Number::ofDouble(avg)
                                                                    : Number::ofDecimal(avg)));
}

}  // namespace ontoplan::sparql::detail
