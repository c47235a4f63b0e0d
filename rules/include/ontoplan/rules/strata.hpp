#pragma once
// Stratification of rules with negation (noValue).
#include <optional>
#include <string>
#include <vector>

#include "ontoplan/rules/ast.hpp"

namespace ontoplan::rules {

/// The stratum of each rule (same order as the rule set): a rule runs after every rule whose
/// conclusions it negates. A variable predicate in a head may produce any predicate, and one in
/// a body or noValue reads every predicate.
struct Stratification {
  std::vector<int> stratumOfRule;
  int strata = 1;
  /// Set when negation is not stratifiable: the index of a rule whose noValue depends on itself.
  std::optional<std::size_t> cycleThroughRule;
};

Stratification stratify(const RuleSet& rules);

/// Whether a body clause reads facts its arguments do not name (noValue, the list builtins,
/// countLiteralValues): the rule then runs after every rule that may produce them.
bool readsBeyondItsArguments(const Clause& c);

}  // namespace ontoplan::rules
