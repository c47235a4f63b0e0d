#pragma once
// How terms are shown to people: CURIEs where a prefix fits, N-Triples otherwise.
#include <string>

#include "ontoplan/kb/store.hpp"

namespace ontoplan::cli {

/// ex:pillar1 for IRIs with a declared prefix, plain numbers for numeric literals, and the
/// N-Triples form for everything else.
std::string displayTerm(const kb::Store& store, kb::TermId id);

}  // namespace ontoplan::cli
