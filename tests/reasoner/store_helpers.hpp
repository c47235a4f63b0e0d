#pragma once
// Test helpers: copying a store's asserted graph, and a store's derived graph as text, so that
// an incrementally maintained store can be compared with a recomputation.
#include <set>
#include <string>

#include "ontoplan/kb/store.hpp"

namespace ontoplan::test_support {

/// The asserted graph of `from`, as terms, committed into `to`.
inline void copyAsserted(const kb::Store& from, kb::Store& to) {
  auto tx = to.begin();
  for (const auto& t : from.triples(kb::Graph::Asserted))
    tx.add(from.dictionary().term(t.s), from.dictionary().term(t.p), from.dictionary().term(t.o));
  tx.commit();
}

/// Every derived triple in N-Triples form (ids differ between stores; texts do not).
inline std::set<std::string> derivedText(const kb::Store& s) {
  std::set<std::string> out;
  for (const auto& t : s.triples(kb::Graph::Derived))
    out.insert(s.dictionary().toNTriples(t.s) + " " + s.dictionary().toNTriples(t.p) + " " +
               s.dictionary().toNTriples(t.o));
  return out;
}

}  // namespace ontoplan::test_support
