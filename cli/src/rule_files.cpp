#include "rule_files.hpp"

#include "ontoplan/rules/parser.hpp"

namespace ontoplan::cli {

rules::RuleSet loadRuleFiles(const std::vector<std::string>& files) {
  rules::RuleSet all;
  all.prefixes = kb::PrefixMap::withStandardPrefixes();
  for (const auto& f : files) {
    auto rs = rules::parseRuleFile(f);
    all.rules.insert(all.rules.end(), rs.rules.begin(), rs.rules.end());
    all.files.insert(all.files.end(), rs.files.begin(), rs.files.end());
  }
  return all;
}

}  // namespace ontoplan::cli
