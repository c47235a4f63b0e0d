// SPARQL 1.1 Update (the Update grammar of section 19): INSERT DATA, DELETE DATA, DELETE WHERE,
// DELETE/INSERT ... WHERE, LOAD, CLEAR, DROP, CREATE, ADD, MOVE, COPY, separated by ';'.
#include <cctype>

#include "ontoplan/base/diagnostic.hpp"
#include "parser_impl.hpp"

namespace ontoplan::sparql {

namespace detail {

namespace {

const char* const kNamedGraphs = "named graphs are not supported: ontoplan has one default graph";

}  // namespace

void Parser::checkGround(const std::vector<TriplePattern>& triples, bool allowBlanks,
                         const std::string& what, std::size_t offset) const {
  for (const auto& t : triples)
    for (const Node* n : {&t.s, &t.p, &t.o}) {
      if (!n->isVar) continue;
      bool blank = q_->variables[n->var].rfind("_:", 0) == 0;
      if (!blank) failAt(offset, what + " may not hold variables (?" + q_->variables[n->var] + ")");
      if (!allowBlanks) failAt(offset, what + " may not hold blank nodes");
    }
}

void Parser::quadPattern(std::vector<TriplePattern>& out, std::string& unsupported, bool ground) {
  expectPunct("{", "to open the triples");
  inTemplate_ = true;
  while (!isPunct("}")) {
    if (peek().kind == Token::Kind::End) fail("expected '}' to close the triples");
    if (acceptKeyword("GRAPH")) {
      unsupported = kNamedGraphs;
      if (ground && peek().kind == Token::Kind::Var)
        fail("a graph name in DATA may not be a variable");
      varOrTerm();
      expectPunct("{", "after GRAPH");
      std::vector<TriplePattern> ignored;
      triplesBlock(ignored, false);
      expectPunct("}", "to close the GRAPH block");
      acceptPunct(".");
      continue;
    }
    if (!atTriplesStart()) fail("expected triples or GRAPH");
    bool dotted = triplesBlock(out, false);
    if (!dotted && !isPunct("}") && !isKeyword("GRAPH")) fail("expected '.' or '}'");
  }
  advance();
  inTemplate_ = false;
}

std::string Parser::graphRefAll() {
  if (acceptKeyword("DEFAULT")) return "DEFAULT";
  if (acceptKeyword("NAMED")) return "NAMED";
  if (acceptKeyword("ALL")) return "ALL";
  expectKeyword("GRAPH");
  return iri().value;
}

std::string Parser::graphOrDefault() {
  if (acceptKeyword("DEFAULT")) return "DEFAULT";
  acceptKeyword("GRAPH");
  return iri().value;
}

UpdateOperation Parser::updateOperation() {
  UpdateOperation op;
  using K = UpdateOperation::Kind;
  std::size_t at = peek().offset;
  if (acceptKeyword("LOAD")) {
    op.kind = K::Load;
    op.verb = "LOAD";
    op.silent = acceptKeyword("SILENT");
    op.iri = iri().value;
    if (acceptKeyword("INTO")) {
      expectKeyword("GRAPH");
      iri();
      op.unsupported = kNamedGraphs;
    }
    return op;
  }
  for (const char* verb : {"CLEAR", "DROP"})
    if (acceptKeyword(verb)) {
      op.kind = K::Clear;
      op.verb = verb;
      op.silent = acceptKeyword("SILENT");
      op.target = graphRefAll();
      return op;
    }
  if (acceptKeyword("CREATE")) {
    op.kind = K::Create;
    op.verb = "CREATE";
    op.silent = acceptKeyword("SILENT");
    expectKeyword("GRAPH");
    op.target = iri().value;
    return op;
  }
  for (const char* verb : {"ADD", "MOVE", "COPY"})
    if (acceptKeyword(verb)) {
      op.kind = K::Transfer;
      op.verb = verb;
      op.silent = acceptKeyword("SILENT");
      op.target = graphOrDefault();
      expectKeyword("TO");
      op.destination = graphOrDefault();
      return op;
    }
  std::string with;
  if (acceptKeyword("WITH")) {
    iri();
    op.unsupported = kNamedGraphs;
  }
  if (isKeyword("INSERT") && isKeyword("DATA", 1)) {
    advance();
    advance();
    op.kind = K::InsertData;
    quadPattern(op.insert, op.unsupported, true);
    checkGround(op.insert, true, "INSERT DATA", at);
    // A blank node label names one node in one operation only.
    for (const auto& t : op.insert)
      for (const Node* n : {&t.s, &t.p, &t.o})
        if (n->isVar) {
          auto [it, fresh] = dataLabels_.emplace(q_->variables[n->var], operationIndex_);
          if (!fresh && it->second != operationIndex_)
            failAt(at, "blank node " + q_->variables[n->var] +
                           " is used in two operations of the request");
        }
    return op;
  }
  if (isKeyword("DELETE") && isKeyword("DATA", 1)) {
    advance();
    advance();
    op.kind = K::DeleteData;
    quadPattern(op.remove, op.unsupported, true);
    checkGround(op.remove, false, "DELETE DATA", at);
    return op;
  }
  if (isKeyword("DELETE") && isKeyword("WHERE", 1)) {
    advance();
    advance();
    op.kind = K::Modify;
    quadPattern(op.remove, op.unsupported, false);
    for (const auto& t : op.remove)
      for (const Node* n : {&t.s, &t.p, &t.o})
        if (n->isVar && q_->variables[n->var].rfind("_:", 0) == 0)
          failAt(at, "DELETE WHERE may not hold blank nodes");
    op.where.kind = Pattern::Kind::Bgp;
    op.where.triples = op.remove;
    return op;
  }
  op.kind = K::Modify;
  bool any = false;
  if (acceptKeyword("DELETE")) {
    quadPattern(op.remove, op.unsupported, false);
    for (const auto& t : op.remove)
      for (const Node* n : {&t.s, &t.p, &t.o})
        if (n->isVar && q_->variables[n->var].rfind("_:", 0) == 0)
          failAt(at, "a DELETE template may not hold blank nodes");
    any = true;
  }
  if (acceptKeyword("INSERT")) {
    quadPattern(op.insert, op.unsupported, false);
    any = true;
  }
  if (!any)
    fail(
        "expected an update operation (INSERT, DELETE, LOAD, CLEAR, DROP, CREATE, ADD, MOVE, "
        "COPY)");
  while (acceptKeyword("USING")) {
    acceptKeyword("NAMED");
    iri();
    op.unsupported = kNamedGraphs;
  }
  expectKeyword("WHERE");
  op.where = groupGraphPattern();
  return op;
}

UpdateRequest Parser::update() {
  Query scratch;  // holds the variables
  q_ = &scratch;
  cur_ = &scratch;
  UpdateRequest r;
  prologue();
  while (peek().kind != Token::Kind::End) {
    r.operations.push_back(updateOperation());
    ++operationIndex_;
    if (!acceptPunct(";")) break;
    prologue();
  }
  if (peek().kind != Token::Kind::End) fail("expected ';' between update operations");
  r.variables = scratch.variables;
  r.base = base_;
  return r;
}

}  // namespace detail

UpdateRequest parseUpdate(std::string_view text, const kb::PrefixMap& prefixes,
                          std::string_view source, std::string base) {
  return detail::parseText(text, prefixes, source, std::move(base), &detail::Parser::update);
}

bool looksLikeUpdate(std::string_view text) {
  std::size_t errorOffset = 0;
  std::string error;
  auto tokens = detail::tokenize(text, errorOffset, error);
  std::size_t i = 0;
  auto word = [&](std::size_t k) {
    std::string w =
        k < tokens.size() && tokens[k].kind == detail::Token::Kind::Name ? tokens[k].text : "";
    for (auto& c : w) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return w;
  };
  while (word(i) == "PREFIX" || word(i) == "BASE") i += word(i) == "PREFIX" ? 3 : 2;
  std::string w = word(i);
  for (const char* k :
       {"INSERT", "DELETE", "LOAD", "CLEAR", "DROP", "CREATE", "ADD", "MOVE", "COPY", "WITH"})
    if (w == k) return true;
  return false;
}

}  // namespace ontoplan::sparql
