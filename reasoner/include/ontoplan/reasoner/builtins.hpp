#pragma once
// Builtin implementations and the C++ API to register more.
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "ontoplan/kb/dictionary.hpp"
#include "ontoplan/kb/query.hpp"
#include "ontoplan/kb/term.hpp"
#include "ontoplan/kb/triple.hpp"
#include "ontoplan/rules/builtin_catalog.hpp"

namespace ontoplan::reasoner {

/// The intermediate numbers of one rule evaluation, kept out of the dictionary. A numeric
/// builtin's result gets a scratch id that later numeric builtins read by value; it is interned
/// only when it reaches a head, a triple pattern or a builtin that reads terms. Geometry rules
/// compute a dozen intermediates per match (dx, dx*dx, ...): interning each would cost a
/// formatted string and a hash lookup. Also caches the numeric values of dictionary literals.
class NumberScratch {
 public:
  static constexpr kb::TermId kBase = 0xC0000000u;  // dictionary ids stay below
  static bool isScratch(kb::TermId id) { return id >= kBase && id < kb::kAny; }

  kb::TermId add(const kb::Number& n);
  std::size_t mark() const { return values_.size(); }
  void release(std::size_t mark) { values_.resize(mark); }
  /// The number of a scratch id or of a numeric literal; empty for other terms.
  std::optional<kb::Number> number(const kb::Dictionary& dict, kb::TermId id);
  /// The dictionary id of a scratch value (interned), or `id` itself.
  kb::TermId intern(kb::Dictionary& dict, kb::TermId id) const;
  /// The dictionary id of a scratch value if the dictionary has it (kNoTerm if not), or `id`.
  kb::TermId find(const kb::Dictionary& dict, kb::TermId id) const;

 private:
  // A direct-mapped cache of parsed literals (a rule reads the same coordinates many times).
  struct Cached {
    kb::TermId id = kb::kNoTerm;
    bool isNumber = false;
    kb::Number value;
  };
  static constexpr std::size_t kCacheSize = 4096;
  std::vector<kb::Number> values_;
  std::vector<Cached> cache_;
};

/// What a builtin sees of one call: the dictionary (to read values and intern results) and its
/// arguments as ids; an unbound output argument holds kb::kAny and the builtin writes its
/// result there. Returning false rejects the current binding. A builtin registered as numeric
/// reads arguments with number() and writes with outputNumber() only, and may then see scratch
/// ids; any other builtin sees dictionary ids only.
/// The facts a builtin that reads the graph sees (declared with `readsGraph`: the list
/// builtins, countLiteralValues).
class FactSource {
 public:
  virtual ~FactSource() = default;
  /// Calls `fn` for each fact that matches `q` until it returns false.
  virtual void match(const kb::TriplePattern& q,
                     const std::function<bool(const kb::Triple&)>& fn) const = 0;
};

struct BuiltinCall {
  kb::Dictionary& dict;
  std::span<kb::TermId> args;
  NumberScratch* scratch = nullptr;
  const FactSource* facts = nullptr;

  std::optional<kb::Number> number(std::size_t i) const;
  /// Writes `n` to output argument i, or checks it equals (by value) the bound argument.
  bool outputNumber(std::size_t i, const kb::Number& n);
  /// Writes term `value` to output argument i, or checks it equals the bound argument (the
  /// same term, or numbers of equal value).
  bool outputTerm(std::size_t i, kb::TermId value);
};
using BuiltinFn = std::function<bool(BuiltinCall&)>;

/// Interns a number as a literal of its kind (xsd:integer, xsd:decimal or xsd:double).
kb::TermId internNumber(kb::Dictionary& dict, const kb::Number& n);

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
  /// Whether the builtin reads and writes numbers only through BuiltinCall::number and
  /// outputNumber (the standard arithmetic, math and comparisons).
  bool isNumeric(std::string_view name) const { return numeric_.count(std::string(name)) > 0; }
  const rules::BuiltinCatalog& catalog() const { return catalog_; }

 private:
  rules::BuiltinCatalog catalog_;
  std::map<std::string, BuiltinFn, std::less<>> fns_;
  std::set<std::string> numeric_;
};

}  // namespace ontoplan::reasoner
