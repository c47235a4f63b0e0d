#pragma once
// The rule sets a rule file names instead of a path, as Jena's `@include <RDFS>.` does.
#include <optional>
#include <string>
#include <string_view>

namespace ontoplan::rules {

/// A built-in rule set: its canonical name ("RDFS", "OWL") and its text (rules/std/).
struct StandardRuleSet {
  std::string name;
  std::string_view text;
};

/// The set an `@include` names: RDFS, OWL, OWLMicro or OWLMini in any case (the three OWL names
/// read one set, rules/std/jena_owl.rules); empty for anything else.
std::optional<StandardRuleSet> standardRuleSet(std::string_view includeName);

}  // namespace ontoplan::rules
