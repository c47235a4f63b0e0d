// Reasoner benchmark. Prints materialisation time and derived triples per second, incremental
// add and retract of 1, 100 and 1000 facts, and (with --lubm DIR) the LUBM closure and the
// answer counts of the 14 LUBM queries against their reference values.
// Usage: reasoner_bench [--lubm DIR] [--triples N]   (LUBM10=1 adds LUBM(10))
//        reasoner_bench --write-rdfs N FILE | --write-mission CIRCLES WAYPOINTS FILE
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/reasoner/reasoner.hpp"
#include "ontoplan/rules/parser.hpp"
#include "ontoplan/sparql/evaluate.hpp"
#include "ontoplan/sparql/parser.hpp"

using namespace ontoplan;
using Clock = std::chrono::steady_clock;

namespace {

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

const std::string kRdf = "http://www.w3.org/1999/02/22-rdf-syntax-ns#";
const std::string kRdfs = "http://www.w3.org/2000/01/rdf-schema#";

void incremental(kb::Store& store, reasoner::Reasoner& r, const std::string& ns,
                 std::size_t classes) {
  r.attach();
  std::mt19937 rng(9);
  for (int n : {1, 100, 1000}) {
    std::vector<std::array<kb::Term, 3>> facts;
    for (int i = 0; i < n; ++i)
      facts.push_back({kb::Term::iri(ns + "new" + std::to_string(rng())),
                       kb::Term::iri(kRdf + "type"),
                       kb::Term::iri(ns + "C" + std::to_string(rng() % classes))});
    auto tx = store.begin();
    for (const auto& f : facts) tx.add(f[0], f[1], f[2]);
    auto t0 = Clock::now();
    tx.commit();
    double add = since(t0);
    auto added = r.lastStats().derivedAdded;
    for (const auto& f : facts) tx.remove(f[0], f[1], f[2]);
    t0 = Clock::now();
    tx.commit();
    double del = since(t0);
    std::printf(
        "  incremental %4d facts: add %8.3f ms (%zu derived), retract %8.3f ms (%zu removed)\n", n,
        add * 1e3, added, del * 1e3, r.lastStats().derivedRemoved);
  }
  r.detach();
}

// A class tree (each class has a parent, depth about log3 of the classes), instances typed with
// random leaves, and RDFS rules: a mission-sized or larger store.
const std::string kSyntheticNs = "http://bench.ontoplan.org/";
constexpr std::size_t kSyntheticClasses = 3000;

void fillSynthetic(kb::Store& store, std::size_t triples) {
  const std::string& ns = kSyntheticNs;
  auto tx = store.begin();
  std::size_t classes = kSyntheticClasses;
  for (std::size_t c = 1; c < classes; ++c)
    tx.add(kb::Term::iri(ns + "C" + std::to_string(c)), kb::Term::iri(kRdfs + "subClassOf"),
           kb::Term::iri(ns + "C" + std::to_string((c - 1) / 3)));
  std::mt19937 rng(1);
  for (std::size_t i = 0; store.size() + tx.pending() < triples && i < triples; ++i) {
    auto s = kb::Term::iri(ns + "i" + std::to_string(i));
    tx.add(s, kb::Term::iri(kRdf + "type"),
           kb::Term::iri(ns + "C" + std::to_string(classes / 3 + rng() % (classes - classes / 3))));
    tx.add(s, kb::Term::iri(ns + "link"),
           kb::Term::iri(ns + "i" + std::to_string(rng() % (triples / 2))));
  }
  tx.commit();
}

void synthetic(std::size_t triples, const std::string& rulesPath) {
  kb::Store store;
  fillSynthetic(store, triples);
  reasoner::Reasoner r(store, rules::parseRuleFile(rulesPath));
  auto st = r.materialize();
  std::printf("synthetic RDFS, %zu asserted: %zu derived in %.3f s = %.0f derived/s\n",
              store.graph(kb::Graph::Asserted).size(), st.derivedAdded, st.seconds,
              st.derivedAdded / st.seconds);
  incremental(store, r, kSyntheticNs, kSyntheticClasses);
}

// A mission-like scene for rules/auv/: circles (every third a pillar) and waypoints spread over
// a 100 m site.
struct MissionScene {
  struct Estimate {
    double x, y, z, r, arc;
  };
  kb::Store store;
  std::vector<Estimate> circles;
  std::mt19937 rng{3};
  std::uniform_real_distribution<double> pos{0, 100}, depth{-12, -4}, rad{0.5, 2};

  static kb::Term auv(const std::string& l) {
    return kb::Term::iri("http://ontoplan.org/auv#" + l);
  }
  static kb::Term site(const std::string& l) {
    return kb::Term::iri("http://bench.ontoplan.org/site/" + l);
  }

  MissionScene(std::size_t circleCount, std::size_t waypoints) {
    auto tx = store.begin();
    auto type = kb::Term::iri(kRdf + "type");
    for (std::size_t i = 0; i < circleCount; ++i) {
      Estimate e{pos(rng), pos(rng), -8, rad(rng), i % 3 == 0 ? 300.0 : 120.0};
      circles.push_back(e);
      auto c = site("c" + std::to_string(i));
      tx.add(c, type, auv("Circle"));
      tx.add(c, auv("x"), kb::Term::real(e.x));
      tx.add(c, auv("y"), kb::Term::real(e.y));
      tx.add(c, auv("z"), kb::Term::real(e.z));
      tx.add(c, auv("radius"), kb::Term::real(e.r));
      tx.add(c, auv("arcSeen"), kb::Term::real(e.arc));
      tx.add(c, auv("slicesSeen"), kb::Term::integer(3));
    }
    for (std::size_t i = 0; i < waypoints; ++i) addWaypoint(tx, "w" + std::to_string(i));
    tx.commit();
  }

  void addWaypoint(kb::Transaction& t, const std::string& name) {
    t.add(site(name), kb::Term::iri(kRdf + "type"), auv("Waypoint"));
    t.add(site(name), auv("x"), kb::Term::real(pos(rng)));
    t.add(site(name), auv("y"), kb::Term::real(pos(rng)));
    t.add(site(name), auv("z"), kb::Term::real(depth(rng)));
  }
};

// The updates perception makes on a mission-like scene: a circle's estimate moves, a circle
// becomes a pillar, a waypoint appears, a view is blocked. Each incremental update is timed
// against a full recomputation of the same store in the same run.
void missionLike(std::size_t circleCount, std::size_t waypoints) {
  MissionScene scene(circleCount, waypoints);
  kb::Store& store = scene.store;
  auto& est = scene.circles;
  auto A = [](const std::string& l) { return MissionScene::auv(l); };
  auto N = [](const std::string& l) { return MissionScene::site(l); };
  auto rules = rules::parseRuleFile(std::string(ONTOPLAN_SOURCE) + "/rules/auv/mission.rules");
  reasoner::Reasoner r(store, rules);
  auto st = r.materialize();
  std::printf(
      "mission-like, %zu circles, %zu waypoints, %zu asserted: %zu derived in %.3f s = "
      "%.0f derived/s\n",
      circleCount, waypoints, store.graph(kb::Graph::Asserted).size(), st.derivedAdded, st.seconds,
      st.derivedAdded / st.seconds);
  r.attach();
  auto recompute = [&] {
    kb::Store fresh;
    auto copy = fresh.begin();
    for (const auto& t : store.triples(kb::Graph::Asserted))
      copy.add(store.dictionary().term(t.s), store.dictionary().term(t.p),
               store.dictionary().term(t.o));
    copy.commit();
    reasoner::Reasoner again(fresh, rules);
    auto t0 = Clock::now();
    again.materialize();
    return since(t0);
  };
  auto report = [&](const char* what, kb::Transaction& t) {
    auto t0 = Clock::now();
    t.commit();
    double inc = since(t0);
    double full = recompute();
    std::printf("  %-34s %8.3f ms (+%zu -%zu derived); full recomputation %8.1f ms: %.0fx\n", what,
                inc * 1e3, r.lastStats().derivedAdded, r.lastStats().derivedRemoved, full * 1e3,
                full / inc);
  };
  {  // A ping refines circle 1's estimate.
    auto t = store.begin();
    auto c = N("c1");
    t.remove(c, A("x"), kb::Term::real(est[1].x));
    t.remove(c, A("y"), kb::Term::real(est[1].y));
    t.add(c, A("x"), kb::Term::real(est[1].x + 0.2));
    t.add(c, A("y"), kb::Term::real(est[1].y - 0.1));
    report("circle estimate moves", t);
  }
  {  // Circle 2 is seen from enough sides: it becomes a pillar.
    auto t = store.begin();
    t.remove(N("c2"), A("arcSeen"), kb::Term::real(est[2].arc));
    t.add(N("c2"), A("arcSeen"), kb::Term::real(260.0));
    report("circle becomes a pillar", t);
  }
  {
    auto t = store.begin();
    scene.addWaypoint(t, "wNew");
    report("roadmap gains a waypoint", t);
  }
  {
    auto t = store.begin();
    t.add(N("w0"), A("blockedView"), N("c0"));
    report("a pillar view is blocked", t);
  }
  r.detach();
}

// The data file of `file` in `dir`: as it is, or unpacked from its .gz or .xz (the form
// ../shared/benchmarks/lubm ships) into the temporary folder; empty when there is neither.
std::string lubmData(const std::string& dir, const std::string& file) {
  const std::string plain = dir + "/" + file;
  if (std::ifstream(plain)) return plain;
  const std::string unpacked =
      (std::filesystem::temp_directory_path() / ("ontoplan-bench-" + file)).string();
  for (auto [suffix, tool] : {std::pair{".gz", "gzip"}, std::pair{".xz", "xz"}})
    if (std::ifstream(plain + suffix)) {
      const std::string command =
          std::string(tool) + " -dc '" + plain + suffix + "' > '" + unpacked + "'";
      if (std::system(command.c_str()) == 0) return unpacked;
      std::fprintf(stderr, "cannot unpack %s%s with %s\n", plain.c_str(), suffix, tool);
    }
  return "";
}

void lubm(const std::string& dir, const std::string& file) {
  const std::string data = lubmData(dir, file);
  if (data.empty()) {
    std::printf("%s: not in %s (nor .gz, .xz): skipped\n", file.c_str(), dir.c_str());
    return;
  }
  kb::Store store;
  kb::RdfLoader loader(store);
  loader.addFile(data);
  loader.addFile(dir + "/univ-bench.nt");
  loader.commit();
  reasoner::Reasoner r(store, rules::parseRuleFile(dir + "/owl2rl-lubm.rules"));
  auto st = r.materialize();
  std::printf("%s: %zu asserted, %zu derived in %.3f s = %.0f derived/s\n", file.c_str(),
              store.graph(kb::Graph::Asserted).size(), st.derivedAdded, st.seconds,
              st.derivedAdded / st.seconds);
  // The 14 queries, as SPARQL SELECT (one per line: id<TAB>query).
  const std::vector<std::size_t> reference = {4,    0,   6, 34,  719, 7790, 67,
                                              7790, 208, 4, 224, 15,  1,    5916};
  std::ifstream in(dir + "/lubm-queries.rq");
  std::string line;
  kb::PrefixMap prefixes = store.prefixes();
  prefixes.set("ub", "http://swat.cse.lehigh.edu/onto/univ-bench.owl#");
  std::size_t q = 0;
  std::string counts;
  bool allRight = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] != 'Q') continue;
    auto tab = line.find('\t');
    auto query = sparql::parseQuery(line.substr(tab + 1), prefixes, line.substr(0, tab));
    auto t0 = Clock::now();
    std::size_t n = sparql::runQuery(store, query).rows.size();
    double secs = since(t0);
    counts += " Q" + std::to_string(q + 1) + "=" + std::to_string(n) + " (" +
              std::to_string(static_cast<int>(secs * 1e6)) + " us)";
    if (file == "lubm1.nt" && q < reference.size() && n != reference[q]) allRight = false;
    ++q;
  }
  std::printf("  queries:%s\n", counts.c_str());
  if (file == "lubm1.nt")
    std::printf("  LUBM(1) counts %s the reference\n", allRight ? "all equal" : "DIFFER FROM");
}

}  // namespace

int main(int argc, char** argv) {
  std::string lubmDir;
  std::size_t triples = 1000000;
  std::string rulesPath = std::string(ONTOPLAN_SOURCE) + "/rules/std/rdfs.rules";
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    // The data sets as files, for the side-by-side run with Jena (bench/jena/compare.sh).
    if (a == "--write-rdfs" && i + 2 < argc) {
      kb::Store store;
      fillSynthetic(store, std::stoull(argv[i + 1]));
      std::ofstream out(argv[i + 2], std::ios::binary);
      kb::writeNTriples(store, out);
      return out ? 0 : 1;
    }
    if (a == "--write-mission" && i + 3 < argc) {
      MissionScene scene(std::stoull(argv[i + 1]), std::stoull(argv[i + 2]));
      std::ofstream out(argv[i + 3], std::ios::binary);
      kb::writeNTriples(scene.store, out);
      return out ? 0 : 1;
    }
    if (i + 1 >= argc) break;
    if (a == "--lubm") lubmDir = argv[++i];
    if (a == "--triples") triples = std::stoull(argv[++i]);
  }
  for (std::size_t n : {triples / 10, triples}) synthetic(n, rulesPath);
  missionLike(30, 300);
  missionLike(100, 2000);
  if (!lubmDir.empty()) {
    lubm(lubmDir, "lubm1.nt");
    if (std::getenv("LUBM10")) lubm(lubmDir, "lubm10.nt");  // some 3 GB and minutes
  }
  return 0;
}
