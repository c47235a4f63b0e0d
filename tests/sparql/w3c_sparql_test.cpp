// The W3C SPARQL 1.0 and 1.1 test suites (../shared/benchmarks/w3c-sparql, absent on a user's
// machine: the test then skips): every query evaluation and syntax test of each folder's
// manifest, on one default graph. Prints the counts and writes every failure with its reason
// to w3c_sparql_failures.txt in the temporary folder.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/kb/vocabulary.hpp"
#include "ontoplan/sparql/evaluate.hpp"
#include "ontoplan/sparql/parser.hpp"
#include "ontoplan/sparql/results.hpp"
#include "ontoplan/sparql/update.hpp"
#include "result_readers.hpp"
#include "shared_benchmarks.hpp"

using namespace ontoplan;
namespace fs = std::filesystem;

namespace {

const fs::path kSuites = test_support::sharedBenchmarks() / "w3c-sparql";
const std::string kMf = "http://www.w3.org/2001/sw/DataAccess/tests/test-manifest#";
const std::string kQt = "http://www.w3.org/2001/sw/DataAccess/tests/test-query#";
const std::string kDawgt = "http://www.w3.org/2001/sw/DataAccess/tests/test-dawg#";
const std::string kRs = "http://www.w3.org/2001/sw/DataAccess/tests/result-set#";
const std::string kUt = "http://www.w3.org/2009/sparql/tests/test-update#";

// Folders whose tests need more than one default graph and a query: named graphs and
// datasets, federation, entailment regimes, the HTTP protocols.
const std::set<std::string> kOutOfScope = {"dataset",
                                           "graph",
                                           "entailment",
                                           "service",
                                           "syntax-fed",
                                           "protocol",
                                           "graph-store-protocol",
                                           "http-rdf-update",
                                           "service-description"};

struct Entry {
  std::string name, type, query, result;
  std::vector<std::string> data, graphData;
  std::vector<std::string> resultData;  // update tests: the default graph after the request
  bool withdrawn = false;
};

std::string pathOf(const std::string& iri) {
  return kb::pathOfFileIri(iri);
}

class Graph {
 public:
  explicit Graph(const std::string& file) { kb::loadFile(store_, file); }
  std::vector<kb::TermId> objects(kb::TermId s, const std::string& p) const {
    std::vector<kb::TermId> out;
    auto pid = store_.dictionary().findIri(p);
    if (!pid) return out;
    auto c = store_.match({s, *pid, kb::kAny});
    kb::Triple t;
    while (c.next(t)) out.push_back(t.o);
    return out;
  }
  std::vector<kb::TermId> subjects(const std::string& p) const {
    std::vector<kb::TermId> out;
    auto pid = store_.dictionary().findIri(p);
    if (!pid) return out;
    auto c = store_.match({kb::kAny, *pid, kb::kAny});
    kb::Triple t;
    while (c.next(t)) out.push_back(t.s);
    return out;
  }
  std::vector<kb::TermId> list(kb::TermId head) const {
    std::vector<kb::TermId> out;
    std::string nil(kb::vocab::kRdfNil);
    for (int guard = 0; guard < 100000; ++guard) {
      if (store_.dictionary().kind(head) == kb::TermKind::Iri &&
          store_.dictionary().value(head) == nil)
        break;
      auto f = objects(head, std::string(kb::vocab::kRdfFirst));
      auto r = objects(head, std::string(kb::vocab::kRdfRest));
      if (f.empty() || r.empty()) break;
      out.push_back(f[0]);
      head = r[0];
    }
    return out;
  }
  std::string value(kb::TermId id) const { return store_.dictionary().value(id); }
  const kb::Store& store() const { return store_; }

 private:
  kb::Store store_;
};

std::vector<Entry> readManifest(const fs::path& file) {
  Graph g(file.string());
  std::vector<Entry> out;
  for (kb::TermId m : g.subjects(kMf + "entries"))
    for (kb::TermId head : g.objects(m, kMf + "entries"))
      for (kb::TermId t : g.list(head)) {
        Entry e;
        for (auto n : g.objects(t, kMf + "name")) e.name = g.value(n);
        for (auto ty : g.objects(t, std::string(kb::vocab::kRdfType))) {
          std::string v = g.value(ty);
          e.type = v.substr(v.find('#') + 1);
        }
        for (auto a : g.objects(t, kDawgt + "approval"))
          if (g.value(a).find("Withdrawn") != std::string::npos) e.withdrawn = true;
        for (auto a : g.objects(t, kMf + "action")) {
          if (g.store().dictionary().kind(a) == kb::TermKind::Iri) e.query = pathOf(g.value(a));
          for (auto q : g.objects(a, kQt + "query")) e.query = pathOf(g.value(q));
          for (auto d : g.objects(a, kQt + "data")) e.data.push_back(pathOf(g.value(d)));
          for (auto d : g.objects(a, kQt + "graphData")) e.graphData.push_back(pathOf(g.value(d)));
          for (auto q : g.objects(a, kUt + "request")) e.query = pathOf(g.value(q));
          for (auto d : g.objects(a, kUt + "data")) e.data.push_back(pathOf(g.value(d)));
          for (auto d : g.objects(a, kUt + "graphData")) e.graphData.push_back(g.value(d));
        }
        for (auto r : g.objects(t, kMf + "result")) {
          if (g.store().dictionary().kind(r) == kb::TermKind::Iri) e.result = pathOf(g.value(r));
          for (auto d : g.objects(r, kUt + "data")) e.resultData.push_back(pathOf(g.value(d)));
          for (auto d : g.objects(r, kUt + "graphData")) e.graphData.push_back(g.value(d));
        }
        out.push_back(std::move(e));
      }
  return out;
}

std::string canonical(const kb::Term& t) {
  return test::canonicalTerm(t);
}

std::multiset<std::string> solutionsAsText(const std::vector<test::Solution>& rows) {
  std::multiset<std::string> out;
  for (const auto& s : rows) {
    std::string line;
    for (const auto& [k, v] : s) line += k + "=" + v + " ";
    out.insert(line);
  }
  return out;
}

std::multiset<std::string> graphAsText(const kb::Store& store) {
  std::multiset<std::string> out;
  const auto& d = store.dictionary();
  for (const auto& t : store.triples())
    out.insert(canonical(d.term(t.s)) + " " + canonical(d.term(t.p)) + " " +
               canonical(d.term(t.o)));
  return out;
}

// An RDF result set (rs: vocabulary) read from a graph.
std::optional<test::ExpectedResult> readRdfResult(const std::string& file) {
  Graph g(file);
  test::ExpectedResult r;
  auto sets = g.subjects(kRs + "resultVariable");
  auto booleans = g.subjects(kRs + "boolean");
  for (auto b : booleans)
    for (auto v : g.objects(b, kRs + "boolean")) {
      r.isBoolean = true;
      r.boolean = g.value(v) == "true";
    }
  if (r.isBoolean) return r;
  std::set<kb::TermId> resultSets;
  for (auto s : g.subjects(kRs + "solution")) resultSets.insert(s);
  for (auto s : sets) resultSets.insert(s);
  if (resultSets.empty()) return std::nullopt;
  for (auto rs : resultSets)
    for (auto sol : g.objects(rs, kRs + "solution")) {
      test::Solution s;
      for (auto b : g.objects(sol, kRs + "binding")) {
        auto vars = g.objects(b, kRs + "variable");
        auto vals = g.objects(b, kRs + "value");
        if (vars.empty() || vals.empty()) continue;
        s[g.value(vars[0])] = canonical(g.store().dictionary().term(vals[0]));
      }
      r.solutions.push_back(std::move(s));
    }
  return r;
}

// Loads the files into the store as one transaction.
void loadAll(kb::Store& store, const std::vector<std::string>& files) {
  kb::RdfLoader loader(store);
  for (const auto& f : files) loader.addFile(f);
  loader.commit();
}

struct Outcome {
  bool pass = false;
  std::string why;
};

Outcome runEvaluation(const Entry& e) {
  kb::Store store;
  loadAll(store, e.data);
  sparql::Query q =
      sparql::parseQuery(base::readFile(e.query), store.prefixes(), e.query, kb::fileIri(e.query));
  sparql::QueryResult got = sparql::runQuery(store, q);
  std::string ext = fs::path(e.result).extension().string();
  if (got.form == sparql::Query::Form::Construct || got.form == sparql::Query::Form::Describe) {
    kb::Store expected;
    kb::loadFile(expected, e.result);
    kb::Store ours;
    {
      auto tx = ours.begin();
      for (const auto& t : got.triples) tx.add(t[0], t[1], t[2]);
      tx.commit();
    }
    if (graphAsText(ours) == graphAsText(expected)) return {true, {}};
    return {false, "a different graph (" + std::to_string(ours.size()) + " triples, expected " +
                       std::to_string(expected.size()) + ")"};
  }
  std::optional<test::ExpectedResult> want;
  if (ext == ".srx")
    want = test::readSrx(base::readFile(e.result));
  else if (ext == ".srj")
    want = test::readSrj(base::readFile(e.result));
  else if (ext == ".tsv")
    want = test::readTsv(base::readFile(e.result));
  else if (ext == ".ttl" || ext == ".rdf" || ext == ".nt")
    want = readRdfResult(e.result);
  if (!want) return {false, "cannot read the expected result " + e.result};
  if (got.form == sparql::Query::Form::Ask) {
    if (!want->isBoolean) return {false, "expected solutions, got a boolean"};
    if (got.boolean == want->boolean) return {true, {}};
    return {false, std::string("ASK gave ") + (got.boolean ? "true" : "false")};
  }
  std::vector<test::Solution> ours;
  for (const auto& row : got.rows) {
    test::Solution s;
    for (std::size_t i = 0; i < got.columns.size(); ++i)
      if (row[i]) s[got.columns[i]] = canonical(*row[i]);
    ours.push_back(std::move(s));
  }
  auto a = solutionsAsText(ours), b = solutionsAsText(want->solutions);
  if (a == b) return {true, {}};
  std::string why = std::to_string(ours.size()) + " solutions, expected " +
                    std::to_string(want->solutions.size());
  for (const auto& s : b)
    if (!a.count(s)) {
      why += "; missing: " + s.substr(0, 200);
      break;
    }
  for (const auto& s : a)
    if (!b.count(s)) {
      why += "; extra: " + s.substr(0, 200);
      break;
    }
  return {false, why};
}

Outcome runUpdate(const Entry& e) {
  kb::Store store;
  loadAll(store, e.data);
  auto request =
      sparql::parseUpdate(base::readFile(e.query), store.prefixes(), e.query, kb::fileIri(e.query));
  sparql::applyUpdate(store, request);
  kb::Store expected;
  loadAll(expected, e.resultData);
  if (graphAsText(store) == graphAsText(expected)) return {true, {}};
  return {false, "a different default graph (" + std::to_string(store.size()) +
                     " triples, expected " + std::to_string(expected.size()) + ")"};
}

// The CSV writer against the expected file: the header line, then the rows as a multiset,
// blank node labels alike.
Outcome runCsv(const Entry& e) {
  kb::Store store;
  loadAll(store, e.data);
  auto q =
      sparql::parseQuery(base::readFile(e.query), store.prefixes(), e.query, kb::fileIri(e.query));
  std::ostringstream out;
  sparql::writeResult(sparql::runQuery(store, q), sparql::ResultFormat::Csv, out);
  auto lines = [](const std::string& text) {
    std::vector<std::string> rows;
    std::string line;
    std::istringstream in(text);
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      std::string norm;
      for (std::size_t i = 0; i < line.size(); ++i) {
        if (line.compare(i, 2, "_:") == 0) {
          norm += "_:";
          i += 2;
          while (i < line.size() && line[i] != ',') ++i;
          --i;
          continue;
        }
        norm += line[i];
      }
      rows.push_back(norm);
    }
    return rows;
  };
  auto got = lines(out.str()), want = lines(base::readFile(e.result));
  if (got.empty() || want.empty() || got[0] != want[0]) return {false, "a different header"};
  std::multiset<std::string> a(got.begin() + 1, got.end()), b(want.begin() + 1, want.end());
  if (a == b) return {true, {}};
  return {false, "different rows"};
}

Outcome runOne(const Entry& e) {
  try {
    if (e.type == "PositiveUpdateSyntaxTest11") {
      sparql::parseUpdate(base::readFile(e.query), {}, e.query, kb::fileIri(e.query));
      return {true, {}};
    }
    if (e.type == "NegativeUpdateSyntaxTest11") {
      try {
        sparql::parseUpdate(base::readFile(e.query), {}, e.query, kb::fileIri(e.query));
      } catch (const base::InputError&) {
        return {true, {}};
      }
      return {false, "accepted an update the grammar refuses"};
    }
    if (e.type == "UpdateEvaluationTest") return runUpdate(e);
    if (e.type == "CSVResultFormatTest") return runCsv(e);
    if (e.type == "PositiveSyntaxTest" || e.type == "PositiveSyntaxTest11") {
      sparql::parseQuery(base::readFile(e.query), {}, e.query, kb::fileIri(e.query));
      return {true, {}};
    }
    if (e.type == "NegativeSyntaxTest" || e.type == "NegativeSyntaxTest11") {
      try {
        sparql::parseQuery(base::readFile(e.query), {}, e.query, kb::fileIri(e.query));
      } catch (const base::InputError&) {
        return {true, {}};
      }
      return {false, "accepted a query the grammar refuses"};
    }
    if (e.type == "QueryEvaluationTest") return runEvaluation(e);
    return {false, "unknown test type " + e.type};
  } catch (const base::InputError& err) {
    return {false, err.what()};
  } catch (const std::exception& err) {
    return {false, std::string("error: ") + err.what()};
  }
}

}  // namespace

TEST(W3cSparql, QueryAndSyntaxSuites) {
  if (!fs::exists(kSuites))
    GTEST_SKIP() << "no " << kSuites << " (the W3C suites are in ../shared)";
  std::map<std::string, std::pair<int, int>> byKind;  // type -> (passed, run)
  int outOfScope = 0, namedGraphData = 0, withdrawn = 0;
  const fs::path reportPath = fs::temp_directory_path() / "w3c_sparql_failures.txt";
  std::ofstream report(reportPath);
  for (const char* suite : {"sparql10", "sparql11"}) {
    std::vector<fs::path> manifests;
    for (const auto& d : fs::directory_iterator(kSuites / suite))
      if (d.is_directory() && fs::exists(d.path() / "manifest.ttl")) manifests.push_back(d.path());
    std::sort(manifests.begin(), manifests.end());
    for (const auto& dir : manifests) {
      std::string folder = dir.filename().string();
      for (const auto& e : readManifest(dir / "manifest.ttl")) {
        if (e.withdrawn) {
          ++withdrawn;
          continue;
        }
        if (kOutOfScope.count(folder)) {
          ++outOfScope;
          continue;
        }
        if (!e.graphData.empty()) {
          ++namedGraphData;
          continue;
        }
        std::string kind =
            e.type.find("Syntax") != std::string::npos
                ? (e.type.find("Update") != std::string::npos ? "update syntax" : "syntax")
            : e.type == "QueryEvaluationTest" || e.type == "CSVResultFormatTest"
                ? "query evaluation"
                : "update evaluation";
        Outcome o = runOne(e);
        auto& [passed, run] = byKind[kind];
        ++run;
        if (o.pass)
          ++passed;
        else
          report << suite << "/" << folder << " " << e.name << " (" << kind << "): " << o.why
                 << '\n';
      }
    }
  }
  int passed = 0, run = 0;
  for (const auto& [kind, pr] : byKind) {
    std::cout << "W3C SPARQL " << kind << ": " << pr.first << " of " << pr.second << " pass\n";
    passed += pr.first;
    run += pr.second;
  }
  std::cout << "W3C SPARQL: " << passed << " of " << run << " pass; out of scope: " << outOfScope
            << " in the folders of datasets, named graphs, federation, entailment and the HTTP "
               "protocols, "
            << namedGraphData << " more whose data has named graphs; " << withdrawn
            << " withdrawn; failures in " << reportPath.string() << "\n";
  EXPECT_GT(run, 800);
  EXPECT_GE(passed, 860);  // measured (README); a lower count is a regression
  EXPECT_GE(passed * 100, run * 95);
}
