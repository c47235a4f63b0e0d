// One of several processes changing one database at random (the concurrency stress test):
//   kb_worker DB RULES LOG SEED SECONDS [reader]
// adds, removes and loads small random sets of triples through a KnowledgeBase with RULES,
// until SECONDS have passed. After each change it appends to LOG the database revision the
// change started from and ended at, and what it asked for, so that the test can replay every
// committed change serially. As "reader", it only opens the database again and again and
// reads it whole, and fails (exit 1) on any error.
#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>

#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/kb/sqlite_store.hpp"
#include "ontoplan/knowledge/knowledge_base.hpp"

using namespace ontoplan;

namespace {

kb::Term node(int i) {
  return kb::Term::iri("http://ex.org/s" + std::to_string(i));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 6) {
    std::fprintf(stderr, "usage: kb_worker DB RULES LOG SEED SECONDS [reader]\n");
    return 2;
  }
  const std::string db = argv[1], rules = argv[2], logPath = argv[3];
  const auto seed = std::stoul(argv[4]);
  const auto until =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(std::stod(argv[5]));
  const bool reader = argc > 6 && std::string(argv[6]) == "reader";
  try {
    if (reader) {
      std::size_t reads = 0;
      while (std::chrono::steady_clock::now() < until) {
        kb::Store store;
        kb::SqliteStore view(db, store);
        auto c = store.match({});
        kb::Triple t;
        while (c.next(t)) ++reads;
      }
      std::printf("%zu\n", reads);
      return 0;
    }
    std::mt19937 rng(seed);
    knowledge::KnowledgeBase base(db, {.reasoning = {}, .durability = kb::Durability::Normal});
    if (base.ruleFiles().empty()) throw std::runtime_error("the test loads " + rules + " first");
    std::ofstream log(logPath, std::ios::app);
    const kb::Term preds[] = {kb::Term::iri("http://ex.org/p"), kb::Term::iri("http://ex.org/q")};
    int n = 0;
    while (std::chrono::steady_clock::now() < until) {
      const int kind = static_cast<int>(rng() % 3);  // 0 add, 1 remove, 2 load a file
      std::vector<std::array<kb::Term, 3>> triples;
      const int count = 1 + static_cast<int>(rng() % 4);
      for (int k = 0; k < count; ++k)
        triples.push_back({node(static_cast<int>(rng() % 12)), preds[rng() % 2],
                           node(static_cast<int>(rng() % 12))});
      kb::Revision before = 0;
      const std::string file = logPath + ".load" + std::to_string(n++) + ".nt";
      if (kind == 2) {
        std::ofstream out(file);
        for (const auto& t : triples)
          out << t[0].toNTriples() << ' ' << t[1].toNTriples() << ' ' << t[2].toNTriples()
              << " .\n";
      }
      base.change([&](kb::Store& s) {
        before = s.revision();
        if (kind == 2) {
          kb::RdfLoader loader(s);
          loader.addFile(file);
          loader.commit();
          return;
        }
        auto tx = s.begin();
        for (const auto& t : triples) {
          if (kind == 0) {
            tx.add(t[0], t[1], t[2]);
          } else {
            kb::Triple id{s.lookup(t[0]), s.lookup(t[1]), s.lookup(t[2])};
            if (id.s != kb::kNoTerm && id.p != kb::kNoTerm && id.o != kb::kNoTerm &&
                s.isAsserted(id))
              tx.remove(id);
          }
        }
        tx.commit();
      });
      if (kind == 2) std::remove(file.c_str());
      log << before << ' ' << base.store().revision() << ' ' << (kind == 1 ? "remove" : "add");
      for (const auto& t : triples)
        log << ' ' << t[0].toNTriples() << ' ' << t[1].toNTriples() << ' ' << t[2].toNTriples();
      log << '\n' << std::flush;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kb_worker %lu: %s\n", seed, e.what());
    return 1;
  }
  return 0;
}
