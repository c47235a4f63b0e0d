#include "checker.hpp"

#include <set>

#include "ontoplan/rules/java_regex.hpp"
#include "ontoplan/rules/strata.hpp"

namespace ontoplan::rules {

namespace {

base::Diagnostic at(const SourcePos& pos, std::string message) {
  return {pos.file, pos.line, pos.column, std::move(message)};
}

std::string arityText(const BuiltinSignature& s) {
  if (s.maxArgs < 0) return "at least " + std::to_string(s.minArgs);
  if (s.minArgs == s.maxArgs) return std::to_string(s.minArgs);
  return std::to_string(s.minArgs) + " to " + std::to_string(s.maxArgs);
}

void checkRule(const Rule& r, const BuiltinCatalog& builtins,
               std::vector<base::Diagnostic>& errors) {
  std::set<std::string> bound;
  struct Pending {
    const Clause* clause;
    const BuiltinSignature* sig;
  };
  std::vector<Pending> pending;
  for (const auto& c : r.body) {
    if (c.kind == Clause::Kind::Triple) {
      for (const RuleTerm* t : {&c.s, &c.p, &c.o})
        if (t->isVariable) bound.insert(t->var);
      continue;
    }
    const BuiltinSignature* sig = builtins.find(c.builtin);
    if (!sig) {
      auto reason = refusedBuiltinReason(c.builtin);
      errors.push_back(at(c.pos, reason.empty() ? "unknown builtin '" + c.builtin + "'"
                                                : "Jena's builtin " + c.builtin +
                                                      " is refused: " + std::string(reason)));
      continue;
    }
    int n = static_cast<int>(c.args.size());
    if (n < sig->minArgs || (sig->maxArgs >= 0 && n > sig->maxArgs)) {
      errors.push_back(at(c.pos, c.builtin + " takes " + arityText(*sig) + " argument" +
                                     (sig->maxArgs == 1 ? "" : "s") + ", got " +
                                     std::to_string(n)));
      continue;
    }
    if (sig->role == BuiltinRole::Regex && !c.args[1].isVariable) {
      try {
        JavaRegex(c.args[1].constant.value);
      } catch (const RegexError& e) {
        errors.push_back(at(c.args[1].pos, "invalid regular expression (at character " +
                                               std::to_string(e.offset()) +
                                               " of the pattern): " + e.what()));
      }
    }
    pending.push_back({&c, sig});
  }
  // Builtins bind their outputs once their inputs are bound, in any order.
  auto isBound = [&](const RuleTerm& t) { return !t.isVariable || bound.count(t.var); };
  bool progress = true;
  while (progress && !pending.empty()) {
    progress = false;
    for (auto it = pending.begin(); it != pending.end();) {
      const Clause& c = *it->clause;
      const auto& args = c.args;
      std::size_t firstOut = args.size(), lastOut = args.size();  // [firstOut, lastOut)
      switch (it->sig->role) {
        case BuiltinRole::Function:
          firstOut = args.size() - 1;
          break;
        case BuiltinRole::Skolem:
          firstOut = 0;
          lastOut = 1;
          break;
        case BuiltinRole::Regex:
        case BuiltinRole::Decompose:
          firstOut = 2;
          break;
        default:
          break;
      }
      bool ready = true;
      if (it->sig->role != BuiltinRole::Negation && it->sig->role != BuiltinRole::Bound)
        for (std::size_t i = 0; i < args.size(); ++i) {
          bool output = i >= firstOut && i < lastOut;
          if (!output && !isBound(args[i])) ready = false;
        }
      if (!ready) {
        ++it;
        continue;
      }
      for (std::size_t i = firstOut; i < lastOut && i < args.size(); ++i)
        if (args[i].isVariable) bound.insert(args[i].var);
      it = pending.erase(it);
      progress = true;
    }
  }
  for (const auto& p : pending) {
    for (const auto& a : p.clause->args)
      if (!isBound(a)) {
        errors.push_back(at(a.pos, "variable ?" + a.var + " is used by " + p.clause->builtin +
                                       " but no clause of the body binds it"));
        break;
      }
  }
  for (const auto& c : r.head) {
    if (c.kind == Clause::Kind::Builtin) {
      auto reason = refusedBuiltinReason(c.builtin);
      errors.push_back(
          at(c.pos, reason.empty()
                        ? "builtin " + c.builtin + " in the head of " + r.label() +
                              ": heads hold triple patterns, print, table and "
                              "tableAll only"
                        : "Jena's builtin " + c.builtin + " is refused: " + std::string(reason)));
      continue;
    }
    for (const RuleTerm* t : {&c.s, &c.p, &c.o})
      if (t->isVariable && !bound.count(t->var))
        errors.push_back(at(t->pos, "unbound head variable ?" + t->var + " in " + r.label()));
  }
}

}  // namespace

void checkRules(const RuleSet& rules, const BuiltinCatalog& builtins,
                std::vector<base::Diagnostic>& errors) {
  for (const auto& r : rules.rules) checkRule(r, builtins, errors);
  auto strata = stratify(rules);
  if (strata.cycleThroughRule) {
    const Rule& r = rules.rules[*strata.cycleThroughRule];
    SourcePos pos = r.pos;
    std::string what = "noValue";
    for (const auto& c : r.body)
      if (c.kind == Clause::Kind::Builtin && readsBeyondItsArguments(c)) {
        pos = c.pos;
        what = c.builtin;
      }
    errors.push_back(at(pos, "negation is not stratifiable: the " + what + " of " + r.label() +
                                 " depends on its own conclusions"));
  }
}

}  // namespace ontoplan::rules
