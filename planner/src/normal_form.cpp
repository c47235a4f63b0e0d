#include "normal_form.hpp"

namespace ontoplan::planner::detail {

using pddl::Comparison;
using pddl::Condition;
using pddl::Effect;
using pddl::TimeSpec;

namespace {

constexpr std::size_t kMaxDisjuncts = 256;

Comparison negate(Comparison op) {
  switch (op) {
    case Comparison::Less:
      return Comparison::GreaterEqual;
    case Comparison::LessEqual:
      return Comparison::Greater;
    case Comparison::GreaterEqual:
      return Comparison::Less;
    case Comparison::Greater:
      return Comparison::LessEqual;
    case Comparison::Equal:
      break;
  }
  return Comparison::Equal;
}

}  // namespace

pddl::Term substitute(pddl::Term t, const Substitution& s) {
  if (t.isVariable) {
    auto it = s.find(t.name);
    if (it != s.end()) {
      t.isVariable = false;
      t.name = it->second;
    }
  }
  return t;
}

pddl::Atom substitute(pddl::Atom a, const Substitution& s) {
  for (auto& t : a.args) t = substitute(t, s);
  return a;
}

pddl::Expr substitute(pddl::Expr e, const Substitution& s) {
  if (e.kind == pddl::Expr::Kind::Fluent) e.fluent = substitute(e.fluent, s);
  for (auto& c : e.args) c = substitute(c, s);
  return e;
}

void NormalForm::forEachBinding(const std::vector<pddl::TypedName>& vars, const Substitution& s,
                                const std::function<void(const Substitution&)>& fn) const {
  auto domains = objectsOf_(vars);
  Substitution cur = s;
  std::function<void(std::size_t)> rec = [&](std::size_t k) {
    if (k == vars.size()) return fn(cur);
    for (const auto& o : domains[k]) {
      cur[vars[k].name] = o;
      rec(k + 1);
    }
    cur.erase(vars[k].name);
  };
  rec(0);
}

std::vector<Clause> NormalForm::conjunction(std::vector<std::vector<Clause>> parts,
                                            const pddl::SourcePos& pos) const {
  std::vector<Clause> acc{{}};
  for (auto& part : parts) {
    std::vector<Clause> next;
    for (const auto& a : acc)
      for (const auto& b : part) {
        if (next.size() >= kMaxDisjuncts)
          throw UnsupportedFeature(pos,
                                   "condition has more than 256 alternatives in "
                                   "disjunctive normal form; the planner does not split it");
        Clause c = a;
        c.insert(c.end(), b.begin(), b.end());
        next.push_back(std::move(c));
      }
    acc = std::move(next);
  }
  return acc;
}

std::vector<Clause> NormalForm::dnf(const Condition& c, TimeSpec time, bool negated,
                                    const Substitution& s) const {
  auto disjunction = [&](std::vector<std::vector<Clause>> parts) {
    std::vector<Clause> out;
    for (auto& p : parts)
      for (auto& cl : p) {
        if (out.size() >= kMaxDisjuncts)
          throw UnsupportedFeature(c.pos,
                                   "condition has more than 256 alternatives in "
                                   "disjunctive normal form; the planner does not split it");
        out.push_back(std::move(cl));
      }
    return out;
  };
  auto literal = [&](Literal::Kind kind) {
    Literal l;
    l.kind = kind;
    l.positive = !negated;
    l.time = time;
    l.pos = c.pos;
    return l;
  };
  auto combine = [&](bool conjunctive, std::vector<std::vector<Clause>> parts) {
    return conjunctive ? conjunction(std::move(parts), c.pos) : disjunction(std::move(parts));
  };
  switch (c.kind) {
    case Condition::Kind::And:
    case Condition::Kind::Or: {
      std::vector<std::vector<Clause>> parts;
      for (const auto& ch : c.children) parts.push_back(dnf(ch, time, negated, s));
      return combine((c.kind == Condition::Kind::And) != negated, std::move(parts));
    }
    case Condition::Kind::Not:
      return dnf(c.children.at(0), time, !negated, s);
    case Condition::Kind::Imply: {
      // a -> b is (not a) or b; its negation is a and (not b).
      std::vector<std::vector<Clause>> parts{dnf(c.children.at(0), time, !negated, s),
                                             dnf(c.children.at(1), time, negated, s)};
      return combine(negated, std::move(parts));
    }
    case Condition::Kind::Exists:
    case Condition::Kind::Forall: {
      std::vector<std::vector<Clause>> parts;
      forEachBinding(c.variables, s, [&](const Substitution& inner) {
        parts.push_back(dnf(c.children.at(0), time, negated, inner));
      });
      return combine((c.kind == Condition::Kind::Forall) != negated, std::move(parts));
    }
    case Condition::Kind::Timed:
      return dnf(c.children.at(0), c.time, negated, s);
    case Condition::Kind::Atom: {
      Literal l = literal(Literal::Kind::Atom);
      l.atom = substitute(c.atom, s);
      return {{l}};
    }
    case Condition::Kind::Equal: {
      Literal l = literal(Literal::Kind::Equal);
      l.left = substitute(c.left, s);
      l.right = substitute(c.right, s);
      return {{l}};
    }
    case Condition::Kind::Compare: {
      Literal l = literal(Literal::Kind::Compare);
      l.positive = true;  // a negated comparison is the opposite comparison
      for (const auto& e : c.operands) l.operands.push_back(substitute(e, s));
      if (!negated || c.op != Comparison::Equal) {
        l.op = negated ? negate(c.op) : c.op;
        return {{l}};
      }
      Literal lo = l, hi = l;  // not (a = b): a < b or a > b
      lo.op = Comparison::Less;
      hi.op = Comparison::Greater;
      return {{lo}, {hi}};
    }
  }
  return {{}};
}

void NormalForm::flatten(const Effect& e, TimeSpec time, const Substitution& s,
                         std::vector<FlatEffect>& out) const {
  switch (e.kind) {
    case Effect::Kind::And:
      for (const auto& ch : e.children) flatten(ch, time, s, out);
      return;
    case Effect::Kind::Forall:
      forEachBinding(e.variables, s, [&](const Substitution& inner) {
        flatten(e.children.at(0), time, inner, out);
      });
      return;
    case Effect::Kind::When:
      throw UnsupportedFeature(e.pos,
                               "conditional effects (when) are not supported by the planner");
    case Effect::Kind::Timed:
      flatten(e.children.at(0), e.time, s, out);
      return;
    default: {
      FlatEffect f;
      f.kind = e.kind;
      f.time = time;
      f.atom = substitute(e.atom, s);
      if (e.kind != Effect::Kind::Add && e.kind != Effect::Kind::Delete)
        f.value = substitute(e.value, s);
      f.pos = e.pos;
      out.push_back(std::move(f));
    }
  }
}

}  // namespace ontoplan::planner::detail
