#include "ontoplan/rules/builtin_catalog.hpp"

#include "ontoplan/kb/query.hpp"

namespace ontoplan::rules {

const BuiltinCatalog& BuiltinCatalog::standard() {
  static const BuiltinCatalog catalog = [] {
    BuiltinCatalog c;
    using R = BuiltinRole;
    for (const auto& comparison : kb::kNamedComparisons)
      c.declare({std::string(comparison.name), 2, 2, R::Test});
    for (const char* n : {"isLiteral", "notLiteral", "isBNode", "notBNode"})
      c.declare({n, 1, 1, R::Test});
    for (const char* n : {"sum", "difference", "product", "quotient", "min", "max", "atan2"})
      c.declare({n, 3, 3, R::Function});
    for (const char* n : {"absolute", "sqrt", "sin", "cos"}) c.declare({n, 2, 2, R::Function});
    c.declare({"pi", 1, 1, R::Function});
    c.declare({"strConcat", 1, -1, R::Function});
    c.declare({"uriConcat", 1, -1, R::Function});
    c.declare({"makeSkolem", 1, -1, R::Skolem});
    c.declare({"regex", 2, -1, R::Regex});
    c.declare({"noValue", 2, 3, R::Negation});
    c.declare({"bound", 1, -1, R::Bound});
    c.declare({"unbound", 1, -1, R::Bound});
    c.declare({"addOne", 2, 2, R::Function});
    c.declare({"strlen", 2, 2, R::Function});
    c.declare({"now", 1, 1, R::Function});
    for (const char* n : {"isDType", "notDType"}) c.declare({n, 2, 2, R::Test});
    for (const char* n : {"isFunctor", "notFunctor"}) c.declare({n, 1, 1, R::Test});
    c.declare({"print", 0, -1, R::Test});
    // Rewritten by the reader into makeSkolem (resolve.cpp); declared for their arity.
    c.declare({"makeTemp", 1, 1, R::Skolem});
    c.declare({"makeInstance", 3, 4, R::Function});
    for (const char* n : {"listContains", "listNotContains", "listEqual", "listNotEqual"})
      c.declare({n, 2, 2, R::Test, true});
    c.declare({"listLength", 2, 2, R::Function, true});
    c.declare({"listEntry", 3, 3, R::Function, true});
    c.declare({"countLiteralValues", 3, 3, R::Function, true});
    c.declare({std::string(kFunctorMatch), 2, -1, R::Decompose});
    c.declare({std::string(kFunctorMake), 1, -1, R::Function});
    return c;
  }();
  return catalog;
}

std::string_view refusedBuiltinReason(std::string_view name) {
  if (name == "remove" || name == "drop")
    return "deletes facts when a rule fires: ontoplan's derived graph is a function of the "
           "asserted one, the same whatever the order rules fire in; retract the fact instead";
  if (name == "hide") return "hides a predicate from queries: every derived triple is visible here";
  return {};
}

const BuiltinSignature* BuiltinCatalog::find(std::string_view name) const {
  auto it = sigs_.find(name);
  return it == sigs_.end() ? nullptr : &it->second;
}

}  // namespace ontoplan::rules
