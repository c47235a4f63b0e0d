#pragma once
// Rules compiled to variable slots and dictionary ids, with a join order per delta position
// (internal to reasoner/). This layer includes no parser header beyond the checked AST.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "ontoplan/kb/store.hpp"
#include "ontoplan/reasoner/builtins.hpp"
#include "ontoplan/rules/ast.hpp"

namespace ontoplan::reasoner::detail {

/// A rule position: variable number `var`, or constant `id`.
struct Slot {
  bool isVar = false;
  std::uint32_t var = 0;
  kb::TermId id = kb::kNoTerm;
};

struct Atom {
  Slot s, p, o;
};

struct Builtin {
  std::string name;
  rules::BuiltinRole role = rules::BuiltinRole::Test;
  const BuiltinFn* fn = nullptr;  // null for noValue
  bool numeric = false;           // may see NumberScratch ids (BuiltinRegistry::isNumeric)
  std::vector<Slot> args;
};

/// One step of a join: match body atom `index`, or run builtin `index`.
struct Step {
  bool atom = true;
  std::size_t index = 0;
};

struct CompiledRule {
  std::string name;
  std::size_t ruleIndex = 0;
  int stratum = 0;
  std::uint32_t vars = 0;
  std::vector<std::string> varNames;
  std::vector<Atom> body;
  std::vector<Builtin> builtins;
  std::vector<Atom> head;
  /// plans[i]: the join order when body atom i ranges over the delta; plans.back() is the order
  /// for naive evaluation (no delta).
  std::vector<std::vector<Step>> plans;
  bool hasNegation = false;
  bool readsGraph = false;  // a builtin reads facts beyond its arguments (list builtins)
  /// Variables that occur in the head or in a body atom: interned before a match is reported.
  std::vector<std::uint32_t> reportedVars;
  /// atomVar[v]: variable v occurs in a body atom (binding it narrows the join).
  std::vector<bool> atomVar;
  /// headChecked[i]: head atom i may produce something that is not an RDF triple (a literal
  /// subject, a predicate that is not an IRI), so each instance is checked. Variables matched
  /// in a body subject or predicate position are known to be fine.
  std::vector<bool> headChecked;
};

/// Interns the rules' constants and orders each rule's joins.
std::vector<CompiledRule> compileRules(const rules::RuleSet& rules, kb::Store& store,
                                       const BuiltinRegistry& builtins);

/// The facts a join reads: several indexes seen as one set. A source may hide the facts of an
/// exclusion index (DRed's over-deleted facts are hidden from the derived graph).
class FactView {
 public:
  void add(const kb::TripleIndex* index, const kb::TripleIndex* excluded = nullptr) {
    sources_.push_back({index, excluded});
  }
  bool contains(const kb::Triple& t) const {
    for (const auto& s : sources_)
      if (s.index->contains(t) && !(s.excluded && s.excluded->contains(t))) return true;
    return false;
  }
  template <typename Fn>
  bool forEach(const kb::TriplePattern& q, Fn&& fn) const {  // fn returns false to stop
    kb::Triple t;
    for (const auto& s : sources_) {
      auto c = s.index->match(q);
      while (c.next(t)) {
        if (s.excluded && s.excluded->contains(t)) continue;
        if (!fn(t)) return false;
      }
    }
    return true;
  }
  std::size_t estimate(const kb::TriplePattern& q) const {
    std::size_t n = 0;
    for (const auto& s : sources_) n += s.index->estimate(q);
    return n;
  }
  bool any(const kb::TriplePattern& q) const {
    return !forEach(q, [](const kb::Triple&) { return false; });
  }

 private:
  struct Source {
    const kb::TripleIndex* index;
    const kb::TripleIndex* excluded;
  };
  std::vector<Source> sources_;
};

/// Evaluates a compiled rule's body: every complete binding goes to `onMatch(row)`.
/// With `delta`, body atom `deltaAtom` ranges over `delta` only and the atoms before it (in rule
/// order) skip facts of `delta` (semi-naive evaluation); `row` may hold initial bindings.
/// Where each Skolem node came from: the arguments of the makeSkolem call that made it, so
/// that a conclusion about a Skolem node can be traced back to the bindings that produced it.
using SkolemOrigins = std::unordered_map<kb::TermId, std::vector<kb::TermId>>;

/// A FactView as the FactSource that graph-reading builtins see.
class FactViewSource : public FactSource {
 public:
  explicit FactViewSource(const FactView& view) : view_(view) {}
  void match(const kb::TriplePattern& q,
             const std::function<bool(const kb::Triple&)>& fn) const override {
    view_.forEach(q, fn);
  }

 private:
  const FactView& view_;
};

class Joiner {
 public:
  Joiner(kb::Dictionary& dict, const FactView& all, SkolemOrigins* origins = nullptr)
      : dict_(dict), all_(all), source_(all), origins_(origins) {}

  template <typename OnMatch>
  void run(const CompiledRule& rule, const kb::TripleIndex* delta, std::size_t deltaAtom,
           std::vector<kb::TermId>& row, OnMatch&& onMatch) {
    rule_ = &rule;
    delta_ = delta;
    deltaAtom_ = deltaAtom;
    if (hasAnAtomWithoutFacts(rule, row)) return;
    const auto& plan = delta ? rule.plans[deltaAtom] : rule.plans.back();
    forgetProbes(plan.size());
    step(plan, 0, row, onMatch);
  }
  /// Evaluates the body with `row` already binding some variables (a conclusion to check):
  /// the join starts from the atom with the fewest facts for the values bound now, known only
  /// at this point (rdfs9 checking "x is a Thing" should start from x's few types, not from the
  /// thousands of subclasses of Thing).
  template <typename OnMatch>
  void runBound(const CompiledRule& rule, std::vector<kb::TermId>& row, OnMatch&& onMatch) {
    rule_ = &rule;
    delta_ = nullptr;
    deltaAtom_ = 0;
    forgetProbes(rule.body.size() + rule.builtins.size());
    std::size_t best = rule.body.size();
    std::size_t bestSize = 0;
    for (std::size_t i = 0; i < rule.body.size(); ++i) {
      const Atom& a = rule.body[i];
      kb::TriplePattern q{lookupValue(a.s, row), lookupValue(a.p, row), lookupValue(a.o, row)};
      std::size_t size = all_.estimate(q);
      if (best == rule.body.size() || size < bestSize) {
        best = i;
        bestSize = size;
      }
    }
    step(rule.plans[best], 0, row, onMatch);
  }

 private:
  // A body atom that nothing matches, whatever the other atoms bind (RDFS's (?p rdfs:domain ?c)
  // on data without domains), makes the rule fire never: one index range each, before walking
  // a delta of a million facts to probe it for each. The delta atom looks at the delta only.
  bool hasAnAtomWithoutFacts(const CompiledRule& rule, const std::vector<kb::TermId>& row) const {
    for (std::size_t i = 0; i < rule.body.size(); ++i) {
      const Atom& a = rule.body[i];
      kb::TriplePattern q{lookupValue(a.s, row), lookupValue(a.p, row), lookupValue(a.o, row)};
      const bool fromDelta = delta_ && i == deltaAtom_;
      if ((fromDelta ? delta_->estimate(q) : all_.estimate(q)) == 0) return true;
    }
    return false;
  }

  kb::TermId value(const Slot& s, const std::vector<kb::TermId>& row) const {
    return s.isVar ? row[s.var] : s.id;
  }
  // The id to look up in an index: a scratch number becomes its dictionary id, if any.
  kb::TermId lookupValue(const Slot& s, const std::vector<kb::TermId>& row) const {
    return scratch_.find(dict_, value(s, row));
  }

  template <typename OnMatch>
  void step(const std::vector<Step>& plan, std::size_t k, std::vector<kb::TermId>& row,
            OnMatch& onMatch) {
    if (k == plan.size()) {
      for (auto v : rule_->reportedVars)
        if (NumberScratch::isScratch(row[v])) row[v] = scratch_.intern(dict_, row[v]);
      onMatch(row);
      return;
    }
    const Step& st = plan[k];
    if (!st.atom) {
      runBuiltin(rule_->builtins[st.index], plan, k, row, onMatch);
      return;
    }
    const Atom& a = rule_->body[st.index];
    kb::TriplePattern q{lookupValue(a.s, row), lookupValue(a.p, row), lookupValue(a.o, row)};
    bool bindS = a.s.isVar && q.s == kb::kAny;
    bool bindP = a.p.isVar && q.p == kb::kAny;
    bool bindO = a.o.isVar && q.o == kb::kAny;
    bool fromDelta = delta_ && st.index == deltaAtom_;
    bool skipDelta = delta_ && st.index < deltaAtom_;
    auto visit = [&](const kb::Triple& t) {
      if (skipDelta && delta_->contains(t)) return true;
      if (bindS) row[a.s.var] = t.s;
      if (bindP) {
        if (bindS && a.p.var == a.s.var && t.p != t.s) return true;
        row[a.p.var] = t.p;
      }
      if (bindO) {
        if ((bindS && a.o.var == a.s.var && t.o != t.s) ||
            (bindP && a.o.var == a.p.var && t.o != t.p))
          return true;
        row[a.o.var] = t.o;
      }
      step(plan, k + 1, row, onMatch);
      return true;
    };
    if (fromDelta) {
      auto c = delta_->match(q);
      kb::Triple t;
      while (c.next(t)) visit(t);
    } else if (k == 0) {
      all_.forEach(q, visit);
    } else {
      // Consecutive probes at one step often ask the same (the delta walks in index order:
      // RDFS's types of one class in a row, each probing that class's superclasses), and the
      // facts do not change during a join: the last probe's matches are replayed.
      Probe& probe = probes_[k];
      if (!probe.valid || probe.q.s != q.s || probe.q.p != q.p || probe.q.o != q.o) {
        probe.hits.clear();
        all_.forEach(q, [&](const kb::Triple& t) {
          probe.hits.push_back(t);
          return true;
        });
        probe.q = q;
        probe.valid = true;
      }
      for (std::size_t h = 0; h < probe.hits.size(); ++h) visit(probe.hits[h]);
    }
    if (bindS) row[a.s.var] = kb::kAny;
    if (bindP) row[a.p.var] = kb::kAny;
    if (bindO) row[a.o.var] = kb::kAny;
  }

  template <typename OnMatch>
  void runBuiltin(const Builtin& b, const std::vector<Step>& plan, std::size_t k,
                  std::vector<kb::TermId>& row, OnMatch& onMatch) {
    if (b.role == rules::BuiltinRole::Negation) {
      kb::TriplePattern q{lookupValue(b.args[0], row), lookupValue(b.args[1], row),
                          b.args.size() > 2 ? lookupValue(b.args[2], row) : kb::kAny};
      if (!all_.any(q)) step(plan, k + 1, row, onMatch);
      return;
    }
    // Arguments and newly bound variables on the stack: builtins run once per partial match.
    constexpr std::size_t kInline = 8;
    std::array<kb::TermId, kInline> inlineArgs;
    std::vector<kb::TermId> heapArgs;
    if (b.args.size() > kInline) heapArgs.resize(b.args.size());
    std::span<kb::TermId> args = b.args.size() > kInline
                                     ? std::span<kb::TermId>(heapArgs)
                                     : std::span<kb::TermId>(inlineArgs.data(), b.args.size());
    for (std::size_t i = 0; i < args.size(); ++i) {
      args[i] = value(b.args[i], row);
      if (!b.numeric) args[i] = scratch_.intern(dict_, args[i]);
    }
    std::size_t mark = scratch_.mark();
    BuiltinCall call{dict_, args, b.numeric ? &scratch_ : nullptr, &source_};
    if (!(*b.fn)(call)) {
      scratch_.release(mark);
      return;
    }
    if (origins_ && b.role == rules::BuiltinRole::Skolem && args[0] != kb::kAny &&
        value(b.args[0], row) == kb::kAny && !origins_->count(args[0]))
      origins_->emplace(args[0], std::vector<kb::TermId>(args.begin() + 1, args.end()));
    std::array<std::uint32_t, kInline> inlineBound;
    std::vector<std::uint32_t> heapBound;
    std::size_t boundCount = 0;
    for (std::size_t i = 0; i < args.size(); ++i)
      if (b.args[i].isVar && row[b.args[i].var] == kb::kAny && args[i] != kb::kAny) {
        row[b.args[i].var] = args[i];
        if (boundCount < kInline)
          inlineBound[boundCount] = b.args[i].var;
        else
          heapBound.push_back(b.args[i].var);
        ++boundCount;
      }
    step(plan, k + 1, row, onMatch);
    for (std::size_t i = 0; i < boundCount; ++i)
      row[i < kInline ? inlineBound[i] : heapBound[i - kInline]] = kb::kAny;
    scratch_.release(mark);
  }

  struct Probe {
    kb::TriplePattern q;
    std::vector<kb::Triple> hits;
    bool valid = false;
  };
  void forgetProbes(std::size_t steps) {
    if (probes_.size() < steps) probes_.resize(steps);
    for (auto& p : probes_) p.valid = false;
  }

  kb::Dictionary& dict_;
  const FactView& all_;
  FactViewSource source_;
  std::vector<Probe> probes_;  // per plan step: the last probe and its matches
  NumberScratch scratch_;
  SkolemOrigins* origins_;
  const CompiledRule* rule_ = nullptr;
  const kb::TripleIndex* delta_ = nullptr;
  std::size_t deltaAtom_ = 0;
};

}  // namespace ontoplan::reasoner::detail
