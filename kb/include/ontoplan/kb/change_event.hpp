#pragma once
// The one notification of change that a committed transaction publishes.
#include <cstdint>
#include <vector>

#include "ontoplan/kb/prefix_map.hpp"
#include "ontoplan/kb/triple.hpp"

namespace ontoplan::kb {

using Revision = std::uint64_t;

/// What one commit changed: the new revision, and the triples that really entered or left the
/// store (adding a present triple or removing an absent one changes nothing and is not listed).
/// Both lists are sorted in SPO id order.
struct ChangeEvent {
  Revision revision = 0;
  std::vector<Triple> added;
  std::vector<Triple> removed;
  /// Dictionary size before the commit: ids >= this were new in it.
  std::size_t firstNewTerm = 0;
  /// The prefix declarations after the commit, when the commit changed them; else null.
  const PrefixMap* prefixes = nullptr;
};

}  // namespace ontoplan::kb
