#include "ontoplan/pddl/check.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <unordered_map>

namespace ontoplan::pddl {

namespace {

bool has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

/// Walks a domain (and optionally a problem) collecting diagnostics.
class Checker {
 public:
  Checker(const Domain& d, std::string file) : d_(d), file_(std::move(file)) {
    types_.insert("object");
    for (const auto& t : d.types) {
      types_.insert(t.name);
      for (const auto& p : t.types) types_.insert(p);
    }
    for (const auto& p : d.predicates) predicates_[p.name] = &p;
    for (const auto& f : d.functions) functions_[f.name] = &f;
    for (const auto& c : d.constants) addObject(c);
  }

  std::vector<base::Diagnostic> domain() {
    // A type listed twice has several parents (Storage's `area`); a parent that is never
    // listed itself is declared by its use (Crew Planning's `objects`), as VAL accepts.
    checkTypeCycles();
    std::set<std::string> names;
    for (const auto& c : d_.constants) {
      if (!names.insert(c.name).second) error(c.pos, "constant '" + c.name + "' is declared twice");
      for (const auto& t : c.types) checkType(t, c.pos);
    }
    names.clear();
    for (const auto& p : d_.predicates) {
      if (!names.insert(p.name).second)
        error(p.pos, "predicate '" + p.name + "' is declared twice");
      checkParameters(p.parameters);
    }
    names.clear();
    for (const auto& f : d_.functions) {
      if (!names.insert(f.name).second) error(f.pos, "function '" + f.name + "' is declared twice");
      checkParameters(f.parameters);
    }
    names.clear();
    for (const auto& a : d_.actions) {
      if (!names.insert(a.name).second) error(a.pos, "action '" + a.name + "' is declared twice");
      if (a.durative && !declares({"durative-actions"}))
        error(a.pos, "durative actions need the :durative-actions requirement");
      scopes_.clear();
      checkParameters(a.parameters);
      pushScope(a.parameters);
      durative_ = a.durative;
      for (const auto& dc : a.duration) {
        if (dc.op != Comparison::Equal && !declares({"duration-inequalities"}))
          error(dc.pos, "duration inequalities need the :duration-inequalities requirement");
        checkExpr(dc.value, false);
      }
      if (a.condition) checkCondition(*a.condition, a.durative, true);
      if (a.effect) checkEffect(*a.effect, a.durative, true);
      scopes_.clear();
    }
    return std::move(errors_);
  }

  std::vector<base::Diagnostic> problem(const Problem& p) {
    file_ = p.file;
    // An object declared twice has both types (IPC 2011's Temporal Machine Shop does this).
    for (const auto& o : p.objects) {
      addObject(o);
      for (const auto& t : o.types) checkType(t, o.pos);
    }
    durative_ = false;
    auto conflicting = conflictingValues(p.init);
    auto nextConflict = conflicting.begin();
    for (std::size_t k = 0; k < p.init.size(); ++k) {
      const auto& e = p.init[k];
      switch (e.kind) {
        case InitElement::Kind::Fact:
        case InitElement::Kind::Timed:
          checkAtom(e.atom, predicates_, "predicate");
          if (e.kind == InitElement::Kind::Timed && !declares({"timed-initial-literals"}))
            error(e.pos, "timed initial literals need the :timed-initial-literals requirement");
          break;
        case InitElement::Kind::FluentValue:
          checkAtom(e.atom, functions_, "function");
          if (nextConflict != conflicting.end() && *nextConflict == k) {
            std::string key = e.atom.name;
            for (const auto& a : e.atom.args) key += " " + a.name;
            error(e.pos, "(" + key + ") is given two different values");
            ++nextConflict;
          }
          break;
      }
    }
    if (p.goal) checkCondition(*p.goal, false, false);
    if (p.metric) checkExpr(p.metric->expression, true);
    return std::move(errors_);
  }

 private:
  // The init elements (indexes, ascending) that give a fluent a value other than the one an
  // earlier element gave it; the same value twice is harmless (PANDORA's Mission0 repeats
  // distances). Sorting by a hash of the fluent keeps this free of a string key per element.
  static std::vector<std::size_t> conflictingValues(const std::vector<InitElement>& init) {
    auto hashOf = [](const Atom& a) {
      std::size_t h = std::hash<std::string>{}(a.name);
      for (const auto& t : a.args) h = h * 1000003u ^ std::hash<std::string>{}(t.name);
      return h;
    };
    auto sameFluent = [](const Atom& a, const Atom& b) {
      if (a.name != b.name || a.args.size() != b.args.size()) return false;
      for (std::size_t i = 0; i < a.args.size(); ++i)
        if (a.args[i].name != b.args[i].name) return false;
      return true;
    };
    std::vector<std::pair<std::size_t, std::size_t>> keyed;  // (hash, index)
    for (std::size_t k = 0; k < init.size(); ++k)
      if (init[k].kind == InitElement::Kind::FluentValue)
        keyed.emplace_back(hashOf(init[k].atom), k);
    std::sort(keyed.begin(), keyed.end());
    std::vector<std::size_t> out;
    for (std::size_t g = 0; g < keyed.size();) {
      std::size_t end = g + 1;
      while (end < keyed.size() && keyed[end].first == keyed[g].first) ++end;
      // Within a group of equal hashes, each element is compared with the earliest element
      // naming the same fluent (hash collisions between different fluents are told apart).
      for (std::size_t i = g + 1; i < end; ++i) {
        const auto& e = init[keyed[i].second];
        for (std::size_t j = g; j < i; ++j) {
          const auto& first = init[keyed[j].second];
          if (!sameFluent(first.atom, e.atom)) continue;
          if (first.value != e.value) out.push_back(keyed[i].second);
          break;
        }
      }
      g = end;
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  void error(SourcePos pos, std::string msg) {
    errors_.push_back({file_, pos.line, pos.column, std::move(msg)});
  }
  bool declares(std::initializer_list<const char*> any) const {
    for (const char* r : any)
      if (has(d_.requirements, r)) return true;
    return false;
  }
  void checkType(const std::string& t, SourcePos pos) {
    if (!types_.count(t)) error(pos, "undefined type '" + t + "'");
  }
  void checkTypeCycles() {
    for (const auto& t : d_.types) {
      std::set<std::string> seen;
      std::vector<std::string> todo{t.name};
      while (!todo.empty()) {
        std::string x = todo.back();
        todo.pop_back();
        for (const auto& u : d_.types)
          if (u.name == x)
            for (const auto& p : u.types) {
              if (p == t.name) {
                error(t.pos, "type '" + t.name + "' is its own supertype");
                return;
              }
              if (seen.insert(p).second) todo.push_back(p);
            }
      }
    }
  }
  void checkParameters(const std::vector<TypedName>& params) {
    std::set<std::string> names;
    for (const auto& p : params) {
      if (!names.insert(p.name).second) error(p.pos, "?" + p.name + " is declared twice");
      for (const auto& t : p.types) checkType(t, p.pos);
    }
  }
  void addObject(const TypedName& o) {
    auto& types = objects_[o.name];
    for (const auto& t : o.types.empty() ? std::vector<std::string>{"object"} : o.types)
      if (!has(types, t)) types.push_back(t);
  }
  void pushScope(const std::vector<TypedName>& vars) {
    std::map<std::string, std::vector<std::string>> s;
    for (const auto& v : vars)
      s[v.name] = v.types.empty() ? std::vector<std::string>{"object"} : v.types;
    scopes_.push_back(std::move(s));
  }

  // The types a term may have, or empty when it is undefined (reported).
  const std::vector<std::string>& typesOf(const Term& t) {
    static const std::vector<std::string> none;
    if (t.isVariable) {
      for (auto s = scopes_.rbegin(); s != scopes_.rend(); ++s)
        if (auto it = s->find(t.name); it != s->end()) return it->second;
      error(t.pos, "undefined variable ?" + t.name);
      return none;
    }
    auto it = objects_.find(t.name);
    if (it == objects_.end()) {
      error(t.pos, "undefined constant or object '" + t.name + "'");
      return none;
    }
    return it->second;
  }

  bool fits(const std::vector<std::string>& have, const std::vector<std::string>& want) {
    if (want.empty()) return true;
    for (const auto& h : have)
      for (const auto& w : want)
        if (isSubtype(d_, h, w)) return true;
    return false;
  }

  template <typename Decl>
  void checkAtom(const Atom& a, const std::unordered_map<std::string, const Decl*>& decls,
                 const char* what) {
    auto it = decls.find(a.name);
    if (it == decls.end()) {
      error(a.pos, std::string("undefined ") + what + " '" + a.name + "'");
      for (const auto& t : a.args) typesOf(t);
      return;
    }
    const auto& params = it->second->parameters;
    if (params.size() != a.args.size()) {
      error(a.pos, std::string(what) + " '" + a.name + "' takes " + std::to_string(params.size()) +
                       " argument" + (params.size() == 1 ? "" : "s") + ", got " +
                       std::to_string(a.args.size()));
      return;
    }
    for (std::size_t i = 0; i < params.size(); ++i) {
      const auto& have = typesOf(a.args[i]);
      if (!have.empty() && !fits(have, params[i].types))
        error(a.args[i].pos, "argument " + std::to_string(i + 1) + " of '" + a.name +
                                 "' must be of type " + params[i].types[0] +
                                 (params[i].types.size() > 1 ? " (or the other types given)" : "") +
                                 ", not " + have[0]);
    }
  }

  void checkExpr(const Expr& e, bool metric) {
    switch (e.kind) {
      case Expr::Kind::Number:
        return;
      case Expr::Kind::Duration:
        if (!durative_) error(e.pos, "?duration is only defined in durative actions");
        return;
      case Expr::Kind::TotalTime:
        if (!metric) error(e.pos, "total-time is only defined in the metric");
        return;
      case Expr::Kind::Fluent:
        checkAtom(e.fluent, functions_, "function");
        return;
      default:
        for (const auto& a : e.args) checkExpr(a, metric);
    }
  }

  // `needTime`: in a durative action, the atoms below must be under at start/over all/at end.
  void checkCondition(const Condition& c, bool needTime, bool inAction) {
    switch (c.kind) {
      case Condition::Kind::And:
        for (const auto& k : c.children) checkCondition(k, needTime, inAction);
        return;
      case Condition::Kind::Timed:
        if (!needTime) error(c.pos, "a time specifier inside another one");
        for (const auto& k : c.children) checkCondition(k, false, inAction);
        return;
      default:
        break;
    }
    if (needTime) {
      error(c.pos,
            "a durative action's condition must say when it holds (at start, over all, at end)");
      return;
    }
    switch (c.kind) {
      case Condition::Kind::Or:
      case Condition::Kind::Imply:
        if (!declares({"disjunctive-preconditions", "adl"}))
          error(c.pos, "disjunction needs the :disjunctive-preconditions requirement");
        for (const auto& k : c.children) checkCondition(k, false, inAction);
        return;
      case Condition::Kind::Not:
        if (inAction && c.children[0].kind == Condition::Kind::Atom &&
            !declares({"negative-preconditions", "adl"}))
          error(c.pos, "negated preconditions need the :negative-preconditions requirement");
        for (const auto& k : c.children) checkCondition(k, false, inAction);
        return;
      case Condition::Kind::Exists:
      case Condition::Kind::Forall:
        checkParameters(c.variables);
        pushScope(c.variables);
        for (const auto& k : c.children) checkCondition(k, false, inAction);
        scopes_.pop_back();
        return;
      case Condition::Kind::Atom:
        checkAtom(c.atom, predicates_, "predicate");
        return;
      case Condition::Kind::Equal:
        typesOf(c.left);
        typesOf(c.right);
        return;
      case Condition::Kind::Compare:
        for (const auto& e : c.operands) checkExpr(e, false);
        return;
      default:
        return;
    }
  }

  void checkEffect(const Effect& e, bool needTime, bool top) {
    switch (e.kind) {
      case Effect::Kind::And:
        for (const auto& k : e.children) checkEffect(k, needTime, top);
        return;
      case Effect::Kind::Timed:
        if (!needTime) error(e.pos, "a time specifier inside another one");
        for (const auto& k : e.children) checkEffect(k, false, false);
        return;
      default:
        break;
    }
    if (needTime) {
      error(e.pos, "a durative action's effect must say when it happens (at start, at end)");
      return;
    }
    switch (e.kind) {
      case Effect::Kind::Add:
      case Effect::Kind::Delete:
        checkAtom(e.atom, predicates_, "predicate");
        return;
      case Effect::Kind::Forall:
        checkParameters(e.variables);
        pushScope(e.variables);
        for (const auto& k : e.children) checkEffect(k, false, false);
        scopes_.pop_back();
        return;
      case Effect::Kind::When:
        if (!declares({"conditional-effects", "adl"}))
          error(e.pos, "conditional effects need the :conditional-effects requirement");
        checkCondition(e.condition, false, true);
        for (const auto& k : e.children) checkEffect(k, false, false);
        return;
      default:  // numeric updates
        checkAtom(e.atom, functions_, "function");
        checkExpr(e.value, false);
        return;
    }
  }

  const Domain& d_;
  std::string file_;
  std::set<std::string> types_;
  // Hash maps: a large problem looks up a name for every argument of every init fact.
  std::unordered_map<std::string, const PredicateDecl*> predicates_;
  std::unordered_map<std::string, const FunctionDecl*> functions_;
  std::unordered_map<std::string, std::vector<std::string>> objects_;  // name -> its types
  std::vector<std::map<std::string, std::vector<std::string>>> scopes_;
  std::vector<base::Diagnostic> errors_;
  bool durative_ = false;
};

}  // namespace

bool isSubtype(const Domain& domain, const std::string& sub, const std::string& super) {
  if (super == "object" || sub == super) return true;
  std::set<std::string> seen{sub};
  std::vector<std::string> todo{sub};
  while (!todo.empty()) {
    std::string t = todo.back();
    todo.pop_back();
    for (const auto& d : domain.types)
      if (d.name == t)
        for (const auto& p : d.types) {
          if (p == super) return true;
          if (seen.insert(p).second) todo.push_back(p);
        }
  }
  return false;
}

std::vector<base::Diagnostic> checkDomain(const Domain& domain) {
  return Checker(domain, domain.file).domain();
}

std::vector<base::Diagnostic> checkProblem(const Problem& problem, const Domain& domain) {
  return Checker(domain, problem.file).problem(problem);
}

bool hasEmptyGoal(const Problem& problem) {
  std::function<bool(const Condition&)> empty = [&](const Condition& c) {
    if (c.kind != Condition::Kind::And) return false;
    for (const auto& k : c.children)
      if (!empty(k)) return false;
    return true;
  };
  return !problem.goal || empty(*problem.goal);
}

}  // namespace ontoplan::pddl
