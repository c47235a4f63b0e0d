#pragma once
// SPARQL's builtin functions (internal to sparql/): functions.cpp.
#include "evaluator.hpp"

namespace ontoplan::sparql::detail {

/// Evaluates a builtin or IRI function call (everything but the operators).
Value callFunction(Evaluator& ev, const Expr& e, const Row& row);

}  // namespace ontoplan::sparql::detail
