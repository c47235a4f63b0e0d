#pragma once
// Semantic checks of resolved rules (internal to rules/).
#include <vector>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/rules/ast.hpp"
#include "ontoplan/rules/builtin_catalog.hpp"

namespace ontoplan::rules {

/// Appends an error for every unknown builtin, wrong arity, builtin in a head, variable a test
/// needs but nothing binds, unbound head variable, and negation that is not stratifiable.
void checkRules(const RuleSet& rules, const BuiltinCatalog& builtins,
                std::vector<base::Diagnostic>& errors);

}  // namespace ontoplan::rules
