// SPARQL 1.1 graph patterns (translated to the algebra as section 18.2.2 says), triples with
// their abbreviations, collections and blank-node property lists, property paths, VALUES.
#include <algorithm>
#include "ontoplan/kb/vocabulary.hpp"

#include "parser_impl.hpp"
#include "scope.hpp"

namespace ontoplan::sparql::detail {

namespace {

Pattern joinOf(Pattern a, Pattern b) {
  if (a.kind == Pattern::Kind::Empty) return b;
  if (b.kind == Pattern::Kind::Empty) return a;
  if (a.kind == Pattern::Kind::Bgp && b.kind == Pattern::Kind::Bgp) {
    for (auto& t : b.triples) a.triples.push_back(std::move(t));
    return a;
  }
  Pattern j;
  j.kind = Pattern::Kind::Join;
  j.children.push_back(std::move(a));
  j.children.push_back(std::move(b));
  return j;
}

kb::Term rdfType() {
  return kb::Term::iri(std::string(kb::vocab::kRdfType));
}

}  // namespace

bool Parser::atTriplesStart() const {
  auto k = peek().kind;
  return k == Token::Kind::Var || k == Token::Kind::Blank || k == Token::Kind::Anon ||
         k == Token::Kind::Nil || atIri() || atLiteral() || isPunct("(") || isPunct("[");
}

Pattern Parser::groupGraphPattern() {
  expectPunct("{", "to open a group graph pattern");
  if (isKeyword("SELECT")) {
    Pattern p;
    p.kind = Pattern::Kind::SubSelect;
    p.query = subSelect();
    expectPunct("}", "to close the sub-select");
    return p;
  }
  Pattern g;  // Empty
  std::vector<Expr> filters;
  int currentBgp = 0;
  while (!isPunct("}")) {
    if (peek().kind == Token::Kind::End) fail("expected '}' to close the group");
    if (atTriplesStart()) {
      Pattern bgp;
      bgp.kind = Pattern::Kind::Bgp;
      std::size_t labelsFrom = blankUses_.size();
      bool dotted = triplesBlock(bgp.triples, true);
      // Triples after a FILTER extend the same basic graph pattern; after anything else they
      // start a new one.
      if (g.kind != Pattern::Kind::Bgp) currentBgp = ++bgpCount_;
      checkBlankLabels(labelsFrom, currentBgp);
      g = joinOf(std::move(g), std::move(bgp));
      if (!dotted && atTriplesStart()) fail("expected '.' between triples");
      continue;
    }
    if (acceptKeyword("OPTIONAL")) {
      Pattern opt = groupGraphPattern();
      Pattern lj;
      lj.kind = Pattern::Kind::LeftJoin;
      if (opt.kind == Pattern::Kind::Filter) {
        lj.filters = std::move(opt.filters);
        Pattern inner = std::move(opt.children[0]);
        opt = std::move(inner);
      }
      lj.children.push_back(std::move(g));
      lj.children.push_back(std::move(opt));
      g = std::move(lj);
    } else if (acceptKeyword("MINUS")) {
      Pattern m;
      m.kind = Pattern::Kind::Minus;
      m.children.push_back(std::move(g));
      m.children.push_back(groupGraphPattern());
      g = std::move(m);
    } else if (acceptKeyword("FILTER")) {
      filters.push_back(constraint());
    } else if (acceptKeyword("BIND")) {
      expectPunct("(", "after BIND");
      Pattern e;
      e.kind = Pattern::Kind::Extend;
      e.expr = expression();
      expectKeyword("AS");
      const Token& v = advance();
      if (v.kind != Token::Kind::Var) failAt(v.offset, "expected a variable after AS");
      e.var = variable(v.text);
      std::vector<VarId> scope;
      inScopeVariables(g, scope);
      if (std::find(scope.begin(), scope.end(), e.var) != scope.end())
        failAt(v.offset, "BIND's ?" + v.text + " is already bound in this group");
      expectPunct(")", "to close BIND");
      e.children.push_back(std::move(g));
      g = std::move(e);
    } else if (isKeyword("VALUES")) {
      g = joinOf(std::move(g), inlineData());
    } else if (acceptKeyword("GRAPH") || isKeyword("SERVICE")) {
      bool service = acceptKeyword("SERVICE");
      if (service) acceptKeyword("SILENT");
      if (peek().kind != Token::Kind::Var && !atIri())
        fail(std::string("expected a variable or an IRI after ") + (service ? "SERVICE" : "GRAPH"));
      Pattern u;
      u.kind = Pattern::Kind::Unsupported;
      u.unsupported = service ? "SERVICE (federated query) is not supported"
                              : "GRAPH is not supported: ontoplan queries its one default graph";
      varOrTerm();
      groupGraphPattern();
      g = joinOf(std::move(g), std::move(u));
    } else if (isPunct("{")) {
      Pattern u = groupGraphPattern();
      if (isKeyword("UNION")) {
        Pattern un;
        un.kind = Pattern::Kind::Union;
        un.children.push_back(std::move(u));
        while (acceptKeyword("UNION")) un.children.push_back(groupGraphPattern());
        u = std::move(un);
      }
      // A nested group is joined as a unit (never merged into the enclosing BGP, and its
      // FILTER stays its own: OPTIONAL { { ... FILTER(...) } } is not OPTIONAL's filter).
      if (g.kind == Pattern::Kind::Empty && u.kind != Pattern::Kind::Filter) {
        g = std::move(u);
      } else {
        Pattern j;
        j.kind = Pattern::Kind::Join;
        j.children.push_back(std::move(g));
        j.children.push_back(std::move(u));
        g = std::move(j);
      }
    } else {
      fail("expected triples, OPTIONAL, MINUS, FILTER, BIND, VALUES, UNION or '}'");
    }
    acceptPunct(".");
  }
  advance();  // }
  if (!filters.empty()) {
    Pattern f;
    f.kind = Pattern::Kind::Filter;
    f.filters = std::move(filters);
    f.children.push_back(std::move(g));
    return f;
  }
  return g;
}

bool Parser::triplesBlock(std::vector<TriplePattern>& out, bool allowPaths) {
  bool dotted = false;
  while (atTriplesStart()) {
    dotted = false;
    if (isPunct("[") || isPunct("(")) {
      Node s = graphNode(out, allowPaths);
      if (!isPunct(".") && !isPunct("}") && peek().kind != Token::Kind::End)
        propertyList(s, out, allowPaths);
    } else {
      Node s = varOrTerm();
      propertyList(s, out, allowPaths);
    }
    if (!acceptPunct(".")) return false;
    dotted = true;
  }
  return dotted;
}

void Parser::propertyList(const Node& subject, std::vector<TriplePattern>& out, bool allowPaths) {
  while (true) {
    TriplePattern verb;
    if (peek().kind == Token::Kind::Var) {
      verb.p = Node::variable(variable(advance().text));
    } else if (isKeyword("A") && peek().text == "a") {
      advance();
      verb.p = Node::constant(rdfType());
    } else if (allowPaths &&
               (atIri() || isPunct("^") || isPunct("!") || isPunct("(") || isKeyword("A"))) {
      Path p = path();
      if (p.kind == Path::Kind::Iri)
        verb.p = Node::constant(p.iri);
      else
        verb.path = std::move(p);
    } else if (atIri()) {
      verb.p = Node::constant(iri());
    } else {
      fail("expected a predicate");
    }
    while (true) {
      Node o = graphNode(out, allowPaths);
      TriplePattern t = verb;
      t.s = subject;
      t.o = o;
      out.push_back(std::move(t));
      if (!acceptPunct(",")) break;
    }
    if (!acceptPunct(";")) return;
    while (acceptPunct(";")) {
    }
    // `;` may end the list: what follows must start a predicate to continue it.
    bool verbNext = peek().kind == Token::Kind::Var || atIri() ||
                    (isKeyword("A") && peek().text == "a") ||
                    (allowPaths && (isPunct("^") || isPunct("!") || isPunct("(")));
    if (!verbNext) return;
  }
}

Node Parser::graphNode(std::vector<TriplePattern>& out, bool allowPaths) {
  if (acceptPunct("[")) {
    Node b = Node::variable(freshVariable());
    propertyList(b, out, allowPaths);
    expectPunct("]", "to close the blank node's property list");
    return b;
  }
  if (acceptPunct("(")) {
    // A collection: a chain of rdf:first / rdf:rest cells ending with rdf:nil.
    namespace v = kb::vocab;
    std::vector<Node> items;
    while (!isPunct(")")) {
      if (peek().kind == Token::Kind::End) fail("expected ')' to close the collection");
      items.push_back(graphNode(out, allowPaths));
    }
    advance();
    Node head = Node::constant(kb::Term::iri(std::string(v::kRdfNil)));
    for (std::size_t i = items.size(); i-- > 0;) {
      Node cell = Node::variable(freshVariable());
      out.push_back({cell, Node::constant(kb::Term::iri(std::string(v::kRdfFirst))), items[i], {}});
      out.push_back({cell, Node::constant(kb::Term::iri(std::string(v::kRdfRest))), head, {}});
      head = cell;
    }
    return head;
  }
  return varOrTerm();
}

Path Parser::path() {
  Path first = pathSequence();
  if (!isPunct("|")) return first;
  Path alt;
  alt.kind = Path::Kind::Alternative;
  alt.parts.push_back(std::move(first));
  while (acceptPunct("|")) alt.parts.push_back(pathSequence());
  return alt;
}

Path Parser::pathSequence() {
  Path first = pathElt();
  if (!isPunct("/")) return first;
  Path seq;
  seq.kind = Path::Kind::Sequence;
  seq.parts.push_back(std::move(first));
  while (acceptPunct("/")) seq.parts.push_back(pathElt());
  return seq;
}

Path Parser::pathElt() {
  bool inverse = acceptPunct("^");
  Path p = pathPrimary();
  auto wrap = [&](Path::Kind k) {
    Path w;
    w.kind = k;
    w.parts.push_back(std::move(p));
    p = std::move(w);
  };
  if (acceptPunct("*"))
    wrap(Path::Kind::ZeroOrMore);
  else if (acceptPunct("+"))
    wrap(Path::Kind::OneOrMore);
  else if (isPunct("?"))
    advance(), wrap(Path::Kind::ZeroOrOne);
  if (inverse) wrap(Path::Kind::Inverse);
  return p;
}

Path Parser::pathPrimary() {
  Path p;
  if (isKeyword("A") && peek().text == "a") {
    advance();
    p.iri = rdfType();
    return p;
  }
  if (atIri()) {
    p.iri = iri();
    return p;
  }
  if (acceptPunct("(")) {
    p = path();
    expectPunct(")", "to close the path");
    return p;
  }
  if (acceptPunct("!")) {
    p.kind = Path::Kind::Negated;
    auto one = [&] {
      bool inv = acceptPunct("^");
      kb::Term t;
      if (isKeyword("A") && peek().text == "a") {
        advance();
        t = rdfType();
      } else {
        t = iri();
      }
      (inv ? p.negatedInverse : p.negatedForward).push_back(std::move(t));
    };
    if (acceptPunct("(")) {
      if (!isPunct(")")) {
        one();
        while (acceptPunct("|")) one();
      }
      expectPunct(")", "to close the negated property set");
    } else if (peek().kind == Token::Kind::Nil) {
      advance();
    } else {
      one();
    }
    return p;
  }
  fail("expected a property path");
}

Pattern Parser::inlineData() {
  expectKeyword("VALUES");
  Pattern v;
  v.kind = Pattern::Kind::Values;
  auto cell = [&]() -> std::optional<kb::Term> {
    if (acceptKeyword("UNDEF")) return std::nullopt;
    if (atIri()) return iri();
    if (atLiteral()) return literal();
    fail("expected an IRI, a literal or UNDEF in VALUES");
  };
  if (peek().kind == Token::Kind::Var) {
    v.valueVars.push_back(variable(advance().text));
    expectPunct("{", "to open the VALUES rows");
    while (!acceptPunct("}")) v.valueRows.push_back({cell()});
    return v;
  }
  if (peek().kind == Token::Kind::Nil) {
    advance();
  } else {
    expectPunct("(", "or a variable after VALUES");
    while (peek().kind == Token::Kind::Var) v.valueVars.push_back(variable(advance().text));
    expectPunct(")", "to close the VALUES variables");
  }
  expectPunct("{", "to open the VALUES rows");
  while (!acceptPunct("}")) {
    std::vector<std::optional<kb::Term>> row;
    if (peek().kind == Token::Kind::Nil) {
      advance();
    } else {
      expectPunct("(", "to open a VALUES row");
      while (!acceptPunct(")")) row.push_back(cell());
    }
    if (row.size() != v.valueVars.size())
      fail("a VALUES row has " + std::to_string(row.size()) + " values for " +
           std::to_string(v.valueVars.size()) + " variables");
    v.valueRows.push_back(std::move(row));
  }
  return v;
}

}  // namespace ontoplan::sparql::detail
