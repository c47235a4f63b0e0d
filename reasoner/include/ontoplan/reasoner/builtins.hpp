#pragma once
// Builtin implementations and the C++ API to register more.
#include <functional>
#include <map>
#include <span>
#include <string>
#include <string_view>

#include "ontoplan/kb/dictionary.hpp"
#include "ontoplan/rules/builtin_catalog.hpp"

namespace ontoplan::reasoner {

/// What a builtin sees of one call: the dictionary (to read values and intern results) and its
/// arguments as ids; an unbound output argument holds kb::kAny and the builtin writes its
/// result there. Returning false rejects the current binding.
struct BuiltinCall {
  kb::Dictionary& dict;
  std::span<kb::TermId> args;
};
using BuiltinFn = std::function<bool(BuiltinCall&)>;

/// Builtins by name: Jena's (equal, notEqual, lessThan, greaterThan, le, ge, sum, difference,
/// product, quotient, min, max, absolute, makeSkolem, isLiteral, notLiteral, isBNode, bound,
/// unbound, strConcat, uriConcat, regex; noValue is evaluated by the reasoner itself), math for
/// geometry (sqrt, sin, cos, atan2, pi), and whatever is registered:
///   registry.add({"double", 2, 2, BuiltinRole::Function}, [](BuiltinCall& c) { ... });
class BuiltinRegistry {
 public:
  static BuiltinRegistry standard();
  void add(rules::BuiltinSignature sig, BuiltinFn fn);
  const BuiltinFn* find(std::string_view name) const;
  const rules::BuiltinCatalog& catalog() const { return catalog_; }

 private:
  rules::BuiltinCatalog catalog_;
  std::map<std::string, BuiltinFn, std::less<>> fns_;
};

}  // namespace ontoplan::reasoner
