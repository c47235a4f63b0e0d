#include "ontoplan/rules/builtin_catalog.hpp"

namespace ontoplan::rules {

const BuiltinCatalog& BuiltinCatalog::standard() {
  static const BuiltinCatalog catalog = [] {
    BuiltinCatalog c;
    using R = BuiltinRole;
    for (const char* n : {"equal", "notEqual", "lessThan", "greaterThan", "le", "ge"})
      c.declare({n, 2, 2, R::Test});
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
    return c;
  }();
  return catalog;
}

const BuiltinSignature* BuiltinCatalog::find(std::string_view name) const {
  auto it = sigs_.find(name);
  return it == sigs_.end() ? nullptr : &it->second;
}

}  // namespace ontoplan::rules
