#include "compiled_rule.hpp"

#include <map>
#include <set>

#include "ontoplan/rules/strata.hpp"

namespace ontoplan::reasoner::detail {

namespace {

struct Compiler {
  kb::Store& store;
  CompiledRule& out;
  std::map<std::string, std::uint32_t> vars;

  Slot slot(const rules::RuleTerm& t) {
    Slot s;
    if (t.isVariable) {
      s.isVar = true;
      auto [it, fresh] = vars.emplace(t.var, static_cast<std::uint32_t>(vars.size()));
      if (fresh) out.varNames.push_back(t.var);
      s.var = it->second;
    } else {
      s.id = store.intern(t.constant);
    }
    return s;
  }
};

std::vector<std::uint32_t> varsOf(const Atom& a) {
  std::vector<std::uint32_t> v;
  for (const Slot* s : {&a.s, &a.p, &a.o})
    if (s->isVar) v.push_back(s->var);
  return v;
}

// Which arguments a builtin needs bound before it runs, and which it binds.
void builtinIo(const Builtin& b, std::vector<std::uint32_t>& in, std::vector<std::uint32_t>& out,
               const std::set<std::uint32_t>& atomVars) {
  std::size_t first = b.args.size(), last = b.args.size();
  switch (b.role) {
    case rules::BuiltinRole::Function:
      first = b.args.size() - 1;
      break;
    case rules::BuiltinRole::Skolem:
      first = 0;
      last = 1;
      break;
    case rules::BuiltinRole::Regex:
    case rules::BuiltinRole::Decompose:
      first = 2;
      break;
    default:
      break;
  }
  for (std::size_t i = 0; i < b.args.size(); ++i) {
    if (!b.args[i].isVar) continue;
    bool output = i >= first && i < last;
    if (b.role == rules::BuiltinRole::Negation || b.role == rules::BuiltinRole::Bound) {
      // Variables bound elsewhere in the body must be bound first; the others are wildcards.
      if (atomVars.count(b.args[i].var)) in.push_back(b.args[i].var);
      continue;
    }
    (output ? out : in).push_back(b.args[i].var);
  }
}

std::vector<Step> planFrom(const CompiledRule& r, std::size_t first, const kb::Store& store) {
  std::set<std::uint32_t> atomVars;
  for (const auto& a : r.body)
    for (auto v : varsOf(a)) atomVars.insert(v);
  std::vector<bool> bound(r.vars, false);
  std::vector<bool> usedAtom(r.body.size(), false), usedBuiltin(r.builtins.size(), false);
  std::vector<Step> plan;
  // A builtin runs as soon as its inputs are bound, so that tests prune early; except those
  // that make terms (makeSkolem, string functions), which wait until every atom is joined
  // unless an atom needs their result: a term made for a match that a later test rejects is a
  // wasted dictionary entry.
  auto makesTerms = [&](const Builtin& b) {
    return b.role == rules::BuiltinRole::Skolem ||
           (b.role == rules::BuiltinRole::Function && !b.numeric);
  };
  bool allAtoms = false;
  auto placeBuiltins = [&] {
    bool progress = true;
    while (progress) {
      progress = false;
      for (std::size_t i = 0; i < r.builtins.size(); ++i) {
        if (usedBuiltin[i]) continue;
        std::vector<std::uint32_t> in, out;
        builtinIo(r.builtins[i], in, out, atomVars);
        if (!allAtoms && makesTerms(r.builtins[i]) &&
            std::none_of(out.begin(), out.end(), [&](auto v) { return atomVars.count(v) > 0; }))
          continue;
        bool ready = true;
        for (auto v : in) ready = ready && bound[v];
        if (!ready) continue;
        usedBuiltin[i] = true;
        plan.push_back({false, i});
        for (auto v : out) bound[v] = true;
        progress = true;
      }
    }
  };
  auto take = [&](std::size_t i) {
    usedAtom[i] = true;
    plan.push_back({true, i});
    for (auto v : varsOf(r.body[i])) bound[v] = true;
    placeBuiltins();
  };
  placeBuiltins();
  if (first < r.body.size()) take(first);
  while (true) {
    // Next: the atom with the most bound positions, then the smallest estimate.
    std::size_t best = r.body.size();
    int bestBound = -1;
    double bestSize = 0;
    for (std::size_t i = 0; i < r.body.size(); ++i) {
      if (usedAtom[i]) continue;
      const Atom& a = r.body[i];
      int b = 0;
      kb::TriplePattern q;
      auto at = [&](const Slot& s, kb::TermId& pos) {
        if (!s.isVar) {
          ++b;
          pos = s.id;
        } else if (bound[s.var]) {
          ++b;
        }
      };
      at(a.s, q.s);
      at(a.p, q.p);
      at(a.o, q.o);
      double size = static_cast<double>(store.estimate(q));
      if (b > bestBound || (b == bestBound && size < bestSize)) {
        best = i;
        bestBound = b;
        bestSize = size;
      }
    }
    if (best == r.body.size()) break;
    take(best);
  }
  allAtoms = true;
  placeBuiltins();
  return plan;
}

}  // namespace

std::vector<CompiledRule> compileRules(const rules::RuleSet& rules, kb::Store& store,
                                       const BuiltinRegistry& builtins) {
  auto strata = rules::stratify(rules);
  std::vector<CompiledRule> out;
  for (std::size_t ri = 0; ri < rules.rules.size(); ++ri) {
    const auto& r = rules.rules[ri];
    CompiledRule c;
    c.name = r.name.empty() ? r.label() : r.name;
    c.ruleIndex = ri;
    c.stratum = strata.stratumOfRule.empty() ? 0 : strata.stratumOfRule[ri];
    Compiler comp{store, c, {}};
    for (const auto& cl : r.body) {
      if (cl.kind == rules::Clause::Kind::Triple) {
        c.body.push_back({comp.slot(cl.s), comp.slot(cl.p), comp.slot(cl.o)});
        continue;
      }
      Builtin b;
      b.name = cl.builtin;
      const auto* sig = builtins.catalog().find(cl.builtin);
      b.role = sig ? sig->role : rules::BuiltinRole::Test;
      b.fn = builtins.find(cl.builtin);
      b.numeric =
          builtins.isNumeric(cl.builtin) && store.dictionary().size() < NumberScratch::kBase;
      for (const auto& a : cl.args) b.args.push_back(comp.slot(a));
      if (b.role == rules::BuiltinRole::Negation) c.hasNegation = true;
      if (sig && sig->readsGraph) c.readsGraph = true;
      c.builtins.push_back(std::move(b));
    }
    for (const auto& cl : r.head)
      if (cl.kind == rules::Clause::Kind::Triple)
        c.head.push_back({comp.slot(cl.s), comp.slot(cl.p), comp.slot(cl.o)});
    c.vars = static_cast<std::uint32_t>(comp.vars.size());
    std::vector<bool> reported(c.vars, false);
    for (const auto* atoms : {&c.body, &c.head})
      for (const auto& a : *atoms)
        for (const auto* slot : {&a.s, &a.p, &a.o})
          if (slot->isVar) reported[slot->var] = true;
    for (std::uint32_t v = 0; v < c.vars; ++v)
      if (reported[v]) c.reportedVars.push_back(v);
    std::vector<bool> notLiteral(c.vars, false), isIri(c.vars, false);
    for (const auto& a : c.body) {
      if (a.s.isVar) notLiteral[a.s.var] = true;
      if (a.p.isVar) notLiteral[a.p.var] = isIri[a.p.var] = true;
    }
    for (const auto& h : c.head) {
      bool sOk = h.s.isVar ? notLiteral[h.s.var]
                           : store.dictionary().kind(h.s.id) != kb::TermKind::Literal;
      bool pOk = h.p.isVar ? isIri[h.p.var] : store.dictionary().kind(h.p.id) == kb::TermKind::Iri;
      c.headChecked.push_back(!(sOk && pOk));
    }
    c.atomVar.assign(c.vars, false);
    for (const auto& a : c.body)
      for (const auto* slot : {&a.s, &a.p, &a.o})
        if (slot->isVar) c.atomVar[slot->var] = true;
    for (std::size_t i = 0; i < c.body.size(); ++i) c.plans.push_back(planFrom(c, i, store));
    c.plans.push_back(planFrom(c, c.body.size(), store));  // naive
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace ontoplan::reasoner::detail
