#pragma once
// How terms are shown to people: CURIEs where a prefix fits, N-Triples otherwise.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ontoplan/kb/store.hpp"

namespace ontoplan::cli {

/// ex:pillar1 for IRIs with a declared prefix, plain numbers for numeric literals, and the
/// N-Triples form for everything else.
std::string displayTerm(const kb::Store& store, kb::TermId id);

/// The same for a term held by value (a query's result may hold terms the store has not);
/// an empty cell (unbound) shows as nothing.
std::string displayTerm(const kb::Store& store, const std::optional<kb::Term>& term);

/// displayTerm of each id of a result row.
std::vector<std::string> displayRow(const kb::Store& store, std::span<const kb::TermId> row);

}  // namespace ontoplan::cli
