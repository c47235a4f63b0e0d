// libFuzzer target: the query languages (SPARQL subset, rule-body patterns, ground triples),
// each evaluated on a small store when it parses.
#include <cstdint>
#include <string_view>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/kb/pattern_parser.hpp"
#include "ontoplan/sparql/evaluate.hpp"
#include "ontoplan/sparql/parser.hpp"

namespace {
ontoplan::kb::Store& smallStore() {
  using namespace ontoplan::kb;
  static Store store = [] {
    Store s;
    auto tx = s.begin();
    tx.declarePrefix("ex", "http://ex.org/");
    for (int i = 0; i < 5; ++i) {
      tx.add(Term::iri("http://ex.org/c" + std::to_string(i)),
             Term::iri("http://www.w3.org/1999/02/22-rdf-syntax-ns#type"),
             Term::iri("http://ex.org/C"));
      tx.add(Term::iri("http://ex.org/c" + std::to_string(i)), Term::iri("http://ex.org/r"),
             Term::decimal(i / 2.0));
      tx.add(Term::iri("http://ex.org/c" + std::to_string(i)), Term::iri("http://ex.org/l"),
             Term::literal("n" + std::to_string(i % 2)));
    }
    tx.commit();
    return s;
  }();
  return store;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ontoplan;
  std::string_view text(reinterpret_cast<const char*>(data), size);
  auto& store = smallStore();
  try {
    auto q = sparql::parseQuery(text, store.prefixes(), "fuzz");
    sparql::runQuery(store, q);
  } catch (const std::runtime_error&) {  // InputError, or a feature the engine refuses
  }
  try {
    auto q = kb::parsePattern(text, store.prefixes(), store.dictionary(), "fuzz");
    kb::evaluate(store, q, [](std::span<const kb::TermId>) { return true; });
  } catch (const base::InputError&) {
  }
  try {
    kb::parseTriples(text, store.prefixes(), "fuzz");
  } catch (const base::InputError&) {
  }
  return 0;
}
