// SPARQL 1.1 expressions (section 17): logical, relational and arithmetic operators, IN,
// builtin calls with their arities, IRI function calls (XSD casts), aggregates, EXISTS.
#include <cctype>
#include <map>

#include "parser_impl.hpp"

namespace ontoplan::sparql::detail {

namespace {

struct Arity {
  int min, max;  // max -1: any
};

const std::map<std::string, Arity>& builtins() {
  static const std::map<std::string, Arity> table = {
      {"STR", {1, 1}},       {"LANG", {1, 1}},           {"LANGMATCHES", {2, 2}},
      {"DATATYPE", {1, 1}},  {"BOUND", {1, 1}},          {"IRI", {1, 1}},
      {"URI", {1, 1}},       {"BNODE", {0, 1}},          {"RAND", {0, 0}},
      {"ABS", {1, 1}},       {"CEIL", {1, 1}},           {"FLOOR", {1, 1}},
      {"ROUND", {1, 1}},     {"CONCAT", {0, -1}},        {"SUBSTR", {2, 3}},
      {"STRLEN", {1, 1}},    {"REPLACE", {3, 4}},        {"UCASE", {1, 1}},
      {"LCASE", {1, 1}},     {"ENCODE_FOR_URI", {1, 1}}, {"CONTAINS", {2, 2}},
      {"STRSTARTS", {2, 2}}, {"STRENDS", {2, 2}},        {"STRBEFORE", {2, 2}},
      {"STRAFTER", {2, 2}},  {"YEAR", {1, 1}},           {"MONTH", {1, 1}},
      {"DAY", {1, 1}},       {"HOURS", {1, 1}},          {"MINUTES", {1, 1}},
      {"SECONDS", {1, 1}},   {"TIMEZONE", {1, 1}},       {"TZ", {1, 1}},
      {"NOW", {0, 0}},       {"UUID", {0, 0}},           {"STRUUID", {0, 0}},
      {"MD5", {1, 1}},       {"SHA1", {1, 1}},           {"SHA256", {1, 1}},
      {"SHA384", {1, 1}},    {"SHA512", {1, 1}},         {"COALESCE", {0, -1}},
      {"IF", {3, 3}},        {"STRLANG", {2, 2}},        {"STRDT", {2, 2}},
      {"SAMETERM", {2, 2}},  {"ISIRI", {1, 1}},          {"ISURI", {1, 1}},
      {"ISBLANK", {1, 1}},   {"ISLITERAL", {1, 1}},      {"ISNUMERIC", {1, 1}},
      {"REGEX", {2, 3}},
  };
  return table;
}

bool isAggregateName(const std::string& n) {
  return n == "COUNT" || n == "SUM" || n == "MIN" || n == "MAX" || n == "AVG" || n == "SAMPLE" ||
         n == "GROUP_CONCAT";
}

std::string upper(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

Expr call(std::string op, std::vector<Expr> args) {
  Expr e;
  e.kind = Expr::Kind::Call;
  e.op = std::move(op);
  e.args = std::move(args);
  return e;
}

}  // namespace

bool Parser::atBuiltin() const {
  if (peek().kind != Token::Kind::Name) return false;
  std::string n = upper(peek().text);
  return builtins().count(n) || isAggregateName(n) || n == "EXISTS" ||
         (n == "NOT" && isKeyword("EXISTS", 1));
}

Expr Parser::expression() {
  return orExpr();
}

Expr Parser::orExpr() {
  Expr e = andExpr();
  while (acceptPunct("||")) e = call("||", {std::move(e), andExpr()});
  return e;
}

Expr Parser::andExpr() {
  Expr e = relational();
  while (acceptPunct("&&")) e = call("&&", {std::move(e), relational()});
  return e;
}

Expr Parser::relational() {
  Expr e = additive();
  for (const char* op : {"=", "!=", "<", ">", "<=", ">="})
    if (acceptPunct(op)) return call(op, {std::move(e), additive()});
  bool negated = false;
  if (isKeyword("NOT") && isKeyword("IN", 1)) {
    advance();
    negated = true;
  }
  if (acceptKeyword("IN")) {
    std::vector<Expr> args{std::move(e)};
    if (peek().kind == Token::Kind::Nil) {
      advance();
    } else {
      expectPunct("(", "after IN");
      args.push_back(expression());
      while (acceptPunct(",")) args.push_back(expression());
      expectPunct(")", "to close the IN list");
    }
    return call(negated ? "notin" : "in", std::move(args));
  }
  if (negated) fail("expected IN after NOT");
  return e;
}

Expr Parser::additive() {
  Expr e = multiplicative();
  while (isPunct("+") || isPunct("-")) {
    std::string op = advance().text;
    e = call(op, {std::move(e), multiplicative()});
  }
  return e;
}

Expr Parser::multiplicative() {
  Expr e = unary();
  while (isPunct("*") || isPunct("/")) {
    std::string op = advance().text;
    e = call(op, {std::move(e), unary()});
  }
  return e;
}

Expr Parser::unary() {
  if (acceptPunct("!")) return call("!", {primary()});
  if (acceptPunct("+")) return call("plus", {primary()});
  if (acceptPunct("-")) return call("neg", {primary()});
  return primary();
}

Expr Parser::bracketed() {
  expectPunct("(", "to open an expression");
  Expr e = expression();
  expectPunct(")", "to close the expression");
  return e;
}

Expr Parser::constraint() {
  if (isPunct("(")) return bracketed();
  if (atBuiltin() || atIri()) return primary();
  fail("expected (expression), a builtin call or a function call");
}

std::vector<Expr> Parser::argList(bool allowDistinct, bool& distinct) {
  std::vector<Expr> args;
  if (peek().kind == Token::Kind::Nil) {
    advance();
    return args;
  }
  expectPunct("(", "to open the arguments");
  if (allowDistinct && acceptKeyword("DISTINCT")) distinct = true;
  if (acceptPunct(")")) return args;
  args.push_back(expression());
  while (acceptPunct(",")) args.push_back(expression());
  expectPunct(")", "to close the arguments");
  return args;
}

Expr Parser::aggregate(const std::string& name) {
  std::size_t at = peek().offset;
  advance();
  if (!aggregatesAllowed_) failAt(at, name + " is an aggregate: only in SELECT, HAVING, ORDER BY");
  Expr agg;
  agg.kind = Expr::Kind::Aggregate;
  agg.op = name;
  expectPunct("(", "after " + name);
  if (acceptKeyword("DISTINCT")) agg.distinct = true;
  if (name == "COUNT" && acceptPunct("*")) {
    agg.star = true;
  } else {
    bool saved = aggregatesAllowed_;
    aggregatesAllowed_ = false;  // aggregates do not nest
    agg.args.push_back(expression());
    aggregatesAllowed_ = saved;
  }
  if (name == "GROUP_CONCAT" && acceptPunct(";")) {
    expectKeyword("SEPARATOR");
    expectPunct("=", "after SEPARATOR");
    const Token& s = advance();
    if (s.kind != Token::Kind::String) failAt(s.offset, "expected a string after SEPARATOR =");
    agg.separator = s.text;
  }
  expectPunct(")", "to close " + name);
  VarId slot = variable("_:aggregate" + std::to_string(++fresh_));
  cur_->aggregates.push_back({slot, std::move(agg)});
  cur_->grouped = true;
  return Expr::leafOf(Node::variable(slot));
}

Expr Parser::builtinCall(const std::string& name) {
  std::size_t at = peek().offset;
  if (name == "NOT") {
    advance();
    expectKeyword("EXISTS");
    Expr e;
    e.kind = Expr::Kind::NotExists;
    e.pattern = std::make_shared<Pattern>(groupGraphPattern());
    return e;
  }
  if (name == "EXISTS") {
    advance();
    Expr e;
    e.kind = Expr::Kind::Exists;
    e.pattern = std::make_shared<Pattern>(groupGraphPattern());
    return e;
  }
  if (isAggregateName(name)) return aggregate(name);
  advance();
  const Arity& a = builtins().at(name);
  if (name == "BOUND") {
    expectPunct("(", "after BOUND");
    const Token& v = advance();
    if (v.kind != Token::Kind::Var) failAt(v.offset, "BOUND takes a variable");
    expectPunct(")", "to close BOUND");
    return call("BOUND", {Expr::leafOf(Node::variable(variable(v.text)))});
  }
  bool distinct = false;
  auto args = argList(false, distinct);
  int n = static_cast<int>(args.size());
  if (n < a.min || (a.max >= 0 && n > a.max))
    failAt(at, name + " takes " +
                   (a.min == a.max ? std::to_string(a.min)
                    : a.max < 0    ? "at least " + std::to_string(a.min)
                                   : std::to_string(a.min) + " to " + std::to_string(a.max)) +
                   " arguments, got " + std::to_string(n));
  std::string op = name == "URI" ? "IRI" : name == "ISURI" ? "ISIRI" : name;
  return call(op, std::move(args));
}

Expr Parser::primary() {
  const Token& t = peek();
  if (isPunct("(")) return bracketed();
  if (t.kind == Token::Kind::Var) {
    advance();
    return Expr::leafOf(Node::variable(variable(t.text)));
  }
  if (atBuiltin()) return builtinCall(upper(t.text));
  if (atIri()) {
    kb::Term f = iri();
    if (isPunct("(") || peek().kind == Token::Kind::Nil) {
      bool distinct = false;
      Expr e = call("", argList(true, distinct));
      e.iri = f.value;
      e.distinct = distinct;
      return e;
    }
    return Expr::leafOf(Node::constant(std::move(f)));
  }
  if (atLiteral()) return Expr::leafOf(Node::constant(literal()));
  if (t.kind == Token::Kind::Name) fail("unknown function " + t.text);
  fail("expected an expression");
}

}  // namespace ontoplan::sparql::detail
