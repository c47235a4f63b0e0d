// SPARQL Update on small stores whose outcome each test works out by hand, and the closure of a
// knowledge base's rules kept through every operation.
#include <gtest/gtest.h>

#include <set>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/knowledge/knowledge_base.hpp"
#include "ontoplan/sparql/update.hpp"

using namespace ontoplan;

namespace {

const std::string kPrefix = "PREFIX ex: <http://example.org/#>\n";

std::set<std::string> triplesOf(const kb::Store& store, kb::Graph g) {
  std::set<std::string> out;
  const auto& d = store.dictionary();
  for (const auto& t : store.triples(g))
    out.insert(d.toNTriples(t.s) + " " + d.toNTriples(t.p) + " " + d.toNTriples(t.o));
  return out;
}

std::string ex(const std::string& s, const std::string& p, const std::string& o) {
  return "<http://example.org/#" + s + "> <http://example.org/#" + p + "> " + o;
}

void apply(kb::Store& store, const std::string& text) {
  sparql::applyUpdate(store, sparql::parseUpdate(kPrefix + text, store.prefixes()));
}

}  // namespace

TEST(SparqlUpdate, InsertDeleteAndModifyInOrder) {
  kb::Store store;
  apply(store, "INSERT DATA { ex:a ex:age 41 . ex:b ex:age 30 }");
  EXPECT_EQ(triplesOf(store, kb::Graph::Asserted).size(), 2u);
  // Each operation sees the one before: the second adds one year to the ages the first left.
  apply(
      store,
      "DELETE DATA { ex:b ex:age 30 } ;\n"
      "DELETE { ?x ex:age ?a } INSERT { ?x ex:age ?b } WHERE { ?x ex:age ?a BIND(?a + 1 AS ?b) }");
  EXPECT_EQ(triplesOf(store, kb::Graph::Asserted),
            (std::set<std::string>{
                ex("a", "age", "\"42\"^^<http://www.w3.org/2001/XMLSchema#integer>")}));
  apply(store, "DELETE WHERE { ?x ex:age ?a }");
  EXPECT_TRUE(triplesOf(store, kb::Graph::Asserted).empty());
}

TEST(SparqlUpdate, TemplateBlankNodesAreFreshForEachSolution) {
  kb::Store store;
  apply(store, "INSERT DATA { ex:a ex:p 1 . ex:b ex:p 2 }");
  apply(store, "INSERT { ?x ex:record _:r . _:r ex:value ?v } WHERE { ?x ex:p ?v }");
  std::set<kb::TermId> records;
  auto rec = store.dictionary().findIri("http://example.org/#record");
  ASSERT_TRUE(rec);
  for (const auto& t : store.triples(kb::Graph::Asserted))
    if (t.p == *rec) records.insert(t.o);
  EXPECT_EQ(records.size(), 2u);
}

TEST(SparqlUpdate, ErrorsAndRefusals) {
  kb::Store store;
  try {
    sparql::parseUpdate(kPrefix + "INSERT DATA { ex:a ex:p ?x }", store.prefixes(), "u.ru");
    FAIL();
  } catch (const base::InputError& e) {
    EXPECT_EQ(e.diagnostics().front().format(),
              "u.ru:2:1: INSERT DATA may not hold variables (?x)");
  }
  EXPECT_THROW(apply(store, "INSERT DATA { GRAPH ex:g { ex:a ex:p 1 } }"), std::runtime_error);
  EXPECT_TRUE(store.triples(kb::Graph::Asserted).empty());
  EXPECT_NO_THROW(apply(store, "CLEAR SILENT GRAPH ex:g"));
  EXPECT_THROW(apply(store, "LOAD <http://example.org/data.ttl>"), std::runtime_error);
}

TEST(SparqlUpdate, TheClosureFollowsEveryOperation) {
  knowledge::KnowledgeBase kb(":memory:");
  kb.addRuleFile(std::string(ONTOPLAN_SOURCE) + "/rules/std/rdfs.rules");
  auto run = [&](const std::string& text) {
    auto request = sparql::parseUpdate(kPrefix + text, kb.store().prefixes());
    kb.change([&](kb::Store& s) { sparql::applyUpdate(s, request); });
  };
  const std::string type = "<http://www.w3.org/1999/02/22-rdf-syntax-ns#type>";
  run("INSERT DATA { ex:A <http://www.w3.org/2000/01/rdf-schema#subClassOf> ex:B . ex:x a ex:A }");
  EXPECT_TRUE(triplesOf(kb.store(), kb::Graph::Derived)
                  .count("<http://example.org/#x> " + type + " <http://example.org/#B>"));
  // DELETE reaches the asserted triple; the derived one goes with it.
  run("DELETE WHERE { ex:x a ?c }");
  EXPECT_TRUE(triplesOf(kb.store(), kb::Graph::Derived).empty());
  EXPECT_EQ(triplesOf(kb.store(), kb::Graph::Asserted).size(), 1u);
  // A failing request changes nothing: the first operation is rolled back with the second.
  EXPECT_THROW(run("INSERT DATA { ex:y a ex:A } ; INSERT DATA { GRAPH ex:g { ex:y a ex:B } }"),
               std::runtime_error);
  EXPECT_EQ(triplesOf(kb.store(), kb::Graph::Asserted).size(), 1u);
  EXPECT_TRUE(triplesOf(kb.store(), kb::Graph::Derived).empty());
}
