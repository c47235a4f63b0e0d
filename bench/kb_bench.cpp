// Knowledge-base benchmark: generates synthetic RDF (a class hierarchy, instances, object and
// data properties) of 100k and 1M triples and prints load rate, memory per triple, pattern
// lookup rates, SQLite save and reopen times, and serdi's parse time of the same file as the
// baseline. Usage: kb_bench [triples...] [--lubm FILE.nt] | kb_bench --generate N FILE.nt
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/kb/sqlite_store.hpp"

using namespace ontoplan::kb;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

std::size_t rssBytes() {
  std::ifstream f("/proc/self/statm");
  std::size_t pages = 0, resident = 0;
  f >> pages >> resident;
  return resident * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

// A university-like synthetic data set of about `target` triples.
void generate(const fs::path& path, std::size_t target) {
  std::ofstream out(path);
  const std::string ns = "http://bench.ontoplan.org/data/";
  const std::string onto = "http://bench.ontoplan.org/onto#";
  const std::string type = "<http://www.w3.org/1999/02/22-rdf-syntax-ns#type>";
  const std::string sub = "<http://www.w3.org/2000/01/rdf-schema#subClassOf>";
  std::mt19937 rng(1);
  const int classes = 200;
  std::size_t n = 0;
  for (int c = 1; c < classes; ++c) {
    out << "<" << onto << "C" << c << "> " << sub << " <" << onto << "C" << (c - 1) / 3 << "> .\n";
    ++n;
  }
  std::size_t instances = target / 7;
  for (std::size_t i = 0; n < target; ++i) {
    std::string s = "<" + ns + "i" + std::to_string(i) + ">";
    out << s << ' ' << type << " <" << onto << "C" << rng() % classes << "> .\n";
    for (int k = 0; k < 3; ++k)
      out << s << " <" << onto << "link" << k << "> <" << ns << "i" << rng() % instances << "> .\n";
    out << s << " <" << onto << "name> \"Instance number " << i << "\" .\n";
    out << s << " <" << onto << "value> \"" << rng() % 1000
        << "\"^^<http://www.w3.org/2001/XMLSchema#integer> .\n";
    out << s << " <" << onto << "label> \"label " << rng() % 500 << "\"@en .\n";
    n += 7;
  }
}

double timeCommand(const std::string& cmd) {
  auto t0 = Clock::now();
  int rc = std::system(cmd.c_str());
  auto t1 = Clock::now();
  return rc == 0 ? seconds(t0, t1) : -1;
}

void run(const fs::path& file, const std::string& label) {
  std::printf("\n== %s (%s, %.1f MB)\n", label.c_str(), file.filename().c_str(),
              static_cast<double>(fs::file_size(file)) / 1e6);
  // The machine is noisy (the same work varies by 1.7x between runs), so each figure is the
  // median of five runs, ontoplan and the serdi baseline alternating.
  constexpr int kRuns = 5;
  std::vector<double> serdTimes, loadTimes;
  Store* store = nullptr;
  std::size_t rss0 = 0, rss1 = 0;
  for (int run = 0; run < kRuns; ++run) {
    serdTimes.push_back(
        timeCommand("serdi -i ntriples -o ntriples " + file.string() + " > /dev/null 2>&1"));
    delete store;
    ::malloc_trim(0);
    rss0 = rssBytes();
    store = new Store;
    auto t0 = Clock::now();
    loadFile(*store, file.string(), RdfSyntax::NTriples);
    loadTimes.push_back(seconds(t0, Clock::now()));
    ::malloc_trim(0);
    rss1 = rssBytes();
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  double serd = median(serdTimes), load = median(loadTimes);
  double best = *std::min_element(loadTimes.begin(), loadTimes.end());
  std::size_t n = store->size();
  std::size_t dictBytes = store->dictionary().memoryBytes();
  std::size_t indexBytes = store->memoryBytes() - dictBytes;
  std::printf("triples                %zu (terms %zu)\n", n, store->dictionary().size());
  std::printf("N-Triples load         %.3f s  = %.0f triples/s (median of %d; best %.0f/s)\n", load,
              n / load, kRuns, n / best);
  if (serd > 0)
    std::printf(
        "serdi parse only       %.3f s  = %.0f triples/s   (ontoplan load is %.2fx faster)\n", serd,
        n / serd, serd / load);
  std::printf(
      "memory per triple      %.1f B accounted (dictionary %.1f + indexes %.1f), %.1f B RSS "
      "growth\n",
      double(dictBytes + indexBytes) / n, double(dictBytes) / n, double(indexBytes) / n,
      double(rss1 - rss0) / n);

  // Pattern lookups: pick real triples and query each shape.
  std::vector<Triple> sample;
  {
    std::mt19937 rng(3);
    auto all = store->triples();
    for (int i = 0; i < 200000; ++i) sample.push_back(all[rng() % all.size()]);
  }
  struct Shape {
    const char* name;
    int mask;
  } shapes[] = {{"(s p o)", 7}, {"(s ? ?)", 1}, {"(s p ?)", 3},
                {"(? p o)", 6}, {"(? ? o)", 4}, {"(s ? o)", 5}};
  for (const auto& sh : shapes) {
    std::size_t matches = 0;
    auto a = Clock::now();
    for (const auto& t : sample) {
      TriplePattern q{sh.mask & 1 ? t.s : kAny, sh.mask & 2 ? t.p : kAny, sh.mask & 4 ? t.o : kAny};
      auto c = store->match(q);
      Triple x;
      if (c.next(x)) ++matches;  // lookup + first result
    }
    auto b = Clock::now();
    double ns = seconds(a, b) * 1e9 / sample.size();
    std::printf("lookup %-8s         %.0f ns (%.1f M lookups/s)%s\n", sh.name, ns, 1e3 / ns,
                matches == sample.size() ? "" : "  MISSING MATCHES");
  }
  {  // Full scan of one predicate with (? p ?): rate of matched triples.
    auto p = sample.front().p;
    std::size_t m = 0;
    auto a = Clock::now();
    auto c = store->match({kAny, p, kAny});
    Triple x;
    while (c.next(x)) ++m;
    auto b = Clock::now();
    std::printf("scan (? p ?)           %zu triples at %.0f M triples/s\n", m,
                m / seconds(a, b) / 1e6);
  }
  delete store;

  // SQLite: save (one transaction holding everything) and reopen.
  fs::path db = fs::temp_directory_path() / "ontoplan-bench.db";
  for (const char* sfx : {"", "-wal", "-shm"}) fs::remove(db.string() + sfx);
  {
    Store s;
    SqliteStore persisted(db.string(), s);
    auto a = Clock::now();
    loadFile(s, file.string(), RdfSyntax::NTriples);
    auto b = Clock::now();
    std::printf("load + SQLite save     %.3f s (save alone about %.3f s)\n", seconds(a, b),
                seconds(a, b) - load);
  }
  {
    Store s;
    auto a = Clock::now();
    SqliteStore reopened(db.string(), s);
    auto b = Clock::now();
    std::printf("SQLite reopen          %.3f s (%zu triples, %.1f MB file)\n", seconds(a, b),
                s.size(), double(fs::file_size(db)) / 1e6);
  }
  for (const char* sfx : {"", "-wal", "-shm"}) fs::remove(db.string() + sfx);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::size_t> sizes;
  std::string lubm;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--lubm" && i + 1 < argc) {
      lubm = argv[++i];
    } else if (a == "--generate" && i + 2 < argc) {  // write a data set and stop
      generate(argv[i + 2], std::stoull(argv[i + 1]));
      return 0;
    } else
      sizes.push_back(std::stoull(a));
  }
  if (sizes.empty() && lubm.empty()) sizes = {100000, 1000000};
  for (auto n : sizes) {
    fs::path file = fs::temp_directory_path() / ("ontoplan-bench-" + std::to_string(n) + ".nt");
    generate(file, n);
    run(file, "synthetic " + std::to_string(n));
    fs::remove(file);
  }
  if (!lubm.empty()) run(lubm, "LUBM");
  return 0;
}
