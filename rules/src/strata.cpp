#include "ontoplan/rules/strata.hpp"

#include <algorithm>
#include <map>

#include "ontoplan/kb/vocabulary.hpp"

namespace ontoplan::rules {

namespace {

// What a clause reads or writes, as finely as the rule text tells: a predicate, and for
// rdf:type with a constant class the class too (so that "is a Pillar" and "is an
// InspectionGoal" are different relations, as unary predicates are in Datalog). An empty
// predicate stands for any predicate, an empty class for any class.
struct Key {
  std::string predicate, cls;
  auto operator<=>(const Key&) const = default;
  bool isType() const { return predicate == kb::vocab::kRdfType; }
  // Whether a write of this key may produce a fact of `other`.
  bool covers(const Key& other) const {
    if (predicate.empty()) return true;
    if (predicate != other.predicate) return false;
    return cls.empty() || cls == other.cls;
  }
};

Key keyOf(const RuleTerm& p, const RuleTerm* o) {
  if (p.isVariable) return {};
  Key k{p.constant.value, {}};
  if (k.isType() && o && !o->isVariable) k.cls = o->constant.value;
  return k;
}

bool isListBuiltin(const std::string& name) {
  return name == "listContains" || name == "listNotContains" || name == "listEqual" ||
         name == "listNotEqual" || name == "listLength" || name == "listEntry";
}

// What a builtin reads beyond its arguments, to be settled before it runs: noValue's pattern,
// the list builtins' rdf:first and rdf:rest, countLiteralValues' predicate.
std::vector<Key> negatedKeys(const Clause& c) {
  if (c.kind != Clause::Kind::Builtin) return {};
  if (c.builtin == "noValue" && c.args.size() >= 2)
    return {keyOf(c.args[1], c.args.size() >= 3 ? &c.args[2] : nullptr)};
  if (isListBuiltin(c.builtin))
    return {Key{std::string(kb::vocab::kRdfFirst), {}}, Key{std::string(kb::vocab::kRdfRest), {}}};
  if (c.builtin == "countLiteralValues" && c.args.size() == 3) return {keyOf(c.args[1], nullptr)};
  return {};
}

}  // namespace

bool readsBeyondItsArguments(const Clause& c) {
  return !negatedKeys(c).empty();
}

Stratification stratify(const RuleSet& rules) {
  std::map<Key, int> level;
  for (const auto& r : rules.rules) {
    for (const auto* clauses : {&r.head, &r.body})
      for (const auto& c : *clauses) {
        if (c.kind == Clause::Kind::Triple) level[keyOf(c.p, &c.o)] = 0;
        for (const auto& k : negatedKeys(c)) level[k] = 0;
      }
  }
  // A read of `k` needs every key whose writes may produce facts of k, or that k's reads cover.
  auto readLevel = [&](const Key& k) {
    int m = 0;
    for (const auto& [other, v] : level)
      if (k.covers(other) || other.covers(k)) m = std::max(m, v);
    return m;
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
        if (c.kind == Clause::Kind::Triple) need = std::max(need, readLevel(keyOf(c.p, &c.o)));
        for (const auto& k : negatedKeys(c)) need = std::max(need, readLevel(k) + 1);
      }
      ruleLevel[i] = need;
      for (const auto& c : r.head) {
        if (c.kind != Clause::Kind::Triple) continue;
        Key h = keyOf(c.p, &c.o);
        for (auto& [k, v] : level)
          if (h.covers(k) && v < need) {
            v = need;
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
