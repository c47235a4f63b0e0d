#pragma once
// Several rule files read as one rule set (the commands that reason take --rules repeatedly).
#include <string>
#include <vector>

#include "ontoplan/rules/ast.hpp"

namespace ontoplan::cli {

/// The rules of every file, in order, with the standard prefixes; throws base::InputError.
rules::RuleSet loadRuleFiles(const std::vector<std::string>& files);

}  // namespace ontoplan::cli
