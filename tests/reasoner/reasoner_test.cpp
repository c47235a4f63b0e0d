#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "ontoplan/kb/pattern_parser.hpp"
#include "ontoplan/kb/query.hpp"
#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/reasoner/reasoner.hpp"
#include "ontoplan/rules/parser.hpp"
#include "store_helpers.hpp"

using namespace ontoplan;
using kb::Term;
using test_support::copyAsserted;
using test_support::derivedText;

namespace {

const std::string kRdfs = std::string(ONTOPLAN_SOURCE) + "/rules/std/rdfs.rules";
const std::string kType = "http://www.w3.org/1999/02/22-rdf-syntax-ns#type";
const std::string kSub = "http://www.w3.org/2000/01/rdf-schema#subClassOf";
const std::string kSubP = "http://www.w3.org/2000/01/rdf-schema#subPropertyOf";

Term ex(const std::string& local) {
  return Term::iri("http://ex.org/" + local);
}

rules::RuleSet rulesOf(const std::string& text) {
  return rules::parseRuleText(text, "test.rules");
}

const char* kPrefix = "@prefix ex: <http://ex.org/>.\n";

}  // namespace

TEST(Reasoner, RdfsClosureOfASmallHierarchy) {
  kb::Store store;
  auto tx = store.begin();
  tx.add(ex("Pillar"), Term::iri(kSub), ex("Structure"));
  tx.add(ex("Structure"), Term::iri(kSub), ex("Thing"));
  tx.add(ex("p1"), Term::iri(kType), ex("Pillar"));
  tx.add(ex("observes"), Term::iri("http://www.w3.org/2000/01/rdf-schema#domain"), ex("Vehicle"));
  tx.add(ex("auv0"), ex("observes"), ex("p1"));
  tx.commit();
  reasoner::Reasoner r(store, rules::parseRuleFile(kRdfs));
  auto st = r.materialize();
  std::set<std::string> want = {
      "<http://ex.org/Pillar> <" + kSub + "> <http://ex.org/Thing>",
      "<http://ex.org/p1> <" + kType + "> <http://ex.org/Structure>",
      "<http://ex.org/p1> <" + kType + "> <http://ex.org/Thing>",
      "<http://ex.org/auv0> <" + kType + "> <http://ex.org/Vehicle>",
  };
  EXPECT_EQ(derivedText(store), want);
  EXPECT_EQ(st.derivedAdded, 4u);
  // Materialising again changes nothing.
  EXPECT_EQ(r.materialize().derivedAdded, 0u);
}

TEST(Reasoner, ArithmeticComparisonAndStringBuiltins) {
  kb::Store store;
  auto tx = store.begin();
  tx.add(ex("c1"), ex("radius"), Term::decimal(0.5));
  tx.add(ex("c1"), ex("count"), Term::integer(7));
  tx.add(ex("c1"), ex("name"), Term::literal("pillar-12"));
  tx.commit();
  reasoner::Reasoner r(store, rulesOf(std::string(kPrefix) + R"(
[(?c ex:radius ?r) product(?r, 2, ?d) -> (?c ex:diameter ?d)]
[(?c ex:count ?n) sum(?n, 1, ?m) difference(?m, 10, ?k) absolute(?k, ?a) -> (?c ex:gap ?a)]
[(?c ex:count ?n) quotient(?n, 2, ?q) -> (?c ex:half ?q)]
[(?c ex:radius ?r) lessThan(?r, 1) ge(?r, 0.5) -> (?c ex:size ex:small)]
[(?c ex:radius ?r) greaterThan(?r, 1) -> (?c ex:size ex:large)]
[(?c ex:name ?s) regex(?s, 'pillar-([0-9]+)', ?id) strConcat('P', ?id, ?label) -> (?c ex:label ?label)]
[(?c ex:radius ?r) sqrt(4, ?two) max(?r, ?two, ?m) -> (?c ex:maxed ?m)]
[(?c ex:radius ?r) pi(?p) -> (?c ex:pi ?p)]
)"));
  r.materialize();
  auto value = [&](const char* p) {
    auto c = store.match({store.lookup(ex("c1")), store.lookup(ex(p)), kb::kAny});
    kb::Triple t;
    std::vector<Term> out;
    while (c.next(t)) out.push_back(store.dictionary().term(t.o));
    return out;
  };
  ASSERT_EQ(value("diameter").size(), 1u);
  EXPECT_DOUBLE_EQ(value("diameter")[0].number()->asDouble(), 1.0);
  EXPECT_EQ(value("gap")[0].number()->integer, 2);
  EXPECT_DOUBLE_EQ(value("half")[0].number()->asDouble(), 3.5);
  EXPECT_EQ(value("size"), std::vector<Term>{ex("small")});
  EXPECT_EQ(value("label"), std::vector<Term>{Term::literal("P12")});
  EXPECT_DOUBLE_EQ(value("maxed")[0].number()->asDouble(), 2.0);
  EXPECT_NEAR(value("pi")[0].number()->asDouble(), 3.14159265, 1e-8);
}

TEST(Reasoner, MakeSkolemIsDeterministicAndNoValueIsStratified) {
  auto run = [] {
    kb::Store store;
    auto tx = store.begin();
    tx.add(ex("circle1"), Term::iri(kType), ex("Circle"));
    tx.add(ex("circle2"), Term::iri(kType), ex("Circle"));
    tx.add(ex("circle2"), ex("seenFromSides"), Term::integer(4));
    tx.commit();
    reasoner::Reasoner r(store, rulesOf(std::string(kPrefix) + R"(
[ip: (?c rdf:type ex:Circle) makeSkolem(?ip, ?c, 'north') -> (?ip rdf:type ex:InspectionPoint) (?ip ex:on ?c)]
[pillar: (?c ex:seenFromSides ?n) ge(?n, 3) -> (?c rdf:type ex:Pillar)]
[goal: (?ip ex:on ?c) noValue(?c rdf:type ex:Pillar) -> (?ip ex:goal ex:observe)]
)"));
    r.materialize();
    return derivedText(store);
  };
  auto a = run(), b = run();
  EXPECT_EQ(a, b);
  // Two inspection points (one per circle), but only circle1's is a goal.
  std::size_t ips = 0, goals = 0;
  for (const auto& line : a) {
    ips += line.find("InspectionPoint") != std::string::npos;
    goals += line.find("goal") != std::string::npos;
  }
  EXPECT_EQ(ips, 2u);
  EXPECT_EQ(goals, 1u);
}

TEST(Reasoner, DerivationLimitStopsASkolemChainAndLeavesTheStore) {
  kb::Store store;
  auto tx = store.begin();
  tx.add(ex("a"), ex("next"), ex("b"));
  tx.commit();
  reasoner::Reasoner r(
      store,
      rulesOf(std::string(kPrefix) + "[(?x ex:next ?y) makeSkolem(?z, ?y) -> (?y ex:next ?z)]"),
      reasoner::BuiltinRegistry::standard(), {.maxDerived = 1000});
  EXPECT_THROW(r.materialize(), reasoner::DerivationLimitExceeded);
  EXPECT_EQ(store.size(), 1u);
  EXPECT_EQ(store.revision(), 1u);
}

TEST(Reasoner, WhyExplainsDownToAssertedFacts) {
  kb::Store store;
  auto tx = store.begin();
  tx.add(ex("A"), Term::iri(kSub), ex("B"));
  tx.add(ex("B"), Term::iri(kSub), ex("C"));
  tx.add(ex("x"), Term::iri(kType), ex("A"));
  tx.commit();
  reasoner::Reasoner r(store, rules::parseRuleFile(kRdfs));
  r.materialize();
  kb::Triple t{store.lookup(ex("x")), store.lookup(Term::iri(kType)), store.lookup(ex("C"))};
  ASSERT_TRUE(store.isDerived(t));
  auto why = r.why(t);
  ASSERT_FALSE(why.empty());
  EXPECT_EQ(why[0].premises.size(), 2u);
  // Every premise in the explanation is asserted or explained further on.
  std::set<kb::Triple> explained;
  for (std::size_t i = 0; i < why.size(); ++i)
    for (const auto& p : why[i].premises)
      if (!store.isAsserted(p)) explained.insert(p);
  EXPECT_LE(explained.size(), why.size() - 1);
  EXPECT_TRUE(r.why({store.lookup(ex("x")), store.lookup(Term::iri(kType)), store.lookup(ex("A"))})
                  .empty());  // asserted
}

// With symmetric and transitive rules on a random graph, support is full of cycles; every
// explanation must still be a derivation tree that ends in asserted facts.
TEST(Reasoner, WhyNeverOffersCircularSupport) {
  std::mt19937 rng(11);
  kb::Store store;
  auto tx = store.begin();
  for (int i = 0; i < 30; ++i)
    tx.add(ex("n" + std::to_string(rng() % 12)), ex("p"), ex("n" + std::to_string(rng() % 12)));
  tx.commit();
  reasoner::Reasoner r(
      store, rulesOf(std::string(kPrefix) + "[sym: (?a ex:p ?b) -> (?b ex:p ?a)]\n"
                                            "[tra: (?a ex:p ?b) (?b ex:p ?c) -> (?a ex:p ?c)]\n"));
  r.materialize();
  ASSERT_GT(store.graph(kb::Graph::Derived).size(), 20u);
  for (const auto& t : store.triples(kb::Graph::Derived)) {
    auto why = r.why(t);
    ASSERT_FALSE(why.empty());
    EXPECT_EQ(why[0].conclusion, t);
    std::map<kb::Triple, const reasoner::Justification*> byConclusion;
    for (const auto& j : why) EXPECT_TRUE(byConclusion.emplace(j.conclusion, &j).second);
    // Walk the tree: every premise is asserted or explained, and no fact supports itself.
    std::set<kb::Triple> onPath;
    std::function<void(const kb::Triple&)> walk = [&](const kb::Triple& f) {
      if (store.isAsserted(f)) return;
      ASSERT_TRUE(byConclusion.count(f)) << "unexplained derived premise";
      ASSERT_TRUE(onPath.insert(f).second) << "circular support";
      for (const auto& p : byConclusion[f]->premises) walk(p);
      onPath.erase(f);
    };
    walk(t);
  }
}

// Semi-naive materialisation equals a naive fixpoint computed with the kb query engine.
TEST(Reasoner, SemiNaiveEqualsNaive) {
  std::mt19937 rng(4);
  kb::Store store;
  auto tx = store.begin();
  for (int i = 0; i < 120; ++i) {
    tx.add(ex("n" + std::to_string(rng() % 40)), ex("p"), ex("n" + std::to_string(rng() % 40)));
    tx.add(ex("n" + std::to_string(rng() % 40)), ex("q"), ex("n" + std::to_string(rng() % 40)));
  }
  tx.commit();
  const std::string text = std::string(kPrefix) +
                           "[t: (?a ex:p ?b) (?b ex:p ?c) -> (?a ex:p ?c)]\n"
                           "[j: (?a ex:q ?b) (?b ex:p ?c) -> (?c ex:r ?a)]\n"
                           "[s: (?a ex:r ?b) -> (?b ex:q ?a)]\n";
  reasoner::Reasoner r(store, rulesOf(text));
  r.materialize();
  // Naive: apply every rule to everything until nothing changes, in a separate store.
  kb::Store naive;
  copyAsserted(store, naive);
  auto rs = rulesOf(text);
  for (bool changed = true; changed;) {
    changed = false;
    auto add = naive.begin();
    for (const auto& rule : rs.rules) {
      std::string body;
      for (const auto& c : rule.body)
        body += "(" + c.s.text() + " " + c.p.text() + " " + c.o.text() + ") ";
      kb::Query q = kb::parsePattern(body, naive.prefixes(), naive.dictionary());
      for (const auto& row : kb::solve(naive, q)) {
        auto term = [&](const rules::RuleTerm& t) {
          if (!t.isVariable) return t.constant;
          for (std::size_t v = 0; v < q.variables().size(); ++v)
            if (q.variables()[v] == t.var) return naive.dictionary().term(row[v]);
          return Term();
        };
        const auto& h = rule.head[0];
        Term s = term(h.s), p = term(h.p), o = term(h.o);
        if (naive.lookup(s) == kb::kNoTerm || naive.lookup(o) == kb::kNoTerm ||
            !naive.contains({naive.lookup(s), naive.lookup(p), naive.lookup(o)})) {
          add.add({naive.intern(s), naive.intern(p), naive.intern(o)}, kb::Graph::Derived);
          changed = true;
        }
      }
    }
    add.commit();
  }
  EXPECT_EQ(derivedText(store), derivedText(naive));
  EXPECT_GT(derivedText(store).size(), 100u);
}

// After any sequence of adds and removes, the incrementally maintained derived graph equals a
// recomputation from scratch.
class IncrementalVsRecompute : public ::testing::TestWithParam<std::string> {};

TEST_P(IncrementalVsRecompute, RandomUpdateSequences) {
  std::mt19937 rng(17);
  const std::string text = std::string(kPrefix) + GetParam();
  kb::Store store;
  reasoner::Reasoner r(store, rulesOf(text));
  r.attach();
  auto randomTriple = [&] {
    int kind = static_cast<int>(rng() % 4);
    auto n = [&](int k) { return ex((kind == 0 ? "C" : "n") + std::to_string(rng() % k)); };
    switch (kind) {
      case 0:
        return std::array<Term, 3>{n(8), Term::iri(kSub), n(8)};
      case 1:
        return std::array<Term, 3>{ex("n" + std::to_string(rng() % 12)), Term::iri(kType),
                                   ex("C" + std::to_string(rng() % 8))};
      case 2:
        return std::array<Term, 3>{n(12), ex("p"), n(12)};
      default:
        return std::array<Term, 3>{n(12), ex(rng() % 2 ? "q" : "p2"), n(12)};
    }
  };
  std::vector<std::array<Term, 3>> asserted;
  for (int step = 0; step < 60; ++step) {
    auto tx = store.begin();
    int adds = 1 + static_cast<int>(rng() % 6);
    for (int i = 0; i < adds; ++i) {
      auto t = randomTriple();
      tx.add(t[0], t[1], t[2]);
      asserted.push_back(t);
    }
    int removes = static_cast<int>(rng() % 5);
    for (int i = 0; i < removes && !asserted.empty(); ++i) {
      std::size_t k = rng() % asserted.size();
      tx.remove(asserted[k][0], asserted[k][1], asserted[k][2]);
      asserted.erase(asserted.begin() + static_cast<long>(k));
    }
    tx.commit();
    // Recompute in a fresh store with the same asserted triples.
    kb::Store fresh;
    copyAsserted(store, fresh);
    reasoner::Reasoner full(fresh, rulesOf(text));
    full.materialize();
    ASSERT_EQ(derivedText(store), derivedText(fresh)) << "step " << step;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Rules, IncrementalVsRecompute,
    ::testing::Values(
        // RDFS-like, recursive (transitivity: the case where counting alone is wrong).
        "[sco: (?a rdfs:subClassOf ?b) (?b rdfs:subClassOf ?c) -> (?a rdfs:subClassOf ?c)]\n"
        "[typ: (?x rdf:type ?a) (?a rdfs:subClassOf ?b) -> (?x rdf:type ?b)]\n"
        "[tr: (?a ex:p ?b) (?b ex:p ?c) -> (?a ex:p ?c)]\n"
        "[sym: (?a ex:q ?b) -> (?b ex:q ?a)]\n",
        // With negation over a recursive predicate.
        "[tr: (?a ex:p ?b) (?b ex:p ?c) -> (?a ex:p ?c)]\n"
        "[neg: (?a ex:p2 ?b) noValue(?a ex:p ?b) -> (?a ex:only2 ?b)]\n",
        // Four strata: recursion above a negation, negation of a derived recursive
        // predicate, a two-argument noValue, a noValue with a variable of its own, and
        // negated types.
        "[tr: (?a ex:p ?b) (?b ex:p ?c) -> (?a ex:p ?c)]\n"
        "[neg: (?a ex:q ?b) noValue(?a ex:p ?b) -> (?a ex:r ?b)]\n"
        "[rtr: (?a ex:r ?b) (?b ex:r ?c) -> (?a ex:r ?c)]\n"
        "[neg2: (?a ex:p2 ?b) noValue(?b ex:r ?a) -> (?a ex:s ?b)]\n"
        "[two: (?a ex:p2 ?b) noValue(?a ex:r) -> (?a ex:t ?b)]\n"
        "[own: (?a ex:q ?b) noValue(?b ex:p ?z) -> (?b rdf:type ex:Sink)]\n"
        "[typ: (?x rdf:type ex:Sink) noValue(?x rdf:type ex:C1) -> (?x ex:sinkNotC1 ?x)]\n"
        "[sco: (?x rdf:type ?a) (?a rdfs:subClassOf ?b) -> (?x ex:typed ?b)]\n"));

// The kb's query filters and the reasoner's comparison builtins agree on every pair of terms.
TEST(Reasoner, ComparisonsAgreeWithQueryFilters) {
  std::vector<Term> terms = {
      Term::integer(2),   Term::decimal(2.0), Term::real(1.5), Term::literal("a"),
      Term::literal("b"), Term::literal("2"), ex("a"),         ex("b"),
      Term::blank("x")};
  kb::Store store;
  auto tx = store.begin();
  for (std::size_t i = 0; i < terms.size(); ++i)
    tx.add(ex("t" + std::to_string(i)), ex("v"), terms[i]);
  tx.commit();
  const char* ops[] = {"equal", "notEqual", "lessThan", "greaterThan", "le", "ge"};
  for (const char* op : ops) {
    reasoner::Reasoner r(store, rulesOf(std::string(kPrefix) + "[(?a ex:v ?x) (?b ex:v ?y) " + op +
                                        "(?x, ?y) -> (?a ex:" + op + " ?b)]"));
    r.materialize();
    auto q = kb::parsePattern(
        std::string("(?a ex:v ?x) (?b ex:v ?y) ") + op + "(?x, ?y)",
        [] {
          auto p = kb::PrefixMap::withStandardPrefixes();
          p.set("ex", "http://ex.org/");
          return p;
        }(),
        store.dictionary());
    std::size_t filtered = kb::solve(store, q).size();
    std::size_t derived = 0;
    kb::Triple t;
    auto c = store.match({kb::kAny, store.lookup(ex(op)), kb::kAny});
    while (c.next(t)) ++derived;
    EXPECT_EQ(derived, filtered) << op;
    EXPECT_GT(filtered, 0u) << op;
  }
}
