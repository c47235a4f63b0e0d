#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "ontoplan/kb/diagnostic.hpp"
#include "ontoplan/kb/sparql.hpp"

using namespace ontoplan::kb;

namespace {

constexpr const char* kType = "http://www.w3.org/1999/02/22-rdf-syntax-ns#type";

Term ex(const std::string& local) {
  return Term::iri("http://ex.org/" + local);
}

// Circles c0..c9 with radius i/2 (decimal), every third a Pillar, labels on the even ones.
Store circles() {
  Store store;
  auto tx = store.begin();
  tx.declarePrefix("ex", "http://ex.org/");
  for (int i = 0; i < 10; ++i) {
    auto c = ex("c" + std::to_string(i));
    tx.add(c, Term::iri(kType), ex("Circle"));
    tx.add(c, ex("radius"), Term::decimal(i / 2.0));
    if (i % 3 == 0) tx.add(c, Term::iri(kType), ex("Pillar"));
    if (i % 2 == 0) tx.add(c, ex("label"), Term::literal("l" + std::to_string(i % 4)));
  }
  tx.commit();
  return store;
}

std::vector<std::vector<std::string>> run(const Store& store, const std::string& text) {
  auto q = parseSparqlSelect(text, store.prefixes(), store.dictionary());
  auto r = runSelect(store, q);
  std::vector<std::vector<std::string>> out;
  for (const auto& row : r.rows) {
    std::vector<std::string> cells;
    for (auto id : row) cells.push_back(store.dictionary().value(id));
    out.push_back(cells);
  }
  return out;
}

std::size_t countOf(const Store& store, const std::string& text) {
  auto r = runSelect(store, parseSparqlSelect(text, store.prefixes(), store.dictionary()));
  EXPECT_TRUE(r.count.has_value());
  return r.count.value_or(SIZE_MAX);
}

std::string errorOf(const Store& store, const std::string& text) {
  try {
    parseSparqlSelect(text, store.prefixes(), store.dictionary(), "q");
  } catch (const InputError& e) {
    return e.diagnostics().at(0).format();
  }
  return "no error";
}

}  // namespace

TEST(Sparql, SelectWithFilterOrderAndLimit) {
  auto store = circles();
  auto rows = run(store,
                  "SELECT ?c ?r WHERE { ?c a ex:Circle ; ex:radius ?r . FILTER(?r >= 1 && ?r < 3) }"
                  " ORDER BY DESC(?r) LIMIT 3");
  // radii 1.0 .. 2.5 are c2..c5; descending, first three.
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0][0], "http://ex.org/c5");
  EXPECT_EQ(rows[1][0], "http://ex.org/c4");
  EXPECT_EQ(rows[2][0], "http://ex.org/c3");
}

TEST(Sparql, OrderByComparesNumbersByValue) {
  auto store = circles();
  auto rows = run(store, "SELECT ?r WHERE { ?c ex:radius ?r } ORDER BY ?r");
  ASSERT_EQ(rows.size(), 10u);
  for (std::size_t i = 1; i < rows.size(); ++i)
    EXPECT_LT(std::stod(rows[i - 1][0]), std::stod(rows[i][0]));
  auto offset = run(store, "SELECT ?r WHERE { ?c ex:radius ?r } ORDER BY ?r OFFSET 8");
  ASSERT_EQ(offset.size(), 2u);
  EXPECT_EQ(offset[0], rows[8]);
}

TEST(Sparql, PrefixAbbreviationsAndStar) {
  auto store = circles();
  auto rows =
      run(store,
          "PREFIX e: <http://ex.org/>\n# comment\nSELECT * WHERE { ?c a e:Pillar, e:Circle ;"
          " e:label ?l . } ORDER BY ?c");
  // Pillars c0, c3, c6, c9; labelled (even): c0, c6.
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"http://ex.org/c0", "l0"}));
  EXPECT_EQ(rows[1], (std::vector<std::string>{"http://ex.org/c6", "l2"}));
}

TEST(Sparql, DistinctAndCount) {
  auto store = circles();
  EXPECT_EQ(run(store, "SELECT ?l WHERE { ?c ex:label ?l }").size(), 5u);
  EXPECT_EQ(run(store, "SELECT DISTINCT ?l WHERE { ?c ex:label ?l }").size(), 2u);
  EXPECT_EQ(countOf(store, "SELECT (COUNT(*) AS ?n) WHERE { ?c a ex:Circle }"), 10u);
  EXPECT_EQ(countOf(store, "select (count(distinct ?l) as ?n) where { ?c ex:label ?l }"), 2u);
  EXPECT_EQ(countOf(store,
                    "SELECT (COUNT(?c) AS ?n) WHERE { ?c a ex:Pillar . ?c ex:radius ?r "
                    "FILTER(?r > 1) }"),
            3u);
  auto r = runSelect(store, parseSparqlSelect("SELECT (COUNT(*) AS ?total) WHERE { ?c ?p ?o }",
                                              store.prefixes(), store.dictionary()));
  EXPECT_EQ(r.columns, std::vector<std::string>{"total"});
  EXPECT_EQ(*r.count, store.size());
}

// Random filters and limits against a brute-force scan of the radius triples.
TEST(Sparql, MatchesBruteForceOnRandomFilters) {
  auto store = circles();
  std::mt19937 rng(7);
  const char* ops[] = {"=", "!=", "<", ">", "<=", ">="};
  for (int trial = 0; trial < 200; ++trial) {
    int op = static_cast<int>(rng() % 6);
    double bound = static_cast<double>(rng() % 12) / 2.0;
    std::size_t limit = rng() % 12;
    std::string text = "SELECT ?c WHERE { ?c ex:radius ?r FILTER(?r " + std::string(ops[op]) + " " +
                       std::to_string(bound) + ") } ORDER BY ?c LIMIT " + std::to_string(limit);
    std::vector<std::string> expected;
    for (int i = 0; i < 10; ++i) {
      double r = i / 2.0;
      bool ok = op == 0   ? r == bound
                : op == 1 ? r != bound
                : op == 2 ? r < bound
                : op == 3 ? r > bound
                : op == 4 ? r <= bound
                          : r >= bound;
      if (ok) expected.push_back("http://ex.org/c" + std::to_string(i));
    }
    std::sort(expected.begin(), expected.end());
    if (expected.size() > limit) expected.resize(limit);
    std::vector<std::string> got;
    for (auto& row : run(store, text)) got.push_back(row[0]);
    EXPECT_EQ(got, expected) << text;
  }
}

TEST(Sparql, UnknownConstantsMatchNothing) {
  auto store = circles();
  EXPECT_TRUE(run(store, "SELECT ?c WHERE { ?c a ex:Nothing }").empty());
  EXPECT_EQ(countOf(store, "SELECT (COUNT(*) AS ?n) WHERE { ?c a <http://nowhere/> }"), 0u);
}

TEST(Sparql, ErrorsNameTheProblemAndItsPosition) {
  auto store = circles();
  EXPECT_EQ(errorOf(store, "SELECT ?x WHERE { ?x a zz:Pillar }"), "q:1:24: unknown prefix 'zz:'");
  EXPECT_EQ(errorOf(store, "SELECT ?y WHERE { ?x a ex:Pillar }"),
            "q:1:8: ?y does not occur in a triple pattern");
  EXPECT_EQ(errorOf(store, "SELECT ?x WHERE { ?x a ex:Pillar OPTIONAL { ?x ex:r ?r } }"),
            "q:1:34: expected '.', ';', ',' or '}' after a triple pattern");
  EXPECT_EQ(errorOf(store, "SELECT ?x WHERE { ?x a ex:Pillar . OPTIONAL { ?x ex:r ?r } }"),
            "q:1:36: OPTIONAL is not supported in this SPARQL subset");
  EXPECT_EQ(errorOf(store, "SELECT ?x WHERE { ?x ex:r ?r FILTER(?r < 1 || ?r > 2) }"),
            "q:1:44: '||' in FILTER is not supported (write one query per alternative)");
  EXPECT_EQ(errorOf(store, "SELECT ?x WHERE { ?x ex:r ?r FILTER regex(?r, 'a') }"),
            "q:1:37: the function 'regex' is not supported in FILTER (only comparisons)");
  EXPECT_EQ(errorOf(store, "ASK { ?x ?p ?o }"),
            "q:1:1: ASK queries are not supported (only SELECT)");
  EXPECT_EQ(errorOf(store, "SELECT ?x WHERE { ?x ?p ?o } LIMIT x"),
            "q:1:36: expected a non-negative integer after LIMIT");
  EXPECT_EQ(errorOf(store, "SELECT ?x WHERE { ?x ?p ?o "),
            "q:1:28: expected '}' to close the WHERE clause");
  EXPECT_EQ(errorOf(store, "SELECT ?x WHERE { ?x ?p ?o } GROUP BY ?x"),
            "q:1:30: GROUP BY is not supported");
  EXPECT_EQ(errorOf(store, "SELECT ?x\nWHERE {\n  ?x \"lit\" ?o }"),
            "q:3:6: the predicate of a triple pattern must be an IRI or a variable");
  EXPECT_EQ(errorOf(store, "SELECT ?x (COUNT(*) AS ?n) WHERE { ?x ?p ?o }"),
            "q:1:11: COUNT cannot be combined with other variables (GROUP BY is not supported)");
}

TEST(Sparql, RecognisesSparqlText) {
  EXPECT_TRUE(looksLikeSparql("  select ?x where { ?x ?p ?o }"));
  EXPECT_TRUE(looksLikeSparql("# c\nPREFIX ex: <http://ex.org/> SELECT ..."));
  EXPECT_FALSE(looksLikeSparql("(?x rdf:type ex:Pillar)"));
  EXPECT_FALSE(looksLikeSparql("prefix:name"));
}
