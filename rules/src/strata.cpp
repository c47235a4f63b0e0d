#include "ontoplan/rules/strata.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace ontoplan::rules {

Stratification stratify(const RuleSet& rules) {
  // Predicates by IRI; "" stands for a variable predicate (any predicate).
  std::map<std::string, int> level;
  auto predOf = [](const RuleTerm& p) { return p.isVariable ? std::string() : p.constant.value; };
  for (const auto& r : rules.rules) {
    for (const auto& c : r.head)
      if (c.kind == Clause::Kind::Triple) level[predOf(c.p)] = 0;
    for (const auto& c : r.body) {
      if (c.kind == Clause::Kind::Triple) level[predOf(c.p)] = 0;
      if (c.kind == Clause::Kind::Builtin && c.builtin == "noValue" && c.args.size() >= 2)
        level[predOf(c.args[1])] = 0;
    }
  }
  level[""] = 0;
  // The level a body read of predicate q needs: q's own, and that of any variable-head rule.
  auto readLevel = [&](const std::string& q) {
    if (q.empty()) {
      int m = 0;
      for (const auto& [k, v] : level) m = std::max(m, v);
      return m;
    }
    return std::max(level[q], level[""]);
  };
  Stratification out;
  const int limit = static_cast<int>(level.size()) + 1;
  bool changed = true;
  std::vector<int> ruleLevel(rules.rules.size(), 0);
  while (changed) {
    changed = false;
    for (std::size_t i = 0; i < rules.rules.size(); ++i) {
      const auto& r = rules.rules[i];
      int need = 0;
      for (const auto& c : r.body) {
        if (c.kind == Clause::Kind::Triple) need = std::max(need, readLevel(predOf(c.p)));
        if (c.kind == Clause::Kind::Builtin && c.builtin == "noValue" && c.args.size() >= 2)
          need = std::max(need, readLevel(predOf(c.args[1])) + 1);
      }
      ruleLevel[i] = need;
      for (const auto& c : r.head) {
        if (c.kind != Clause::Kind::Triple) continue;
        auto h = predOf(c.p);
        if (h.empty()) {  // may write any predicate
          for (auto& [k, v] : level)
            if (v < need) {
              v = need;
              changed = true;
            }
        } else if (level[h] < need) {
          level[h] = need;
          changed = true;
        }
      }
      if (need > limit) {
        out.cycleThroughRule = i;
        return out;
      }
    }
  }
  out.stratumOfRule = ruleLevel;
  out.strata = 1 + (ruleLevel.empty() ? 0 : *std::max_element(ruleLevel.begin(), ruleLevel.end()));
  return out;
}

}  // namespace ontoplan::rules
