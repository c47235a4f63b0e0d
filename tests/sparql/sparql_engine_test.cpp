// The SPARQL engine on small data whose answers are worked out by hand in each test.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/sparql/evaluate.hpp"
#include "ontoplan/sparql/parser.hpp"

using namespace ontoplan;

namespace {

const char* kData = R"(@prefix ex: <http://example.org/#> .
ex:a ex:name "Ann" ; ex:age 41 ; ex:knows ex:b .
ex:b ex:name "Bob"@en ; ex:age 30 ; ex:knows ex:c .
ex:c ex:name "Cy" .
)";

class Sparql : public ::testing::Test {
 protected:
  void SetUp() override {
    kb::RdfLoader loader(store_);
    loader.addText(kData, kb::RdfSyntax::Turtle, "data.ttl");
    loader.commit();
  }
  sparql::QueryResult run(const std::string& body) {
    return sparql::runQuery(store_, sparql::parseQuery("PREFIX ex: <http://example.org/#>\n" + body,
                                                       store_.prefixes()));
  }
  // The rows as text: each cell's N-Triples form or "-" when unbound.
  std::vector<std::string> rows(const std::string& body) {
    auto r = run(body);
    std::vector<std::string> out;
    for (const auto& row : r.rows) {
      std::string line;
      for (const auto& c : row) line += (line.empty() ? "" : " ") + (c ? c->toNTriples() : "-");
      out.push_back(line);
    }
    return out;
  }
  kb::Store store_;
};

const std::string kInt = "^^<http://www.w3.org/2001/XMLSchema#integer>";

}  // namespace

TEST_F(Sparql, OptionalKeepsRowsWithoutAMatchAndAFilterOnAnUnboundVariableIsAnError) {
  // ex:c has no age: OPTIONAL keeps it unbound; ?a > 35 on it is an error, so FILTER drops it
  // unless !BOUND(?a) makes the || true.
  EXPECT_EQ(rows("SELECT ?x ?a WHERE { ?x ex:name ?n OPTIONAL { ?x ex:age ?a } } ORDER BY ?x"),
            (std::vector<std::string>{"<http://example.org/#a> \"41\"" + kInt,
                                      "<http://example.org/#b> \"30\"" + kInt,
                                      "<http://example.org/#c> -"}));
  EXPECT_EQ(rows("SELECT ?x WHERE { ?x ex:name ?n OPTIONAL { ?x ex:age ?a } FILTER(?a > 35) }"),
            (std::vector<std::string>{"<http://example.org/#a>"}));
  EXPECT_EQ(rows("SELECT ?x WHERE { ?x ex:name ?n OPTIONAL { ?x ex:age ?a } "
                 "FILTER(!BOUND(?a) || ?a > 35) } ORDER BY ?x"),
            (std::vector<std::string>{"<http://example.org/#a>", "<http://example.org/#c>"}));
}

TEST_F(Sparql, UnionMinusBindValuesAndPaths) {
  EXPECT_EQ(rows("SELECT ?x WHERE { { ?x ex:age 41 } UNION { ?x ex:age 30 } } ORDER BY ?x").size(),
            2u);
  EXPECT_EQ(rows("SELECT ?x WHERE { ?x ex:name ?n MINUS { ?x ex:age ?a } }"),
            (std::vector<std::string>{"<http://example.org/#c>"}));
  EXPECT_EQ(rows("SELECT ?y WHERE { ex:a ex:age ?a BIND(?a * 2 AS ?y) }"),
            (std::vector<std::string>{"\"82\"" + kInt}));
  EXPECT_EQ(rows("SELECT ?x ?n WHERE { VALUES ?x { ex:b ex:z } ?x ex:name ?n }"),
            (std::vector<std::string>{"<http://example.org/#b> \"Bob\"@en"}));
  // ex:a knows ex:b knows ex:c: one or more steps reach both, zero or more also ex:a itself.
  EXPECT_EQ(rows("SELECT ?y WHERE { ex:a ex:knows+ ?y } ORDER BY ?y").size(), 2u);
  EXPECT_EQ(rows("SELECT ?y WHERE { ex:a ex:knows* ?y } ORDER BY ?y").size(), 3u);
  // ?x ^knows/knows ?z: someone who knows ?x knows ?z: (b, b) through a, (c, c) through b.
  EXPECT_EQ(rows("SELECT ?x ?z WHERE { ?x ^ex:knows/ex:knows ?z } ORDER BY ?x"),
            (std::vector<std::string>{"<http://example.org/#b> <http://example.org/#b>",
                                      "<http://example.org/#c> <http://example.org/#c>"}));
  EXPECT_EQ(rows("SELECT ?x WHERE { ex:c ^ex:knows/^ex:knows ?x }"),
            (std::vector<std::string>{"<http://example.org/#a>"}));
}

TEST_F(Sparql, GroupByAndAggregates) {
  // Ages 41 and 30: count 2, sum 71, average 35.5, min 30, max 41.
  EXPECT_EQ(
      rows("SELECT (COUNT(*) AS ?c) (SUM(?a) AS ?s) (AVG(?a) AS ?m) (MIN(?a) AS ?lo) "
           "(MAX(?a) AS ?hi) WHERE { ?x ex:age ?a }"),
      (std::vector<std::string>{"\"2\"" + kInt + " \"71\"" + kInt +
                                " \"35.5\"^^<http://www.w3.org/2001/XMLSchema#decimal> \"30\"" +
                                kInt + " \"41\"" + kInt}));
  // No solutions: COUNT is 0 over the one empty group.
  EXPECT_EQ(rows("SELECT (COUNT(?x) AS ?c) WHERE { ?x ex:missing ?y }"),
            (std::vector<std::string>{"\"0\"" + kInt}));
  EXPECT_EQ(rows("SELECT ?k (COUNT(?x) AS ?c) WHERE { ?x ex:name ?n BIND(BOUND(?x) AS ?k) } "
                 "GROUP BY ?k HAVING (COUNT(?x) > 2)"),
            (std::vector<std::string>{"\"true\"^^<http://www.w3.org/2001/XMLSchema#boolean> \"3\"" +
                                      kInt}));
}

TEST_F(Sparql, FunctionsOnStrings) {
  EXPECT_EQ(
      rows(
          "SELECT (UCASE(?n) AS ?u) (STRLEN(?n) AS ?l) (LANG(?n) AS ?g) WHERE { ex:b ex:name ?n }"),
      (std::vector<std::string>{"\"BOB\"@en \"3\"" + kInt + " \"en\""}));
  EXPECT_EQ(rows("SELECT ?x WHERE { ?x ex:name ?n FILTER(REGEX(?n, '^b', 'i')) }"),
            (std::vector<std::string>{"<http://example.org/#b>"}));
  EXPECT_EQ(rows("SELECT (CONCAT(STR(?n), '!') AS ?s) (SUBSTR('hello', 2, 3) AS ?t) WHERE { ex:a "
                 "ex:name ?n }"),
            (std::vector<std::string>{"\"Ann!\" \"ell\""}));
}

TEST_F(Sparql, HashFunctionsGiveTheStandardTestVectors) {
  // RFC 1321's MD5("abc") and FIPS 180's SHA-1("abc") and SHA-256("abc").
  EXPECT_EQ(rows("SELECT (MD5('abc') AS ?m) (SHA1('abc') AS ?s) (SHA256('abc') AS ?t) {}"),
            (std::vector<std::string>{
                "\"900150983cd24fb0d6963f7d28e17f72\" \"a9993e364706816aba3e25717850c26c9cd0d89d\" "
                "\"ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad\""}));
  EXPECT_EQ(rows("SELECT (MD5(ex:a) AS ?m) {}"), (std::vector<std::string>{"-"}));  // an IRI: error
}

TEST_F(Sparql, AskConstructAndDescribe) {
  EXPECT_TRUE(run("ASK { ex:a ex:knows ex:b }").boolean);
  EXPECT_FALSE(run("ASK { ex:b ex:knows ex:a }").boolean);
  auto c = run("CONSTRUCT { ?y ex:knownBy ?x } WHERE { ?x ex:knows ?y }");
  EXPECT_EQ(c.triples.size(), 2u);
  auto d = run("DESCRIBE ex:a");
  EXPECT_EQ(d.triples.size(), 3u);
}

TEST_F(Sparql, ErrorsHaveTheirPosition) {
  try {
    sparql::parseQuery("SELECT ?x WHERE {\n  ?x zz:p ?y }", store_.prefixes(), "q.rq");
    FAIL();
  } catch (const base::InputError& e) {
    EXPECT_EQ(e.diagnostics().front().format(), "q.rq:2:6: unknown prefix 'zz:'");
  }
  try {
    sparql::parseQuery("SELECT ?x WHERE { ?x ?p ?y } GROUP", store_.prefixes(), "q.rq");
    FAIL();
  } catch (const base::InputError& e) {
    EXPECT_EQ(e.diagnostics().front().format(),
              "q.rq:1:35: expected BY, found the end of the query");
  }
}

namespace {

// Circles c0..c9 with radius i/2 (decimal), every third a Pillar.
kb::Store circles() {
  kb::Store store;
  auto tx = store.begin();
  tx.declarePrefix("ex", "http://ex.org/");
  auto ex = [](const std::string& l) { return kb::Term::iri("http://ex.org/" + l); };
  for (int i = 0; i < 10; ++i) {
    auto c = ex("c" + std::to_string(i));
    tx.add(c, kb::Term::iri("http://www.w3.org/1999/02/22-rdf-syntax-ns#type"), ex("Circle"));
    tx.add(c, ex("radius"), kb::Term::decimal(i / 2.0));
    if (i % 3 == 0)
      tx.add(c, kb::Term::iri("http://www.w3.org/1999/02/22-rdf-syntax-ns#type"), ex("Pillar"));
  }
  tx.commit();
  return store;
}

}  // namespace

TEST(SparqlFilters, MatchBruteForceOnRandomComparisons) {
  auto store = circles();
  std::mt19937 rng(7);
  const char* ops[] = {"=", "!=", "<", ">", "<=", ">="};
  for (int trial = 0; trial < 300; ++trial) {
    int op = static_cast<int>(rng() % 6), op2 = static_cast<int>(rng() % 6);
    double bound = static_cast<double>(rng() % 12) / 2.0,
           bound2 = static_cast<double>(rng() % 12) / 2.0;
    bool useOr = rng() % 2;
    std::size_t limit = rng() % 12;
    std::string text = "SELECT ?c WHERE { ?c ex:radius ?r FILTER(?r " + std::string(ops[op]) + " " +
                       std::to_string(bound) + (useOr ? " || " : " && ") + "?r " + ops[op2] + " " +
                       std::to_string(bound2) + ") } ORDER BY ?c LIMIT " + std::to_string(limit);
    auto holds = [](int o, double r, double b) {
      return o == 0   ? r == b
             : o == 1 ? r != b
             : o == 2 ? r < b
             : o == 3 ? r > b
             : o == 4 ? r <= b
                      : r >= b;
    };
    std::vector<std::string> expected;
    for (int i = 0; i < 10; ++i) {
      double r = i / 2.0;
      bool a = holds(op, r, bound), b = holds(op2, r, bound2);
      if (useOr ? (a || b) : (a && b)) expected.push_back("http://ex.org/c" + std::to_string(i));
    }
    std::sort(expected.begin(), expected.end());
    if (expected.size() > limit) expected.resize(limit);
    auto r = sparql::runQuery(store, sparql::parseQuery(text, store.prefixes()));
    std::vector<std::string> got;
    for (const auto& row : r.rows) got.push_back(row[0]->value);
    EXPECT_EQ(got, expected) << text;
  }
}

TEST(SparqlFilters, UnknownConstantsMatchNothing) {
  auto store = circles();
  auto run = [&](const std::string& t) {
    return sparql::runQuery(store, sparql::parseQuery(t, store.prefixes()));
  };
  EXPECT_TRUE(run("SELECT ?c WHERE { ?c a ex:Nothing }").rows.empty());
  auto n = run("SELECT (COUNT(*) AS ?n) WHERE { ?c a <http://nowhere/> }");
  ASSERT_EQ(n.rows.size(), 1u);
  EXPECT_EQ(n.rows[0][0]->value, "0");
}

TEST(SparqlText, IsRecognised) {
  EXPECT_TRUE(sparql::looksLikeSparql("  select ?x where { ?x ?p ?o }"));
  EXPECT_TRUE(sparql::looksLikeSparql("# c\nPREFIX ex: <http://ex.org/> SELECT ..."));
  EXPECT_TRUE(sparql::looksLikeSparql("ASK { ?x ?p ?o }"));
  EXPECT_FALSE(sparql::looksLikeSparql("(?x rdf:type ex:Pillar)"));
  EXPECT_FALSE(sparql::looksLikeSparql("prefix:name"));
}
