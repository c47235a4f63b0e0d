#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/kb/pattern_parser.hpp"
#include "ontoplan/kb/query.hpp"

using namespace ontoplan::kb;
using namespace ontoplan::base;

namespace {

Term site(const std::string& local) {
  return Term::iri("http://ex.org/" + local);
}

Store siteStore() {
  Store store;
  auto tx = store.begin();
  tx.declarePrefix("ex", "http://ex.org/");
  auto type = Term::iri("http://www.w3.org/1999/02/22-rdf-syntax-ns#type");
  tx.add(site("c1"), type, site("Circle"));
  tx.add(site("c1"), site("radius"), Term::decimal(0.5));
  tx.add(site("c2"), type, site("Circle"));
  tx.add(site("c2"), site("radius"), Term::integer(2));
  tx.add(site("c3"), type, site("Circle"));
  tx.add(site("c3"), site("radius"), Term::real(3.5));
  tx.add(site("p1"), type, site("Pillar"));
  tx.add(site("p1"), site("radius"),
         Term::literal("2.0", "http://www.w3.org/2001/XMLSchema#decimal"));
  tx.add(site("c1"), site("label"), Term::literal("north"));
  tx.add(site("c2"), site("label"), Term::literal("south"));
  tx.commit();
  return store;
}

std::set<std::vector<std::string>> rowsOf(const Store& store, const std::string& text) {
  Query q = parsePattern(text, store.prefixes(), store.dictionary());
  std::set<std::vector<std::string>> out;
  evaluate(store, q, [&](std::span<const TermId> row) {
    std::vector<std::string> r;
    for (auto id : row) r.push_back(store.dictionary().value(id));
    out.insert(r);
    return true;
  });
  return out;
}

}  // namespace

TEST(Query, JoinWithNumericFilter) {
  auto store = siteStore();
  auto rows = rowsOf(store, "(?c a ex:Circle) (?c ex:radius ?r) lessThan(?r, 2)");
  EXPECT_EQ(rows, (std::set<std::vector<std::string>>{{"http://ex.org/c1", "0.5"}}));
  rows = rowsOf(store, "(?c a ex:Circle), (?c ex:radius ?r), ge(?r, 2)");
  EXPECT_EQ(rows.size(), 2u);
}

TEST(Query, NumbersCompareByValueAcrossDatatypes) {
  auto store = siteStore();
  // "2"^^xsd:integer (c2) equals "2.0"^^xsd:decimal (p1) by value.
  auto rows = rowsOf(store, "(?x ex:radius ?r) equal(?r, 2.0)");
  EXPECT_EQ(rows.size(), 2u);
  rows = rowsOf(store, "(?x ex:radius ?r) (?y ex:radius ?s) equal(?r, ?s) notEqual(?x, ?y)");
  EXPECT_EQ(rows.size(), 2u);  // (c2, p1) and (p1, c2)
}

TEST(Query, StringComparisons) {
  auto store = siteStore();
  EXPECT_EQ(rowsOf(store, "(?x ex:label ?l) lessThan(?l, 'p')").size(), 1u);
  EXPECT_EQ(rowsOf(store, "(?x ex:label ?l) equal(?l, \"south\")").size(), 1u);
  EXPECT_EQ(rowsOf(store, "(?x ex:label 'north')").size(), 1u);
  // IRIs are not ordered: neither less nor greater, but equal or not.
  EXPECT_TRUE(rowsOf(store, "(?x ex:label ?l) lessThan(?x, ex:zzz)").empty());
  EXPECT_TRUE(rowsOf(store, "(?x ex:label ?l) ge(?x, ex:a)").empty());
  EXPECT_EQ(rowsOf(store, "(?x ex:label ?l) notEqual(?x, ex:c1)").size(), 1u);
}

TEST(Query, UnknownConstantGivesNoRows) {
  auto store = siteStore();
  EXPECT_TRUE(rowsOf(store, "(?x a ex:Nothing)").empty());
}

TEST(Query, RepeatedVariableInOneAtom) {
  Store store;
  auto tx = store.begin();
  tx.add(site("a"), site("p"), site("a"));
  tx.add(site("a"), site("p"), site("b"));
  tx.commit();
  EXPECT_EQ(rowsOf(store, "(?x <http://ex.org/p> ?x)").size(), 1u);
}

TEST(Query, ParseErrorsHavePositions) {
  auto store = siteStore();
  try {
    parsePattern("(?x a ex:Circle) (?x zz:radius ?r) lessThen(?r, 2) lessThan(?r)",
                 store.prefixes(), store.dictionary(), "q");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 3u) << e.what();
    EXPECT_EQ(e.diagnostics()[0].format(), "q:1:22: unknown prefix 'zz:'");
    EXPECT_EQ(e.diagnostics()[1].column, 36u);
    EXPECT_NE(e.diagnostics()[1].message.find("unknown builtin 'lessThen'"), std::string::npos);
    EXPECT_EQ(e.diagnostics()[2].format(), "q:1:52: lessThan takes 2 arguments, got 1");
  }
  EXPECT_THROW(parsePattern("(?x a", store.prefixes(), store.dictionary()), InputError);
  EXPECT_THROW(parsePattern("(?x \"lit\" ?y)", store.prefixes(), store.dictionary()), InputError);
  EXPECT_THROW(parsePattern("(? a ?y)", store.prefixes(), store.dictionary()), InputError);
  EXPECT_THROW(parsePattern("(?x a 1.2.3)", store.prefixes(), store.dictionary()), InputError);
}

// Random basic graph patterns against a naive evaluator that tries atoms in written order.
TEST(Query, RandomPatternsMatchNaiveEvaluation) {
  std::mt19937 rng(11);
  Store store;
  std::vector<TermId> ids;
  for (int i = 0; i < 12; ++i) ids.push_back(store.intern(site("n" + std::to_string(i))));
  std::vector<TermId> preds = {store.intern(site("p")), store.intern(site("q")),
                               store.intern(site("r"))};
  auto tx = store.begin();
  for (int i = 0; i < 150; ++i)
    tx.add(ids[rng() % ids.size()], preds[rng() % 3], ids[rng() % ids.size()]);
  tx.commit();
  auto all = store.triples();

  for (int trial = 0; trial < 200; ++trial) {
    Query q;
    int natoms = 1 + static_cast<int>(rng() % 3);
    for (int a = 0; a < natoms; ++a) {
      auto pick = [&](bool predicate) {
        if (rng() % 3 == 0) {
          TermId id = predicate ? preds[rng() % 3] : ids[rng() % ids.size()];
          return QueryTerm::constant(id, store.dictionary().term(id));
        }
        return QueryTerm::variable(q.variable("v" + std::to_string(rng() % 3)));
      };
      q.addAtom({pick(false), pick(true), pick(false)});
    }
    std::set<std::vector<TermId>> fast, naive;
    evaluate(store, q, [&](std::span<const TermId> row) {
      fast.insert(std::vector<TermId>(row.begin(), row.end()));
      return true;
    });
    std::vector<TermId> row(q.variables().size(), kAny);
    std::function<void(std::size_t)> rec = [&](std::size_t k) {
      if (k == q.atoms().size()) {
        naive.insert(row);
        return;
      }
      const auto& atom = q.atoms()[k];
      for (const auto& t : all) {
        auto saved = row;
        bool ok = true;
        auto unify = [&](const QueryTerm& qt, TermId v) {
          if (!qt.isVariable) return qt.id == v;
          if (row[qt.var] == kAny) {
            row[qt.var] = v;
            return true;
          }
          return row[qt.var] == v;
        };
        ok = unify(atom.s, t.s) && unify(atom.p, t.p) && unify(atom.o, t.o);
        if (ok) rec(k + 1);
        row = saved;
      }
    };
    rec(0);
    ASSERT_EQ(fast, naive) << "trial " << trial;
  }
}

TEST(Query, StopsWhenCallbackReturnsFalse) {
  auto store = siteStore();
  Query q = parsePattern("(?x ?p ?o)", store.prefixes(), store.dictionary());
  int seen = 0;
  evaluate(store, q, [&](std::span<const TermId>) { return ++seen < 3; });
  EXPECT_EQ(seen, 3);
}

TEST(Query, JoinOrderStartsWithTheSelectiveAtom) {
  auto store = siteStore();
  Query q =
      parsePattern("(?c ex:radius ?r) (?c ex:label 'north')", store.prefixes(), store.dictionary());
  auto plan = planJoin(store, q);
  EXPECT_EQ(plan.order.front(), 1u);
}

TEST(Pattern, GroundTriplesInBothForms) {
  PrefixMap prefixes;
  prefixes.set("ex", "http://ex.org/");
  auto ts = parseTriples("(ex:a ex:p ex:b) ex:c ex:q 2.5 . ex:d a ex:E", prefixes);
  ASSERT_EQ(ts.size(), 3u);
  EXPECT_EQ(ts[0][2], site("b"));
  EXPECT_EQ(ts[1][2], Term::literal("2.5", "http://www.w3.org/2001/XMLSchema#decimal"));
  EXPECT_EQ(ts[2][1], Term::iri("http://www.w3.org/1999/02/22-rdf-syntax-ns#type"));
  try {
    parseTriples("(?x ex:p ex:b) (ex:a \"p\" ex:b) (zz:a ex:p ex:b)", prefixes, "t");
    FAIL() << "expected errors";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 3u);
    EXPECT_EQ(e.diagnostics()[0].format(),
              "t:1:2: a triple to add, remove or explain cannot contain variables");
    EXPECT_EQ(e.diagnostics()[1].format(), "t:1:22: the predicate must be an IRI");
    EXPECT_EQ(e.diagnostics()[2].format(), "t:1:33: unknown prefix 'zz:'");
  }
}
