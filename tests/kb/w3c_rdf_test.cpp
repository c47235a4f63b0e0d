// The W3C RDF 1.1 Turtle and N-Triples test suites (../shared/benchmarks/w3c-rdf, skipped
// without it), through the loader as `ontoplan load` uses it: every eval test's graph equals
// the expected one up to blank node labels (language tags without case), every positive
// syntax test loads, every negative test is refused with nothing loaded; and every input that
// loads comes back as the same graph from the Turtle export.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/kb/vocabulary.hpp"
#include "shared_benchmarks.hpp"

using namespace ontoplan::kb;
using namespace ontoplan::base;
namespace fs = std::filesystem;

namespace {

const fs::path kSuites = ontoplan::test_support::sharedBenchmarks() / "w3c-rdf";

/// A graph as N-Triples-like text terms, blank nodes as "_:label", language tags lower-cased.
using TextTriple = std::array<std::string, 3>;

std::string textOf(const Store& s, TermId id) {
  Term t = s.dictionary().term(id);
  if (t.kind == TermKind::Literal && !t.lang.empty()) {
    for (auto& c : t.lang) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return t.toNTriples();
}

std::vector<TextTriple> graphOf(const Store& s) {
  std::vector<TextTriple> out;
  auto c = s.match({});
  Triple t;
  while (c.next(t)) out.push_back({textOf(s, t.s), textOf(s, t.p), textOf(s, t.o)});
  std::sort(out.begin(), out.end());
  return out;
}

bool isBlank(const std::string& t) {
  return t.starts_with("_:");
}

/// Whether two graphs are the same up to a renaming of blank nodes: colour refinement of the
/// blank nodes by their neighbourhoods, then a search for a bijection within colours.
bool isomorphic(const std::vector<TextTriple>& a, const std::vector<TextTriple>& b) {
  if (a.size() != b.size()) return false;
  auto blanks = [](const std::vector<TextTriple>& g) {
    std::set<std::string> out;
    for (const auto& t : g)
      for (const auto& x : t)
        if (isBlank(x)) out.insert(x);
    return std::vector<std::string>(out.begin(), out.end());
  };
  const auto ba = blanks(a), bb = blanks(b);
  if (ba.size() != bb.size()) return false;
  if (ba.empty()) return a == b;
  auto colours = [](const std::vector<TextTriple>& g, const std::vector<std::string>& nodes) {
    std::map<std::string, std::size_t> c;
    for (const auto& n : nodes) c[n] = 0;
    for (int round = 0; round < 4; ++round) {
      std::map<std::string, std::multiset<std::string>> sig;
      for (const auto& t : g)
        for (int i = 0; i < 3; ++i) {
          if (!isBlank(t[i])) continue;
          std::string s = std::to_string(i);
          for (int j = 0; j < 3; ++j)
            s += "|" + (isBlank(t[j]) ? "#" + std::to_string(c[t[j]]) : t[j]);
          sig[t[i]].insert(s);
        }
      std::map<std::string, std::size_t> next;
      std::map<std::string, std::size_t> ids;
      for (const auto& n : nodes) {
        std::string key = std::to_string(c[n]);
        for (const auto& s : sig[n]) key += "/" + s;
        next[n] = ids.emplace(key, ids.size()).first->second;
      }
      c = std::move(next);
    }
    return c;
  };
  // Colours are ids of signatures: compare the two graphs' signatures by computing them on
  // the union, so that equal signatures get equal ids.
  std::vector<TextTriple> both = a;
  for (auto t : b) {
    for (auto& x : t)
      if (isBlank(x)) x = "_:B" + x.substr(2);
    both.push_back(t);
  }
  std::vector<std::string> nodes = ba;
  for (const auto& n : bb) nodes.push_back("_:B" + n.substr(2));
  auto col = colours(both, nodes);
  std::set<TextTriple> target(b.begin(), b.end());
  std::map<std::string, std::string> map;
  std::set<std::string> used;
  std::function<bool(std::size_t)> search = [&](std::size_t k) -> bool {
    if (k == ba.size()) {
      for (const auto& t : a) {
        TextTriple m = t;
        for (auto& x : m)
          if (isBlank(x)) x = map[x];
        if (!target.count(m)) return false;
      }
      return true;
    }
    for (const auto& cand : bb) {
      if (used.count(cand) || col[ba[k]] != col["_:B" + cand.substr(2)]) continue;
      map[ba[k]] = cand;
      used.insert(cand);
      if (search(k + 1)) return true;
      used.erase(cand);
    }
    map.erase(ba[k]);
    return false;
  };
  return search(0);
}

struct Test {
  std::string name, type, action, result;
};

/// The tests of a manifest, read with the loader itself.
std::vector<Test> readManifest(const fs::path& dir, const std::string& base) {
  Store m;
  RdfLoader loader(m);
  loader.addFile((dir / "manifest.ttl").string(), RdfSyntax::Turtle, base + "manifest.ttl");
  loader.commit();
  auto iri = [&](const std::string& s) { return m.lookup(Term::iri(s)); };
  const std::string mf = "http://www.w3.org/2001/sw/DataAccess/tests/test-manifest#";
  const TermId type = iri(std::string(vocab::kRdfType)), action = iri(mf + "action"),
               result = iri(mf + "result"), name = iri(mf + "name");
  std::map<TermId, Test> tests;
  auto c = m.match({});
  Triple t;
  auto local = [&](TermId id) {
    std::string v = m.dictionary().term(id).value;
    return v.substr(v.rfind('/') + 1);
  };
  while (c.next(t)) {
    if (t.p == type && m.dictionary().term(t.o).value.starts_with("http://www.w3.org/ns/rdftest#"))
      tests[t.s].type = local(t.o).substr(local(t.o).find('#') + 1);
    if (t.p == action) tests[t.s].action = local(t.o);
    if (t.p == result) tests[t.s].result = local(t.o);
    if (t.p == name) tests[t.s].name = m.dictionary().term(t.o).value;
  }
  std::vector<Test> out;
  for (auto& [id, test] : tests)
    if (!test.action.empty()) out.push_back(test);
  return out;
}

struct Outcome {
  std::size_t passed = 0, total = 0;
  std::vector<std::string> failures;
};

Outcome runSuite(const std::string& folder, const std::string& base, RdfSyntax syntax) {
  Outcome o;
  const fs::path dir = kSuites / folder;
  for (const auto& test : readManifest(dir, base)) {
    ++o.total;
    Store got;
    std::string error;
    try {
      RdfLoader loader(got);
      loader.addFile((dir / test.action).string(), syntax, base + test.action);
      loader.commit();
    } catch (const InputError& e) {
      error = e.what();
    }
    std::string why;
    const bool negative = test.type.find("Negative") != std::string::npos;
    if (negative) {
      if (error.empty())
        why = "loaded, but must be refused";
      else if (got.size() != 0)
        why = "refused, but left triples in the store";
    } else if (!error.empty()) {
      why = "refused: " + error.substr(0, 200);
    } else if (test.type.find("Eval") != std::string::npos) {
      Store expected;
      try {
        RdfLoader loader(expected);
        loader.addFile((dir / test.result).string(), RdfSyntax::NTriples, base + test.result);
        loader.commit();
      } catch (const InputError& e) {
        why = std::string("expected result does not load: ") + e.what();
      }
      if (why.empty() && !isomorphic(graphOf(got), graphOf(expected))) why = "a different graph";
    }
    // Whatever loads comes back from the Turtle export as the same graph.
    if (why.empty() && error.empty()) {
      std::ostringstream ttl;
      writeTurtle(got, ttl);
      Store again;
      try {
        RdfLoader loader(again);
        loader.addText(ttl.str(), RdfSyntax::Turtle, "export.ttl");
        loader.commit();
        if (!isomorphic(graphOf(got), graphOf(again)))
          why = "the Turtle export reloads as a different graph";
      } catch (const InputError& e) {
        why = std::string("the Turtle export does not reload: ") + e.what();
      }
    }
    if (why.empty())
      ++o.passed;
    else
      o.failures.push_back(test.action + " (" + test.type + "): " + why);
  }
  return o;
}

void report(const char* suite, const Outcome& o) {
  std::printf("%s: %zu of %zu tests pass\n", suite, o.passed, o.total);
  for (const auto& f : o.failures) std::printf("  %s\n", f.c_str());
}

}  // namespace

TEST(W3cRdf, TurtleSuite) {
  if (!fs::exists(kSuites / "rdf-turtle" / "manifest.ttl")) GTEST_SKIP() << "no " << kSuites;
  auto o = runSuite("rdf-turtle", "https://w3c.github.io/rdf-tests/rdf/rdf11/rdf-turtle/",
                    RdfSyntax::Turtle);
  report("Turtle", o);
  EXPECT_EQ(o.passed, o.total);
  EXPECT_EQ(o.total, 313u);
}

TEST(W3cRdf, NTriplesSuite) {
  if (!fs::exists(kSuites / "rdf-n-triples" / "manifest.ttl")) GTEST_SKIP() << "no " << kSuites;
  auto o = runSuite("rdf-n-triples", "https://w3c.github.io/rdf-tests/rdf/rdf11/rdf-n-triples/",
                    RdfSyntax::NTriples);
  report("N-Triples", o);
  EXPECT_EQ(o.passed, o.total);
  EXPECT_EQ(o.total, 70u);
}
