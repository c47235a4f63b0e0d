// Commits transactions to a SQLite-backed store until killed. Transaction r adds the 40
// triples of batch r and removes those of batch r-3, so the content at revision R is exactly
// batches R-2..R. After each commit it prints the revision, so a test knows what was committed.
#include <cstdio>
#include <string>

#include "ontoplan/kb/sqlite_store.hpp"

using namespace ontoplan::kb;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: kb_crash_writer DB [COMMITS]\n");
    return 2;
  }
  long limit = argc > 2 ? std::stol(argv[2]) : -1;
  Store store;
  SqliteStore db(argv[1], store, Durability::Normal);
  auto batch = [](Revision r, int k) {
    return Term::iri("http://ex.org/batch" + std::to_string(r) + "/item" + std::to_string(k));
  };
  Term member = Term::iri("http://ex.org/member");
  for (long n = 0; limit < 0 || n < limit; ++n) {
    Revision next = store.revision() + 1;
    auto tx = store.begin();
    for (int k = 0; k < 40; ++k)
      tx.add(batch(next, k), member, Term::integer(static_cast<long>(next)));
    if (next > 3)
      for (int k = 0; k < 40; ++k)
        tx.remove(batch(next - 3, k), member, Term::integer(static_cast<long>(next - 3)));
    tx.commit();
    std::printf("%llu\n", static_cast<unsigned long long>(store.revision()));
    std::fflush(stdout);
  }
  return 0;
}
