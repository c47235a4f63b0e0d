#include "ontoplan/planner/grounder.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "normal_form.hpp"
#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/pddl/check.hpp"
#include "ontoplan/pddl/writer.hpp"
#include "stop_check.hpp"

namespace ontoplan::planner {
namespace {

using detail::Clause;
using detail::FlatEffect;
using detail::Literal;
using pddl::Comparison;
using pddl::Expr;
using pddl::TimeSpec;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr FluentId kTotalTime = 0xFFFFFFFFu;

/// The facts of one predicate known so far (the initial ones, or all reachable ones), indexed
/// by each argument.
struct Relation {
  std::vector<std::vector<std::uint32_t>> tuples;
  std::unordered_set<std::string> keys;
  std::vector<std::unordered_map<std::uint32_t, std::vector<std::uint32_t>>> byArg;

  static std::string key(const std::vector<std::uint32_t>& t) {
    std::string k;
    for (auto x : t) k += std::to_string(x) + ',';
    return k;
  }
  bool contains(const std::vector<std::uint32_t>& t) const { return keys.count(key(t)) != 0; }
  bool add(const std::vector<std::uint32_t>& t) {
    if (!keys.insert(key(t)).second) return false;
    if (byArg.size() < t.size()) byArg.resize(t.size());
    for (std::size_t i = 0; i < t.size(); ++i)
      byArg[i][t[i]].push_back(static_cast<std::uint32_t>(tuples.size()));
    tuples.push_back(t);
    return true;
  }
};

/// One disjunct of one action schema: its literals, effects and duration, with the terms of
/// its atoms resolved to parameters or objects.
struct Variant {
  const pddl::Action* action = nullptr;
  Clause literals;
  std::vector<FlatEffect> effects;
  std::map<std::string, std::uint32_t> param;  // variable name -> parameter index
  std::vector<std::vector<char>> allowed;      // per parameter: which objects fit its type
  /// Literals to join, in order: every literal (the whole action: its instances), and only
  /// those its start snap needs (static ones at any time, dynamic ones at start).
  std::vector<std::size_t> matchOrder, startOrder;
};

/// A stop condition ended grounding (GroundingResult::stopped says which).
struct Stopped {};

class Grounder {
 public:
  Grounder(const pddl::Domain& d, const pddl::Problem& p, const StopConditions& stop)
      : d_(d), p_(p), stop_(stop, std::chrono::steady_clock::now()) {}

  GroundingResult run() {
    try {
      return ground();
    } catch (const Stopped&) {
      GroundingResult r;
      r.stopped = stop_.status();
      r.stopReason = "grounding stopped: " + stop_.reason() + " (" +
                     std::to_string(task_.actions.size()) + " ground actions so far)";
      return r;
    }
  }

 private:
  /// Every so many bindings tried: whether a stop condition holds (then throws Stopped).
  void checkStop() {
    if (++bindingsTried_ % 4096 == 0 && stop_.reached(0, 0)) throw Stopped{};
  }

  GroundingResult ground() {
    collectObjects();
    buildVariants();
    if (!errors_.empty()) throw base::InputError(errors_);
    readInit();
    reachabilityFixpoint();
    for (auto& v : variants_)
      enumerate(v, v.matchOrder, [&](const std::vector<std::uint32_t>& b) { instantiate(v, b); });
    groundGoal();
    groundTimedLiterals();
    groundMetric();
    if (!errors_.empty()) throw base::InputError(errors_);
    task_.initialValues.resize(task_.fluents.size(), kNaN);
    for (std::size_t i = 0; i < task_.fluents.size(); ++i) {
      auto it = initValues_.find(task_.fluents[i]);
      task_.initialValues[i] = it == initValues_.end() ? kNaN : it->second;
    }
    std::sort(task_.initialFacts.begin(), task_.initialFacts.end());
    task_.initialFacts.erase(std::unique(task_.initialFacts.begin(), task_.initialFacts.end()),
                             task_.initialFacts.end());
    GroundingResult result{std::move(task_),  unsolvable_,  undefinedDrops_,
                           undefinedExample_, std::nullopt, {}};
    return result;
  }

  void error(const pddl::SourcePos& pos, const std::string& file, std::string message) {
    errors_.push_back({file, pos.line, pos.column, std::move(message)});
  }

  // ---- objects and types -------------------------------------------------------------
  void collectObjects() {
    auto add = [&](const pddl::TypedName& o) {
      auto [it, fresh] = objectIndex_.emplace(o.name, static_cast<std::uint32_t>(objects_.size()));
      if (fresh) {
        objects_.push_back(o.name);
        objectTypes_.emplace_back();
      }
      auto& types = objectTypes_[it->second];
      for (const auto& t : o.types.empty() ? std::vector<std::string>{"object"} : o.types)
        if (std::find(types.begin(), types.end(), t) == types.end()) types.push_back(t);
    };
    for (const auto& c : d_.constants) add(c);
    for (const auto& o : p_.objects) add(o);
  }

  const std::vector<std::uint32_t>& objectsOf(const std::vector<std::string>& types) {
    std::string key;
    for (const auto& t : types) key += t + ' ';
    auto it = typeCache_.find(key);
    if (it != typeCache_.end()) return it->second;
    std::vector<std::uint32_t> out;
    for (std::uint32_t o = 0; o < objects_.size(); ++o) {
      bool fits = types.empty();
      for (const auto& have : objectTypes_[o])
        for (const auto& want : types)
          if (!fits && pddl::isSubtype(d_, have, want)) fits = true;
      if (fits) out.push_back(o);
    }
    return typeCache_.emplace(key, std::move(out)).first->second;
  }

  std::vector<std::vector<std::string>> objectNamesOf(const std::vector<pddl::TypedName>& vars) {
    std::vector<std::vector<std::string>> out;
    for (const auto& v : vars) {
      out.emplace_back();
      for (auto o : objectsOf(v.types)) out.back().push_back(objects_[o]);
    }
    return out;
  }

  // ---- schemas in normal form --------------------------------------------------------
  void buildVariants() {
    detail::NormalForm nf(
        [&](const std::vector<pddl::TypedName>& vars) { return objectNamesOf(vars); });
    for (const auto& a : d_.actions) {
      std::vector<FlatEffect> effects;
      std::vector<Clause> clauses{{}};
      try {
        if (a.effect) nf.flatten(*a.effect, TimeSpec::None, {}, effects);
        if (a.condition) clauses = nf.dnf(*a.condition, TimeSpec::None, false, {});
      } catch (const detail::UnsupportedFeature& e) {
        error(e.pos, d_.file, e.what());
        continue;
      }
      for (const auto& e : effects) {
        if (e.kind == pddl::Effect::Kind::Add || e.kind == pddl::Effect::Kind::Delete)
          dynamicPredicates_.insert(e.atom.name);
        else
          dynamicFunctions_.insert(e.atom.name);
      }
      for (auto& c : clauses) {
        Variant v;
        v.action = &a;
        v.literals = std::move(c);
        v.effects = effects;
        variants_.push_back(std::move(v));
      }
    }
    for (const auto& e : p_.init)
      if (e.kind == pddl::InitElement::Kind::Timed) dynamicPredicates_.insert(e.atom.name);
    for (auto& v : variants_) prepare(v);
  }

  void prepare(Variant& v) {
    const auto& params = v.action->parameters;
    for (std::uint32_t i = 0; i < params.size(); ++i) {
      v.param[params[i].name] = i;
      std::vector<char> ok(objects_.size(), 0);
      for (auto o : objectsOf(params[i].types)) ok[o] = 1;
      v.allowed.push_back(std::move(ok));
    }
    std::vector<std::size_t> statics, startDynamics, laterDynamics;
    for (std::size_t i = 0; i < v.literals.size(); ++i) {
      const auto& l = v.literals[i];
      if (l.kind != Literal::Kind::Atom || !l.positive) continue;
      if (!dynamicPredicates_.count(l.atom.name))
        statics.push_back(i);
      else if (l.time == TimeSpec::AtStart || l.time == TimeSpec::None)
        startDynamics.push_back(i);
      else
        laterDynamics.push_back(i);
    }
    v.startOrder = statics;
    v.startOrder.insert(v.startOrder.end(), startDynamics.begin(), startDynamics.end());
    v.matchOrder = v.startOrder;
    v.matchOrder.insert(v.matchOrder.end(), laterDynamics.begin(), laterDynamics.end());
  }

  // ---- initial state -----------------------------------------------------------------
  std::vector<std::uint32_t> objectIds(const pddl::Atom& a) {
    std::vector<std::uint32_t> t;
    for (const auto& x : a.args) {
      auto it = objectIndex_.find(x.name);
      t.push_back(it == objectIndex_.end() ? 0xFFFFFFFFu : it->second);
    }
    return t;
  }

  static std::string atomText(const pddl::Atom& a) {
    std::string s = a.name;
    for (const auto& x : a.args) s += ' ' + x.name;
    return s;
  }

  void readInit() {
    for (const auto& e : p_.init) {
      switch (e.kind) {
        case pddl::InitElement::Kind::Fact:
          initial_[e.atom.name].add(objectIds(e.atom));
          reachable_[e.atom.name].add(objectIds(e.atom));
          break;
        case pddl::InitElement::Kind::FluentValue:
          initValues_[atomText(e.atom)] = e.value;
          break;
        case pddl::InitElement::Kind::Timed:
          if (!e.negated) reachable_[e.atom.name].add(objectIds(e.atom));
          break;
      }
    }
  }

  // ---- enumeration of bindings -------------------------------------------------------
  using Binding = std::vector<std::uint32_t>;
  static constexpr std::uint32_t kUnbound = 0xFFFFFFFFu;

  /// A term of an atom: a parameter index, or an object (~id).
  std::int64_t termRef(const Variant& v, const pddl::Term& t) {
    if (t.isVariable) {
      auto it = v.param.find(t.name);
      return it == v.param.end() ? -1 : static_cast<std::int64_t>(it->second);
    }
    auto it = objectIndex_.find(t.name);
    return it == objectIndex_.end() ? -1 : -2 - static_cast<std::int64_t>(it->second);
  }

  std::uint32_t objectOf(const Variant& v, const pddl::Term& t, const Binding& b) {
    auto r = termRef(v, t);
    if (r >= 0) return b[static_cast<std::size_t>(r)];
    if (r <= -2) return static_cast<std::uint32_t>(-2 - r);
    return kUnbound;
  }

  /// Calls fn with every binding of v's parameters under which the literals of `order` (one
  /// of v's match orders) hold in the initial (static) or reachable (dynamic) facts.
  void enumerate(Variant& v, const std::vector<std::size_t>& order,
                 const std::function<void(const Binding&)>& fn) {
    Binding b(v.action->parameters.size(), kUnbound);
    match(v, order, 0, b, fn);
  }

  void match(Variant& v, const std::vector<std::size_t>& order, std::size_t k, Binding& b,
             const std::function<void(const Binding&)>& fn) {
    if (k == order.size()) return bindFree(v, 0, b, fn);
    const auto& atom = v.literals[order[k]].atom;
    bool dynamic = dynamicPredicates_.count(atom.name) != 0;
    auto& rels = dynamic ? reachable_ : initial_;
    auto rit = rels.find(atom.name);
    if (rit == rels.end()) return;
    const Relation& rel = rit->second;
    std::vector<std::int64_t> refs;
    for (const auto& t : atom.args) refs.push_back(termRef(v, t));
    const std::vector<std::uint32_t>* candidates = nullptr;
    for (std::size_t i = 0; i < refs.size(); ++i) {
      std::uint32_t o = refs[i] >= 0    ? b[static_cast<std::size_t>(refs[i])]
                        : refs[i] <= -2 ? static_cast<std::uint32_t>(-2 - refs[i])
                                        : kUnbound;
      if (o == kUnbound || i >= rel.byArg.size()) continue;
      auto it = rel.byArg[i].find(o);
      if (it == rel.byArg[i].end()) return;
      if (!candidates || it->second.size() < candidates->size()) candidates = &it->second;
    }
    auto tryTuple = [&](const std::vector<std::uint32_t>& t) {
      if (t.size() != refs.size()) return;
      std::vector<std::size_t> boundHere;
      bool ok = true;
      for (std::size_t i = 0; i < refs.size() && ok; ++i) {
        if (refs[i] == -1) {
          ok = false;
        } else if (refs[i] <= -2) {
          ok = t[i] == static_cast<std::uint32_t>(-2 - refs[i]);
        } else {
          auto p = static_cast<std::size_t>(refs[i]);
          if (b[p] == kUnbound) {
            if (t[i] >= v.allowed[p].size() || !v.allowed[p][t[i]]) {
              ok = false;
            } else {
              b[p] = t[i];
              boundHere.push_back(p);
            }
          } else {
            ok = b[p] == t[i];
          }
        }
      }
      if (ok) match(v, order, k + 1, b, fn);
      for (auto p : boundHere) b[p] = kUnbound;
    };
    if (candidates) {
      for (auto idx : *candidates) tryTuple(rel.tuples[idx]);
    } else {
      for (std::size_t idx = 0; idx < rel.tuples.size(); ++idx) tryTuple(rel.tuples[idx]);
    }
  }

  void bindFree(Variant& v, std::size_t p, Binding& b,
                const std::function<void(const Binding&)>& fn) {
    while (p < b.size() && b[p] != kUnbound) ++p;
    checkStop();
    if (p == b.size()) return fn(b);
    for (auto o : objectsOf(v.action->parameters[p].types)) {
      b[p] = o;
      bindFree(v, p + 1, b, fn);
    }
    b[p] = kUnbound;
  }

  // ---- reachability ------------------------------------------------------------------
  // Relaxed (deletes and time ignored) over snap actions, as POPF reasons: a start's effects
  // are reachable once its at-start conditions are, an end's once every condition of the
  // action is (its start's effects included). So an action whose end needs what its own start
  // gives, or what an action it encloses gives, is kept (an action taken as a whole, every
  // condition before any effect, would not be).
  void reachabilityFixpoint() {
    for (bool grew = true; grew;) {
      grew = false;
      for (auto& v : variants_) {
        std::vector<std::pair<std::string, std::vector<std::uint32_t>>> adds;
        auto collect = [&](const Binding& b, bool startOnly) {
          if (!staticallyTrue(v, b)) return;
          for (const auto& e : v.effects) {
            if (e.kind != pddl::Effect::Kind::Add || (startOnly && e.time == TimeSpec::AtEnd))
              continue;
            std::vector<std::uint32_t> t;
            for (const auto& x : e.atom.args) t.push_back(objectOf(v, x, b));
            adds.emplace_back(e.atom.name, std::move(t));
          }
        };
        if (v.action->durative)
          enumerate(v, v.startOrder, [&](const Binding& b) { collect(b, true); });
        enumerate(v, v.matchOrder, [&](const Binding& b) { collect(b, false); });
        for (auto& [name, t] : adds)
          if (reachable_[name].add(t)) grew = true;
      }
    }
  }

  /// Equalities and static literals (at any time: they never change) hold.
  bool staticallyTrue(const Variant& v, const Binding& b) {
    for (const auto& l : v.literals) {
      if (l.kind == Literal::Kind::Equal) {
        bool same = objectOf(v, l.left, b) == objectOf(v, l.right, b);
        if (same != l.positive) return false;
      } else if (l.kind == Literal::Kind::Atom && !dynamicPredicates_.count(l.atom.name)) {
        std::vector<std::uint32_t> t;
        for (const auto& x : l.atom.args) t.push_back(objectOf(v, x, b));
        auto it = initial_.find(l.atom.name);
        bool holds = it != initial_.end() && it->second.contains(t);
        if (holds != l.positive) return false;
      }
    }
    return true;
  }

  // ---- ground actions ----------------------------------------------------------------
  std::string groundText(const Variant& v, const pddl::Atom& a, const Binding& b) {
    std::string s = a.name;
    for (const auto& x : a.args) {
      auto o = objectOf(v, x, b);
      s += ' ' + (o == kUnbound ? x.name : objects_[o]);
    }
    return s;
  }

  FactId factId(const std::string& text) {
    auto [it, fresh] = factIndex_.emplace(text, static_cast<FactId>(task_.facts.size()));
    if (fresh) task_.facts.push_back(text);
    return it->second;
  }

  FluentId fluentId(const std::string& text) {
    auto [it, fresh] = fluentIndex_.emplace(text, static_cast<FluentId>(task_.fluents.size()));
    if (fresh) task_.fluents.push_back(text);
    return it->second;
  }

  bool isReachable(const Variant& v, const pddl::Atom& a, const Binding& b) {
    std::vector<std::uint32_t> t;
    for (const auto& x : a.args) t.push_back(objectOf(v, x, b));
    auto it = reachable_.find(a.name);
    return it != reachable_.end() && it->second.contains(t);
  }

  std::uint32_t convert(const Variant* v, const Expr& e, const Binding& b, NumExpr& out) {
    using Op = NumExpr::Op;
    auto push = [&](NumExpr::Node n) {
      out.nodes.push_back(n);
      return static_cast<std::uint32_t>(out.nodes.size() - 1);
    };
    auto isConst = [&](std::uint32_t i) { return out.nodes[i].op == Op::Const; };
    switch (e.kind) {
      case Expr::Kind::Number:
        return push({Op::Const, 0, 0, e.number});
      case Expr::Kind::Duration:
        return push({Op::Duration, 0, 0, 0});
      case Expr::Kind::TotalTime:
        return push({Op::Fluent, kTotalTime, 0, 0});
      case Expr::Kind::Fluent: {
        std::string text = v ? groundText(*v, e.fluent, b) : atomText(e.fluent);
        if (dynamicFunctions_.count(e.fluent.name)) return push({Op::Fluent, fluentId(text), 0, 0});
        auto it = initValues_.find(text);
        if (it == initValues_.end()) {
          if (undefinedSeen_.empty()) undefinedSeen_ = text;
          return push({Op::Const, 0, 0, kNaN});
        }
        return push({Op::Const, 0, 0, it->second});
      }
      case Expr::Kind::Negate: {
        auto a = convert(v, e.args.at(0), b, out);
        if (isConst(a)) return push({Op::Const, 0, 0, -out.nodes[a].value});
        return push({Op::Neg, a, 0, 0});
      }
      default:
        break;
    }
    Op op = e.kind == Expr::Kind::Add   ? Op::Add
            : e.kind == Expr::Kind::Sub ? Op::Sub
            : e.kind == Expr::Kind::Mul ? Op::Mul
                                        : Op::Div;
    if (e.args.size() == 1 && op == Op::Sub) {
      auto a = convert(v, e.args[0], b, out);
      if (isConst(a)) return push({Op::Const, 0, 0, -out.nodes[a].value});
      return push({Op::Neg, a, 0, 0});
    }
    auto acc = convert(v, e.args.at(0), b, out);
    for (std::size_t i = 1; i < e.args.size(); ++i) {
      auto r = convert(v, e.args[i], b, out);
      if (isConst(acc) && isConst(r)) {
        NumExpr tmp;
        tmp.nodes = {{Op::Const, 0, 0, out.nodes[acc].value},
                     {Op::Const, 0, 0, out.nodes[r].value},
                     {op, 0, 1, 0}};
        acc = push({Op::Const, 0, 0, evaluate(tmp, {})});
      } else {
        acc = push({op, acc, r, 0});
      }
    }
    return acc;
  }

  /// The expression alone (unused nodes of folded constants dropped).
  NumExpr expression(const Variant* v, const Expr& e, const Binding& b) {
    NumExpr raw;
    convert(v, e, b, raw);
    if (raw.nodes.back().op == NumExpr::Op::Const) return NumExpr::constant(raw.nodes.back().value);
    return raw;
  }

  /// Adds a comparison to `set`; false when it is statically false or undefined.
  bool addComparison(const Variant* v, const Literal& l, const Binding& b, ConditionSet& set) {
    NumCondition c{l.op, expression(v, l.operands.at(0), b), expression(v, l.operands.at(1), b)};
    if (c.lhs.isConstant() && c.rhs.isConstant())
      return compare(c.lhs.constantValue(), c.op, c.rhs.constantValue());
    set.numeric.push_back(static_cast<std::uint32_t>(task_.numConditions.size()));
    task_.numConditions.push_back(std::move(c));
    return true;
  }

  ConditionSet& partFor(GroundAction& g, TimeSpec t) {
    if (t == TimeSpec::OverAll) return g.overAll;
    if (t == TimeSpec::AtEnd) return g.atEnd;
    return g.atStart;
  }

  void instantiate(const Variant& v, const Binding& b) {
    if (!staticallyTrue(v, b)) return;
    GroundAction g;
    g.name = v.action->name;
    g.durative = v.action->durative;
    for (auto o : b) g.args.push_back(objects_[o]);
    std::size_t conditionsBefore = task_.numConditions.size();
    undefinedSeen_.clear();
    auto abandon = [&] {
      task_.numConditions.resize(conditionsBefore);
      if (undefinedSeen_.empty()) return;
      if (undefinedDrops_++ == 0)
        undefinedExample_ = g.text() + " reads (" + undefinedSeen_ + "), which has no value";
    };
    for (const auto& l : v.literals) {
      auto& part = partFor(g, l.time);
      if (l.kind == Literal::Kind::Atom && dynamicPredicates_.count(l.atom.name)) {
        if (!l.positive && !isReachable(v, l.atom, b)) continue;  // never true
        (l.positive ? part.positive : part.negative).push_back(factId(groundText(v, l.atom, b)));
      } else if (l.kind == Literal::Kind::Compare) {
        if (!addComparison(&v, l, b, part)) return abandon();
      }
    }
    for (const auto& e : v.effects) {
      auto& set = e.time == TimeSpec::AtEnd ? g.endEffects : g.startEffects;
      if (e.kind == pddl::Effect::Kind::Add) {
        set.add.push_back(factId(groundText(v, e.atom, b)));
      } else if (e.kind == pddl::Effect::Kind::Delete) {
        if (isReachable(v, e.atom, b)) set.del.push_back(factId(groundText(v, e.atom, b)));
      } else {
        NumEffect n{e.kind, fluentId(groundText(v, e.atom, b)), expression(&v, e.value, b)};
        bool fixedDuration = !v.action->duration.empty();
        for (const auto& dc : v.action->duration)
          if (dc.op != Comparison::Equal) fixedDuration = false;
        if (n.value.readsDuration() && !fixedDuration) {
          if (reportedDurationEffects_.insert(v.action->name).second)
            error(e.pos, d_.file,
                  "a numeric effect that depends on ?duration (action '" + v.action->name +
                      "') is supported only when the duration is fixed by (= ?duration ...); "
                      "the planner does not choose durations that feed numeric effects");
          return abandon();
        }
        if (n.value.isConstant() && std::isnan(n.value.constantValue())) return abandon();
        set.numeric.push_back(std::move(n));
      }
    }
    for (const auto& dc : v.action->duration) {
      auto bound = expression(&v, dc.value, b);
      if (bound.isConstant() && std::isnan(bound.constantValue())) return abandon();
      g.duration.emplace_back(dc.op, std::move(bound));
    }
    for (auto* part : {&g.atStart, &g.overAll, &g.atEnd})
      for (auto* list : {&part->positive, &part->negative}) {
        std::sort(list->begin(), list->end());
        list->erase(std::unique(list->begin(), list->end()), list->end());
      }
    if (!undefinedSeen_.empty()) return abandon();  // it could never be applied
    task_.actions.push_back(std::move(g));
  }

  // ---- goal, timed literals, metric --------------------------------------------------
  void groundGoal() {
    if (!p_.goal) return;
    detail::NormalForm nf(
        [&](const std::vector<pddl::TypedName>& vars) { return objectNamesOf(vars); });
    std::vector<Clause> clauses;
    try {
      clauses = nf.dnf(*p_.goal, TimeSpec::None, false, {});
    } catch (const detail::UnsupportedFeature& e) {
      return error(e.pos, p_.file, e.what());
    }
    if (clauses.size() != 1)
      return error(p_.goal->pos, p_.file,
                   "a disjunctive goal (or, imply, exists, negated and) is not supported by the "
                   "planner");
    Binding none;
    for (const auto& l : clauses[0]) {
      if (l.kind == Literal::Kind::Atom) {
        std::string text = atomText(l.atom);
        auto t = objectIds(l.atom);
        if (dynamicPredicates_.count(l.atom.name)) {
          auto it = reachable_.find(l.atom.name);
          bool reachable = it != reachable_.end() && it->second.contains(t);
          if (!reachable) {
            if (l.positive && unsolvable_.empty())
              unsolvable_ = "goal (" + text + ") is unreachable: no reachable action adds it";
            continue;
          }
          (l.positive ? task_.goal.positive : task_.goal.negative).push_back(factId(text));
        } else {
          auto it = initial_.find(l.atom.name);
          bool holds = it != initial_.end() && it->second.contains(t);
          if (holds != l.positive && unsolvable_.empty())
            unsolvable_ = "goal " + std::string(l.positive ? "(" : "(not (") + text +
                          (l.positive ? ")" : "))") + " is static and false in the initial state";
        }
      } else if (l.kind == Literal::Kind::Equal) {
        if ((l.left.name == l.right.name) != l.positive && unsolvable_.empty())
          unsolvable_ = "goal equality (= " + l.left.name + " " + l.right.name + ") is false";
      } else if (!addComparison(nullptr, l, none, task_.goal) && unsolvable_.empty()) {
        unsolvable_ = "numeric goal at line " + std::to_string(l.pos.line) +
                      " is false and nothing changes its fluents";
      }
    }
  }

  void groundTimedLiterals() {
    for (const auto& e : p_.init) {
      if (e.kind != pddl::InitElement::Kind::Timed) continue;
      task_.timedLiterals.push_back({e.time, factId(atomText(e.atom)), !e.negated});
    }
    std::stable_sort(task_.timedLiterals.begin(), task_.timedLiterals.end(),
                     [](const auto& a, const auto& b) { return a.time < b.time; });
    for (const auto& e : p_.init) {
      if (e.kind != pddl::InitElement::Kind::Fact || !dynamicPredicates_.count(e.atom.name))
        continue;
      task_.initialFacts.push_back(factId(atomText(e.atom)));
    }
    for (const auto& [name, rel] : initial_)
      if (!dynamicPredicates_.count(name)) task_.staticFacts += rel.tuples.size();
  }

  void groundMetric() {
    if (!p_.metric) return;
    const Expr& e = p_.metric->expression;
    if (e.kind == Expr::Kind::TotalTime && p_.metric->minimize) return;
    NumExpr m = expression(nullptr, e, {});
    if (!p_.metric->minimize) {
      NumExpr neg = m;
      neg.nodes.push_back({NumExpr::Op::Neg, static_cast<std::uint32_t>(m.nodes.size() - 1), 0, 0});
      m = std::move(neg);
    }
    for (auto& n : m.nodes)
      if (n.op == NumExpr::Op::Fluent && n.a == kTotalTime) n.a = task_.totalTimeFluent();
    task_.metric = std::move(m);
    task_.metricIsTotalTime = false;
  }

  const pddl::Domain& d_;
  const pddl::Problem& p_;
  std::vector<base::Diagnostic> errors_;
  std::vector<std::string> objects_;
  std::vector<std::vector<std::string>> objectTypes_;
  std::unordered_map<std::string, std::uint32_t> objectIndex_;
  std::unordered_map<std::string, std::vector<std::uint32_t>> typeCache_;
  std::vector<Variant> variants_;
  std::set<std::string> dynamicPredicates_, dynamicFunctions_, reportedDurationEffects_;
  std::map<std::string, Relation> initial_, reachable_;
  std::unordered_map<std::string, double> initValues_;
  std::unordered_map<std::string, FactId> factIndex_;
  std::unordered_map<std::string, FluentId> fluentIndex_;
  Task task_;
  std::string unsolvable_;
  std::string undefinedSeen_, undefinedExample_;
  std::size_t undefinedDrops_ = 0;
  detail::StopCheck stop_;
  std::size_t bindingsTried_ = 0;
};

}  // namespace

GroundingResult ground(const pddl::Domain& domain, const pddl::Problem& problem,
                       const StopConditions& stop) {
  return Grounder(domain, problem, stop).run();
}

GroundingResult ground(const pddl::Domain& domain, const pddl::Problem& problem) {
  StopConditions untimed;
  untimed.timeLimitSeconds = 0;
  return ground(domain, problem, untimed);
}

}  // namespace ontoplan::planner
