#pragma once
// Registers Jena's builtins beyond arithmetic and comparison (internal to reasoner/).
#include <functional>

#include "ontoplan/reasoner/builtins.hpp"

namespace ontoplan::reasoner {

/// Calls `add` with the signature (from `catalog`) and function of each: addOne, strlen, now,
/// isDType, notDType, isFunctor, notFunctor, print, the list builtins, countLiteralValues and
/// the functor builders of builtin_catalog.hpp.
void addJenaBuiltins(const rules::BuiltinCatalog& catalog,
                     const std::function<void(rules::BuiltinSignature, BuiltinFn)>& add);

}  // namespace ontoplan::reasoner
