#pragma once
// The variables in scope of a graph pattern (SPARQL 1.1 section 18.2.1): those of its triples,
// BIND targets, VALUES variables and what sub-selects project (internal to sparql/).
#include <vector>

#include "ontoplan/sparql/ast.hpp"

namespace ontoplan::sparql::detail {

/// Appends each in-scope variable of `p` not yet in `out`, in order of first appearance
/// (blank nodes of the pattern included: they are variables here).
void inScopeVariables(const Pattern& p, std::vector<VarId>& out);

}  // namespace ontoplan::sparql::detail
