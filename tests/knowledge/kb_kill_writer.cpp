// Adds and removes facts through a KnowledgeBase with rules until killed (the kill test of
// atomic changes): change k asserts (ex:n<k> ex:next ex:n<k+1>) and (ex:n<k> a ex:Node), a
// chain the rules derive reachability along; every third change also retracts the link of an
// earlier one, which takes away what it supported (DRed). After each change it prints the
// revision.
//   kb_kill_writer DB
#include <cstdio>
#include <string>

#include "ontoplan/knowledge/knowledge_base.hpp"

using namespace ontoplan;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: kb_kill_writer DB\n");
    return 2;
  }
  knowledge::KnowledgeBase base(argv[1], {.reasoning = {}, .durability = kb::Durability::Normal});
  auto node = [](long n) { return kb::Term::iri("http://ex.org/n" + std::to_string(n)); };
  const auto next = kb::Term::iri("http://ex.org/next");
  const auto type = kb::Term::iri("http://www.w3.org/1999/02/22-rdf-syntax-ns#type");
  const auto nodeClass = kb::Term::iri("http://ex.org/Node");
  for (long n = static_cast<long>(base.store().revision());; ++n) {
    base.change([&](kb::Store& s) {
      auto tx = s.begin();
      tx.add(node(n), next, node(n + 1));
      tx.add(node(n), type, nodeClass);
      if (n % 3 == 2) tx.remove(node(n / 2), next, node(n / 2 + 1));
      tx.commit();
    });
    std::printf("%llu\n", static_cast<unsigned long long>(base.store().revision()));
    std::fflush(stdout);
  }
}
