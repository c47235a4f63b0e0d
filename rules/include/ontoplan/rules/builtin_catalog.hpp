#pragma once
// The builtins a rule may call: names, arities and how they use their arguments.
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace ontoplan::rules {

/// How a builtin takes part in evaluation.
enum class BuiltinRole {
  Test,       // holds or not for bound arguments: lessThan(?a, ?b)
  Function,   // its last argument is the result, bound by the call if unbound: sum(?a, ?b, ?c)
  Skolem,     // its first argument is the result: makeSkolem(?n, ?a, ?b)
  Regex,      // regex(?text, 'pattern', ?group1...): test, binding the groups if given
  Negation,   // noValue(?s, ?p [, ?o]): holds when no matching triple exists (stratified)
  Bound,      // bound(?x...) / unbound(?x...): about binding itself, never needs ?x bound
  Decompose,  // @functor(?f, "name", ?a...): ?f and the name read, the rest bound or checked
};

/// The builtins the reader writes for functor values (names no rule file can spell):
/// `@functor(?f, "name", ?a...)` takes the functor literal ?f apart (a test that binds its
/// arguments), `@makeFunctor("name", ?a..., ?f)` builds one.
inline constexpr std::string_view kFunctorMatch = "@functor";
inline constexpr std::string_view kFunctorMake = "@makeFunctor";

struct BuiltinSignature {
  std::string name;
  int minArgs = 0;
  int maxArgs = 0;  // -1: any number
  BuiltinRole role = BuiltinRole::Test;
  /// Reads facts beyond its arguments (the list builtins read rdf:first/rdf:rest): stratified
  /// like negation, and a change re-runs the closure.
  bool readsGraph = false;
};

/// Why a Jena builtin that ontoplan does not run is refused (empty for other names).
std::string_view refusedBuiltinReason(std::string_view name);

/// The builtins known to the checker. The standard set holds Jena's names and meanings plus
/// the math the geometry rules need; the reasoner adds what C++ code registers.
class BuiltinCatalog {
 public:
  static const BuiltinCatalog& standard();
  void declare(BuiltinSignature sig) { sigs_[sig.name] = std::move(sig); }
  const BuiltinSignature* find(std::string_view name) const;
  const std::map<std::string, BuiltinSignature, std::less<>>& all() const { return sigs_; }

 private:
  std::map<std::string, BuiltinSignature, std::less<>> sigs_;
};

}  // namespace ontoplan::rules
