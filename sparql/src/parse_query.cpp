// SPARQL 1.1 queries: prologue, the four query forms, dataset clauses (refused) and solution
// modifiers; term helpers shared by the other parser files.
#include <algorithm>
#include <cctype>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/kb/iri.hpp"
#include "ontoplan/kb/vocabulary.hpp"
#include "ontoplan/sparql/parser.hpp"
#include "parser_impl.hpp"
#include "scope.hpp"

namespace ontoplan::sparql {

namespace detail {

namespace {

std::string upper(std::string_view s) {
  std::string out(s);
  for (auto& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

bool Parser::isKeyword(std::string_view word, std::size_t k) const {
  const Token& t = peek(k);
  return t.kind == Token::Kind::Name && upper(t.text) == word;
}

bool Parser::acceptPunct(std::string_view p) {
  if (!isPunct(p)) return false;
  advance();
  return true;
}

bool Parser::acceptKeyword(std::string_view word) {
  if (!isKeyword(word)) return false;
  advance();
  return true;
}

void Parser::expectPunct(std::string_view p, std::string_view what) {
  if (!acceptPunct(p)) fail("expected '" + std::string(p) + "' " + std::string(what));
}

void Parser::expectKeyword(std::string_view word) {
  if (!acceptKeyword(word)) fail("expected " + std::string(word));
}

void Parser::fail(std::string message) const {
  const Token& t = peek();
  std::string found = t.kind == Token::Kind::End ? "the end of the query" : "'" + t.text + "'";
  throw ParseError{t.offset, message + ", found " + found};
}

void Parser::failAt(std::size_t offset, std::string message) const {
  throw ParseError{offset, std::move(message)};
}

VarId Parser::variable(const std::string& name) {
  auto it = vars_.find(name);
  if (it != vars_.end()) return it->second;
  VarId id = static_cast<VarId>(q_->variables.size());
  q_->variables.push_back(name);
  vars_.emplace(name, id);
  return id;
}

VarId Parser::freshVariable() {
  return variable("_:fresh" + std::to_string(++fresh_));
}

std::string Parser::resolveIri(const std::string& iri, std::size_t offset) const {
  if (kb::hasScheme(iri)) return iri;
  if (base_.empty()) failAt(offset, "relative IRI <" + iri + "> without a BASE");
  return kb::resolveIri(base_, iri);
}

bool Parser::atIri() const {
  return peek().kind == Token::Kind::Iri || peek().kind == Token::Kind::PName;
}

kb::Term Parser::iri() {
  const Token& t = peek();
  if (t.kind == Token::Kind::Iri) {
    advance();
    return kb::Term::iri(resolveIri(t.text, t.offset));
  }
  if (t.kind == Token::Kind::PName) {
    advance();
    auto full = prefixes_.expand(t.text);
    if (!full) failAt(t.offset, "unknown prefix '" + t.text.substr(0, t.text.find(':') + 1) + "'");
    return kb::Term::iri(*full);
  }
  fail("expected an IRI");
}

bool Parser::atLiteral() const {
  auto k = peek().kind;
  return k == Token::Kind::String || k == Token::Kind::Integer || k == Token::Kind::Decimal ||
         k == Token::Kind::Double || isKeyword("TRUE") || isKeyword("FALSE") ||
         ((isPunct("+") || isPunct("-")) &&
          (peek(1).kind == Token::Kind::Integer || peek(1).kind == Token::Kind::Decimal ||
           peek(1).kind == Token::Kind::Double));
}

kb::Term Parser::literal() {
  namespace v = kb::vocab;
  if (acceptKeyword("TRUE")) return kb::Term::literal("true", std::string(v::kXsdBoolean));
  if (acceptKeyword("FALSE")) return kb::Term::literal("false", std::string(v::kXsdBoolean));
  std::string sign;
  if (isPunct("+") || isPunct("-")) sign = advance().text;
  const Token& t = advance();
  switch (t.kind) {
    case Token::Kind::Integer:
      return kb::Term::literal((sign == "-" ? "-" : sign) + t.text, std::string(v::kXsdInteger));
    case Token::Kind::Decimal:
      return kb::Term::literal(sign + t.text, std::string(v::kXsdDecimal));
    case Token::Kind::Double:
      return kb::Term::literal(sign + t.text, std::string(v::kXsdDouble));
    case Token::Kind::String: {
      if (peek().kind == Token::Kind::LangTag) {
        std::string lang = advance().text;
        for (auto& c : lang) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        return kb::Term::langLiteral(t.text, lang);
      }
      if (acceptPunct("^^")) return kb::Term::literal(t.text, iri().value);
      return kb::Term::literal(t.text);
    }
    default:
      failAt(t.offset, "expected a literal");
  }
}

Node Parser::varOrTerm() {
  const Token& t = peek();
  if (t.kind == Token::Kind::Var) {
    advance();
    return Node::variable(variable(t.text));
  }
  if (t.kind == Token::Kind::Blank) {
    advance();
    if (!inTemplate_) blankUses_.push_back({t.text, t.offset});
    return Node::variable(variable("_:" + t.text));
  }
  if (t.kind == Token::Kind::Anon) {
    advance();
    return Node::variable(freshVariable());
  }
  if (t.kind == Token::Kind::Nil) {
    advance();
    return Node::constant(kb::Term::iri(std::string(kb::vocab::kRdfNil)));
  }
  if (atIri()) return Node::constant(iri());
  if (atLiteral()) return Node::constant(literal());
  fail("expected a variable or an RDF term");
}

void Parser::prologue() {
  while (true) {
    if (acceptKeyword("BASE")) {
      const Token& t = advance();
      if (t.kind != Token::Kind::Iri) failAt(t.offset, "expected an IRI after BASE");
      base_ = base_.empty() || kb::hasScheme(t.text) ? t.text : kb::resolveIri(base_, t.text);
    } else if (acceptKeyword("PREFIX")) {
      const Token& name = advance();
      if (name.kind != Token::Kind::PName || name.text.find(':') + 1 != name.text.size())
        failAt(name.offset, "expected a prefix name such as ex: after PREFIX");
      const Token& t = advance();
      if (t.kind != Token::Kind::Iri) failAt(t.offset, "expected an IRI after PREFIX " + name.text);
      prefixes_.set(name.text.substr(0, name.text.size() - 1), resolveIri(t.text, t.offset));
    } else {
      return;
    }
  }
}

void Parser::datasetClauses() {
  while (acceptKeyword("FROM")) {
    acceptKeyword("NAMED");
    cur_->from.push_back(iri().value);
  }
}

void Parser::selectClause(Query& q) {
  expectKeyword("SELECT");
  if (acceptKeyword("DISTINCT"))
    q.distinct = true;
  else if (acceptKeyword("REDUCED"))
    q.reduced = true;
  if (acceptPunct("*")) {
    q.selectAll = true;
    return;
  }
  aggregatesAllowed_ = true;
  while (true) {
    if (peek().kind == Token::Kind::Var) {
      Projection p;
      p.offset = peek().offset;
      p.var = variable(advance().text);
      q.projection.push_back(std::move(p));
    } else if (acceptPunct("(")) {
      Projection p;
      p.expr = expression();
      expectKeyword("AS");
      const Token& v = advance();
      if (v.kind != Token::Kind::Var) failAt(v.offset, "expected a variable after AS");
      p.var = variable(v.text);
      p.offset = v.offset;
      for (const auto& other : q.projection)
        if (other.var == p.var) failAt(v.offset, "?" + v.text + " is projected twice");
      expectPunct(")", "to close (expression AS ?var)");
      q.projection.push_back(std::move(p));
    } else {
      break;
    }
  }
  aggregatesAllowed_ = false;
  if (q.projection.empty()) fail("expected variables, (expression AS ?var) or * after SELECT");
}

void Parser::solutionModifier(Query& q) {
  if (acceptKeyword("GROUP")) {
    expectKeyword("BY");
    q.grouped = true;
    bool any = false;
    while (true) {
      if (peek().kind == Token::Kind::Var) {
        q.groupBy.push_back(Expr::leafOf(Node::variable(variable(advance().text))));
        q.groupAs.push_back(std::nullopt);
      } else if (acceptPunct("(")) {
        q.groupBy.push_back(expression());
        std::optional<VarId> as;
        if (acceptKeyword("AS")) {
          const Token& v = advance();
          if (v.kind != Token::Kind::Var) failAt(v.offset, "expected a variable after AS");
          as = variable(v.text);
        }
        q.groupAs.push_back(as);
        expectPunct(")", "to close the GROUP BY expression");
      } else if (atBuiltin() || atIri()) {
        q.groupBy.push_back(primary());
        q.groupAs.push_back(std::nullopt);
      } else {
        break;
      }
      any = true;
    }
    if (!any) fail("expected a variable or an expression after GROUP BY");
  }
  if (acceptKeyword("HAVING")) {
    q.grouped = true;
    aggregatesAllowed_ = true;
    q.having.push_back(constraint());
    while (isPunct("(") || atBuiltin() || atIri()) q.having.push_back(constraint());
    aggregatesAllowed_ = false;
  }
  if (acceptKeyword("ORDER")) {
    expectKeyword("BY");
    aggregatesAllowed_ = true;
    bool any = false;
    while (true) {
      OrderKey k;
      if (acceptKeyword("ASC")) {
        k.expr = bracketed();
      } else if (acceptKeyword("DESC")) {
        k.descending = true;
        k.expr = bracketed();
      } else if (peek().kind == Token::Kind::Var) {
        k.expr = Expr::leafOf(Node::variable(variable(advance().text)));
      } else if (isPunct("(") || atBuiltin() || atIri()) {
        k.expr = constraint();
      } else {
        break;
      }
      q.orderBy.push_back(std::move(k));
      any = true;
    }
    aggregatesAllowed_ = false;
    if (!any) fail("expected an ordering condition after ORDER BY");
  }
  auto number = [&](const char* what) {
    const Token& t = advance();
    if (t.kind != Token::Kind::Integer)
      failAt(t.offset, std::string("expected a number after ") + what);
    return static_cast<std::size_t>(std::stoull(t.text));
  };
  for (int i = 0; i < 2; ++i) {
    if (acceptKeyword("LIMIT"))
      q.limit = number("LIMIT");
    else if (acceptKeyword("OFFSET"))
      q.offset = number("OFFSET");
  }
}

void Parser::valuesClause(Query& q) {
  if (!isKeyword("VALUES")) return;
  Pattern values = inlineData();
  Pattern joined;
  joined.kind = Pattern::Kind::Join;
  joined.children.push_back(std::move(q.where));
  joined.children.push_back(std::move(values));
  q.where = std::move(joined);
}

std::shared_ptr<Query> Parser::subSelect() {
  auto sub = std::make_shared<Query>();
  Query* outer = cur_;
  cur_ = sub.get();
  selectClause(*sub);
  acceptKeyword("WHERE");
  sub->where = groupGraphPattern();
  solutionModifier(*sub);
  checkGrouping(*sub);
  checkProjectionScope(*sub);
  valuesClause(*sub);
  cur_ = outer;
  return sub;
}

void Parser::checkBlankLabels(std::size_t from, int bgp) {
  for (std::size_t i = from; i < blankUses_.size(); ++i) {
    auto [it, fresh] = blankBgp_.emplace(blankUses_[i].label, bgp);
    if (!fresh && it->second != bgp)
      failAt(blankUses_[i].offset,
             "blank node _:" + blankUses_[i].label + " is used in two basic graph patterns");
  }
}

namespace {

void variablesOf(const Expr& e, std::vector<VarId>& out) {
  if (e.kind == Expr::Kind::Leaf && e.leaf.isVar) out.push_back(e.leaf.var);
  for (const auto& a : e.args) variablesOf(a, out);
}

}  // namespace

// With GROUP BY or an aggregate, SELECT may show only what is grouped on, aggregates and
// expressions of those (section 18.2.4.1).
void Parser::checkGrouping(const Query& q) const {
  if (!q.grouped) return;
  if (q.selectAll) failAt(0, "SELECT * cannot be used with GROUP BY or aggregates");
  std::vector<VarId> allowed;
  for (std::size_t i = 0; i < q.groupBy.size(); ++i) {
    if (q.groupAs[i])
      allowed.push_back(*q.groupAs[i]);
    else if (q.groupBy[i].kind == Expr::Kind::Leaf && q.groupBy[i].leaf.isVar)
      allowed.push_back(q.groupBy[i].leaf.var);
  }
  for (const auto& a : q.aggregates) allowed.push_back(a.slot);
  auto ok = [&](VarId v) { return std::find(allowed.begin(), allowed.end(), v) != allowed.end(); };
  for (const auto& p : q.projection) {
    if (!p.expr) {
      if (!ok(p.var))
        failAt(p.offset,
               "?" + q_->variables[p.var] + " is neither grouped on nor aggregated (GROUP BY)");
      continue;
    }
    std::vector<VarId> used;
    variablesOf(*p.expr, used);
    for (VarId v : used)
      if (!ok(v))
        failAt(p.offset, "the expression of ?" + q_->variables[p.var] + " uses ?" +
                             q_->variables[v] + ", which is neither grouped on nor aggregated");
    allowed.push_back(p.var);
  }
}

// (expr AS ?v) may not name a variable already in scope in the WHERE clause.
void Parser::checkProjectionScope(const Query& q) const {
  std::vector<VarId> scope;
  inScopeVariables(q.where, scope);
  for (const auto& p : q.projection)
    if (p.expr && std::find(scope.begin(), scope.end(), p.var) != scope.end())
      failAt(p.offset, "?" + q_->variables[p.var] + " is already bound by the WHERE clause");
}

Query Parser::query() {
  Query q;
  q_ = &q;
  cur_ = &q;
  prologue();
  if (isKeyword("SELECT")) {
    selectClause(q);
    datasetClauses();
    acceptKeyword("WHERE");
    q.where = groupGraphPattern();
    solutionModifier(q);
    checkGrouping(q);
    checkProjectionScope(q);
  } else if (acceptKeyword("CONSTRUCT")) {
    q.form = Query::Form::Construct;
    if (isPunct("{")) {
      advance();
      inTemplate_ = true;
      triplesBlock(q.construct, false);
      inTemplate_ = false;
      expectPunct("}", "to close the CONSTRUCT template");
      datasetClauses();
      acceptKeyword("WHERE");
      q.where = groupGraphPattern();
    } else {
      datasetClauses();
      expectKeyword("WHERE");
      expectPunct("{", "to open CONSTRUCT WHERE's pattern");
      Pattern bgp;
      bgp.kind = Pattern::Kind::Bgp;
      triplesBlock(bgp.triples, false);
      expectPunct("}", "to close CONSTRUCT WHERE's pattern");
      q.construct = bgp.triples;
      q.where = std::move(bgp);
    }
    solutionModifier(q);
  } else if (acceptKeyword("ASK")) {
    q.form = Query::Form::Ask;
    datasetClauses();
    acceptKeyword("WHERE");
    q.where = groupGraphPattern();
    solutionModifier(q);
  } else if (acceptKeyword("DESCRIBE")) {
    q.form = Query::Form::Describe;
    if (acceptPunct("*")) {
      q.selectAll = true;
    } else {
      while (peek().kind == Token::Kind::Var || atIri()) q.describe.push_back(varOrTerm());
      if (q.describe.empty()) fail("expected IRIs, variables or * after DESCRIBE");
    }
    datasetClauses();
    if (acceptKeyword("WHERE") || isPunct("{")) q.where = groupGraphPattern();
    solutionModifier(q);
  } else {
    fail("expected SELECT, CONSTRUCT, ASK or DESCRIBE");
  }
  valuesClause(q);
  if (peek().kind != Token::Kind::End) fail("unexpected text after the query");
  q.base = base_;
  return q;
}

}  // namespace detail

Query parseQuery(std::string_view text, const kb::PrefixMap& prefixes, std::string_view source,
                 std::string base) {
  return detail::parseText(text, prefixes, source, std::move(base), &detail::Parser::query);
}

bool looksLikeSparql(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    char c = text[i];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      ++i;
    } else if (c == '#') {
      while (i < text.size() && text[i] != '\n') ++i;
    } else {
      break;
    }
  }
  std::size_t j = i;
  while (j < text.size() && std::isalpha(static_cast<unsigned char>(text[j]))) ++j;
  std::string word = detail::upper(text.substr(i, j - i));
  if (j < text.size() && text[j] == ':') return false;  // a prefixed name such as prefix:x
  for (const char* k : {"PREFIX", "BASE", "SELECT", "CONSTRUCT", "ASK", "DESCRIBE", "INSERT",
                        "DELETE", "LOAD", "CLEAR", "DROP", "CREATE", "WITH"})
    if (word == k) return true;
  return false;
}

}  // namespace ontoplan::sparql
