// The SPARQL engine's time on a query file (one query per line: id<TAB>query, as
// ../shared/benchmarks/lubm/lubm-queries.rq), over an N-Triples file loaded in memory: for each
// query the answer count and the best of REPS runs (parse and evaluation; results kept as
// terms, as a client gets them). bench/jena/sparql_compare.sh runs it beside Jena ARQ.
// Usage: sparql_bench DATA.nt QUERIES.rq [REPS]
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/sparql/evaluate.hpp"
#include "ontoplan/sparql/parser.hpp"

using namespace ontoplan;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: sparql_bench DATA.nt QUERIES.rq [REPS]\n");
    return 2;
  }
  int reps = argc > 3 ? std::atoi(argv[3]) : 3;
  kb::Store store;
  auto t0 = std::chrono::steady_clock::now();
  kb::loadFile(store, argv[1]);
  double load = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("ontoplan: %zu triples loaded in %.1f s\n", store.size(), load);
  kb::PrefixMap prefixes = store.prefixes();
  prefixes.set("ub", "http://swat.cse.lehigh.edu/onto/univ-bench.owl#");
  std::ifstream in(argv[2]);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    auto tab = line.find('\t');
    std::string id = line.substr(0, tab), text = line.substr(tab + 1);
    double best = 1e30;
    std::size_t rows = 0;
    for (int r = 0; r < reps; ++r) {
      auto t = std::chrono::steady_clock::now();
      auto q = sparql::parseQuery(text, prefixes, id);
      auto result = sparql::runQuery(store, q);
      double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
      best = std::min(best, s);
      rows = result.rows.size();
    }
    std::printf("%s\t%zu\t%.3f ms\n", id.c_str(), rows, best * 1e3);
  }
}
