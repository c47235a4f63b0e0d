#include "world_state.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ontoplan/pddl/check.hpp"
#include "ontoplan/pddl/writer.hpp"

namespace ontoplan::pddl::detail {

Evaluator::Evaluator(const Domain& d, const Problem& p) : d_(d) {
  auto add = [&](const TypedName& o) {
    auto& t = objectTypes_[o.name];
    for (const auto& x : o.types.empty() ? std::vector<std::string>{"object"} : o.types)
      if (std::find(t.begin(), t.end(), x) == t.end()) t.push_back(x);
  };
  for (const auto& c : d.constants) add(c);
  for (const auto& o : p.objects) add(o);
}

bool Evaluator::hasType(const std::string& object, const std::vector<std::string>& types) const {
  auto it = objectTypes_.find(object);
  if (it == objectTypes_.end()) return false;
  if (types.empty()) return true;
  for (const auto& have : it->second)
    for (const auto& want : types)
      if (isSubtype(d_, have, want)) return true;
  return false;
}

std::vector<std::string> Evaluator::objectsOf(const std::vector<std::string>& types) const {
  std::vector<std::string> out;
  for (const auto& [name, t] : objectTypes_)
    if (hasType(name, types)) out.push_back(name);
  return out;
}

std::string Evaluator::ground(const Atom& a, const Bindings& b) const {
  std::string s = a.name;
  for (const auto& t : a.args) {
    s += ' ';
    if (t.isVariable) {
      auto it = b.find(t.name);
      s += it == b.end() ? "?" + t.name : it->second;
    } else {
      s += t.name;
    }
  }
  return s;
}

template <typename Fn>
bool Evaluator::forEachBinding(const std::vector<TypedName>& vars, std::size_t k, Bindings& b,
                               Fn&& fn) const {
  if (k == vars.size()) return fn();
  for (const auto& o : objectsOf(vars[k].types)) {
    auto saved = b.count(vars[k].name) ? std::optional(b[vars[k].name]) : std::nullopt;
    b[vars[k].name] = o;
    bool go = forEachBinding(vars, k + 1, b, fn);
    if (saved)
      b[vars[k].name] = *saved;
    else
      b.erase(vars[k].name);
    if (!go) return false;
  }
  return true;
}

double Evaluator::value(const Expr& e, const WorldState& s, const Bindings& b, double duration,
                        double totalTime) const {
  switch (e.kind) {
    case Expr::Kind::Number:
      return e.number;
    case Expr::Kind::Duration:
      return duration;
    case Expr::Kind::TotalTime:
      return totalTime;
    case Expr::Kind::Fluent: {
      std::string key = ground(e.fluent, b);
      auto it = s.fluents.find(key);
      if (it == s.fluents.end()) throw std::runtime_error("(" + key + ") has no value");
      return it->second;
    }
    case Expr::Kind::Negate:
      return -value(e.args[0], s, b, duration, totalTime);
    case Expr::Kind::Add:
      return value(e.args[0], s, b, duration, totalTime) +
             value(e.args[1], s, b, duration, totalTime);
    case Expr::Kind::Sub:
      return value(e.args[0], s, b, duration, totalTime) -
             value(e.args[1], s, b, duration, totalTime);
    case Expr::Kind::Mul:
      return value(e.args[0], s, b, duration, totalTime) *
             value(e.args[1], s, b, duration, totalTime);
    case Expr::Kind::Div: {
      double den = value(e.args[1], s, b, duration, totalTime);
      if (den == 0) throw std::runtime_error("division by zero in " + toString(e));
      return value(e.args[0], s, b, duration, totalTime) / den;
    }
  }
  return 0;
}

bool Evaluator::holds(const Condition& c, const WorldState& s, Bindings& b, double duration,
                      std::string* why) const {
  switch (c.kind) {
    case Condition::Kind::And:
      for (const auto& k : c.children)
        if (!holds(k, s, b, duration, why)) return false;
      return true;
    case Condition::Kind::Or:
      for (const auto& k : c.children)
        if (holds(k, s, b, duration, nullptr)) return true;
      if (why) *why = toString(c) + " has no true part";
      return false;
    case Condition::Kind::Not:
      if (!holds(c.children[0], s, b, duration, nullptr)) return true;
      if (why) {
        std::string inner = c.children[0].kind == Condition::Kind::Atom
                                ? "(" + ground(c.children[0].atom, b) + ")"
                                : toString(c.children[0]);
        *why = inner + " is true";
      }
      return false;
    case Condition::Kind::Imply:
      if (!holds(c.children[0], s, b, duration, nullptr)) return true;
      return holds(c.children[1], s, b, duration, why);
    case Condition::Kind::Exists: {
      bool found = false;
      forEachBinding(c.variables, 0, b, [&] {
        found = holds(c.children[0], s, b, duration, nullptr);
        return !found;
      });
      if (!found && why) *why = toString(c) + " has no witness";
      return found;
    }
    case Condition::Kind::Forall: {
      bool all = true;
      forEachBinding(c.variables, 0, b, [&] {
        all = holds(c.children[0], s, b, duration, why);
        return all;
      });
      return all;
    }
    case Condition::Kind::Atom: {
      std::string key = ground(c.atom, b);
      if (s.facts.count(key)) return true;
      if (why) *why = "(" + key + ") is false";
      return false;
    }
    case Condition::Kind::Equal: {
      auto name = [&](const Term& t) { return t.isVariable ? b.at(t.name) : t.name; };
      if (name(c.left) == name(c.right)) return true;
      if (why) *why = name(c.left) + " and " + name(c.right) + " differ";
      return false;
    }
    case Condition::Kind::Compare: {
      double l = value(c.operands[0], s, b, duration), r = value(c.operands[1], s, b, duration);
      // As VAL: >=, <= and = hold within kNumericSlack of the bound (values reached by
      // sums of rounded decimals); unlike VAL, > and < are strict (VAL reads them as >=, <=).
      bool ok = false;
      switch (c.op) {
        case Comparison::Less:
          ok = l < r;
          break;
        case Comparison::LessEqual:
          ok = l - r <= kNumericSlack;
          break;
        case Comparison::Equal:
          ok = std::fabs(l - r) < kNumericSlack;
          break;
        case Comparison::GreaterEqual:
          ok = l - r >= -kNumericSlack;
          break;
        case Comparison::Greater:
          ok = l > r;
          break;
      }
      if (!ok && why)
        *why = toString(c) + " is false (" + formatNumber(l) + " against " + formatNumber(r) + ")";
      return ok;
    }
    case Condition::Kind::Timed:
      return holds(c.children[0], s, b, duration, why);
  }
  return false;
}

std::vector<const Condition*> Evaluator::timed(const Condition* c, TimeSpec when) {
  std::vector<const Condition*> out;
  if (!c) return out;
  if (c->kind == Condition::Kind::Timed) {
    if (c->time == when) out.push_back(&c->children[0]);
  } else if (c->kind == Condition::Kind::And) {
    for (const auto& k : c->children)
      for (auto* x : timed(&k, when)) out.push_back(x);
  } else if (when == TimeSpec::None) {
    out.push_back(c);
  }
  return out;
}

void Evaluator::collect(const Effect& e, const WorldState& s, Bindings& b, double duration,
                        TimeSpec when, Changes& out) const {
  switch (e.kind) {
    case Effect::Kind::And:
      for (const auto& k : e.children) collect(k, s, b, duration, when, out);
      return;
    case Effect::Kind::Timed:
      if (e.time == when)
        for (const auto& k : e.children) collect(k, s, b, duration, TimeSpec::None, out);
      return;
    default:
      break;
  }
  if (when != TimeSpec::None) return;  // an untimed part of a durative action: checked away
  switch (e.kind) {
    case Effect::Kind::Add:
      out.adds.push_back(ground(e.atom, b));
      return;
    case Effect::Kind::Delete:
      out.deletes.push_back(ground(e.atom, b));
      return;
    case Effect::Kind::Forall:
      forEachBinding(e.variables, 0, b, [&] {
        collect(e.children[0], s, b, duration, when, out);
        return true;
      });
      return;
    case Effect::Kind::When:
      if (holds(e.condition, s, b, duration, nullptr))
        collect(e.children[0], s, b, duration, when, out);
      return;
    default:
      out.updates.push_back({ground(e.atom, b), e.kind, value(e.value, s, b, duration)});
      return;
  }
}

void Evaluator::footprint(const Expr& e, const Bindings& b, Footprint& f) const {
  if (e.kind == Expr::Kind::Fluent) f.reads.insert("=" + ground(e.fluent, b));
  for (const auto& a : e.args) footprint(a, b, f);
}

void Evaluator::footprint(const Condition& c, Bindings& b, Footprint& f) const {
  switch (c.kind) {
    case Condition::Kind::Atom:
      f.reads.insert(ground(c.atom, b));
      return;
    case Condition::Kind::Compare:
      for (const auto& e : c.operands) footprint(e, b, f);
      return;
    case Condition::Kind::Exists:
    case Condition::Kind::Forall:
      forEachBinding(c.variables, 0, b, [&] {
        footprint(c.children[0], b, f);
        return true;
      });
      return;
    default:
      for (const auto& k : c.children) footprint(k, b, f);
  }
}

void Evaluator::footprint(const Effect& e, const WorldState& s, Bindings& b, double duration,
                          TimeSpec when, Footprint& f) const {
  switch (e.kind) {
    case Effect::Kind::And:
      for (const auto& k : e.children) footprint(k, s, b, duration, when, f);
      return;
    case Effect::Kind::Timed:
      if (e.time == when)
        for (const auto& k : e.children) footprint(k, s, b, duration, TimeSpec::None, f);
      return;
    default:
      break;
  }
  if (when != TimeSpec::None) return;
  switch (e.kind) {
    case Effect::Kind::Add:
      f.adds.insert(ground(e.atom, b));
      return;
    case Effect::Kind::Delete:
      f.deletes.insert(ground(e.atom, b));
      return;
    case Effect::Kind::Forall:
      forEachBinding(e.variables, 0, b, [&] {
        footprint(e.children[0], s, b, duration, when, f);
        return true;
      });
      return;
    case Effect::Kind::When:
      if (holds(e.condition, s, b, duration, nullptr)) {
        footprint(e.condition, b, f);
        footprint(e.children[0], s, b, duration, when, f);
      }
      return;
    default: {
      std::string key = "=" + ground(e.atom, b);
      (e.kind == Effect::Kind::Increase || e.kind == Effect::Kind::Decrease ? f.additive
                                                                            : f.updates)
          .insert(key);
      footprint(e.value, b, f);
      return;
    }
  }
}

}  // namespace ontoplan::pddl::detail
