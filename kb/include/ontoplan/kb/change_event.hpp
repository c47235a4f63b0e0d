#pragma once
// The one notification of change that a committed transaction publishes.
#include <cstdint>
#include <vector>

#include "ontoplan/kb/prefix_map.hpp"
#include "ontoplan/kb/triple.hpp"

namespace ontoplan::kb {

using Revision = std::uint64_t;

/// What one commit changed. `added` and `removed` are the changes of the visible set (asserted
/// plus derived): what a query sees. The four graph lists say which graph changed: a triple that
/// was derived and becomes asserted moves from one to the other without a visible change. Adding
/// a present triple or removing an absent one changes nothing and is not listed. Every list is
/// sorted in SPO id order.
struct ChangeEvent {
  Revision revision = 0;
  std::vector<Triple> added;
  std::vector<Triple> removed;
  std::vector<Triple> assertedAdded, assertedRemoved;
  std::vector<Triple> derivedAdded, derivedRemoved;
  /// Dictionary size before the commit: ids >= this were new in it.
  std::size_t firstNewTerm = 0;
  /// The prefix declarations after the commit, when the commit changed them; else null.
  const PrefixMap* prefixes = nullptr;

  bool changesAsserted() const { return !assertedAdded.empty() || !assertedRemoved.empty(); }
};

}  // namespace ontoplan::kb
