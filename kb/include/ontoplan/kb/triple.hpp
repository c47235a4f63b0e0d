#pragma once
// Id triples and triple patterns over dictionary ids.
#include <compare>
#include <cstdint>

#include "ontoplan/kb/dictionary.hpp"

namespace ontoplan::kb {

/// A triple of dictionary ids, ordered subject, predicate, object.
struct Triple {
  TermId s = 0, p = 0, o = 0;
  friend bool operator==(const Triple&, const Triple&) = default;
  friend auto operator<=>(const Triple&, const Triple&) = default;
};

/// The wildcard of a pattern position.
inline constexpr TermId kAny = 0xFFFFFFFEu;

/// A triple pattern: each position is an id or kAny. A position holding kNoTerm (a constant
/// unknown to the dictionary) matches nothing.
struct TriplePattern {
  TermId s = kAny, p = kAny, o = kAny;
  bool matches(const Triple& t) const {
    return (s == kAny || s == t.s) && (p == kAny || p == t.p) && (o == kAny || o == t.o);
  }
};

}  // namespace ontoplan::kb
