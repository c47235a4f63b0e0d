#include "ontoplan/reasoner/reasoner.hpp"

#include <algorithm>
#include <chrono>
#include <functional>
#include <map>
#include <set>

#include "compiled_rule.hpp"
#include "ontoplan/base/huge_pages.hpp"

namespace ontoplan::reasoner {

using detail::CompiledRule;
using detail::FactView;
using detail::Joiner;
using kb::Triple;
using kb::TripleIndex;

struct Reasoner::Impl {
  kb::Store& store;
  rules::RuleSet rules;
  BuiltinRegistry builtins;
  ReasonerOptions options;
  std::vector<CompiledRule> compiled;
  int strata = 1;
  kb::Store::SubscriptionId hook = 0;
  detail::SkolemOrigins skolems;  // filled as rules make Skolem nodes
  bool committing = false;

  Impl(kb::Store& s, rules::RuleSet r, BuiltinRegistry b, ReasonerOptions o)
      : store(s), rules(std::move(r)), builtins(std::move(b)), options(o) {
    compiled = detail::compileRules(rules, store, builtins);
    for (const auto& c : compiled) {
      strata = std::max(strata, c.stratum + 1);
    }
  }

  // Binds `row` so that head atom `h` becomes `t`; false when it cannot.
  static bool unifyHead(const detail::Atom& h, const Triple& t, std::vector<kb::TermId>& row) {
    auto unify = [&](const detail::Slot& s, kb::TermId v) {
      if (!s.isVar) return s.id == v;
      if (row[s.var] == kb::kAny) row[s.var] = v;
      return row[s.var] == v;
    };
    return unify(h.s, t.s) && unify(h.p, t.p) && unify(h.o, t.o);
  }

  Triple instantiate(const detail::Atom& a, const std::vector<kb::TermId>& row) const {
    auto v = [&](const detail::Slot& s) { return s.isVar ? row[s.var] : s.id; };
    return {v(a.s), v(a.p), v(a.o)};
  }

  // Appends the head triples of a match; with `all`, only those it does not hold yet.
  void collectHeads(const CompiledRule& rule, const std::vector<kb::TermId>& row,
                    const FactView* all, std::vector<Triple>& fresh) const {
    const kb::Dictionary& dict = store.dictionary();
    for (std::size_t i = 0; i < rule.head.size(); ++i) {
      Triple t = instantiate(rule.head[i], row);
      if (rule.headChecked[i] &&
          (dict.kind(t.p) != kb::TermKind::Iri || dict.kind(t.s) == kb::TermKind::Literal))
        continue;  // not an RDF triple (a literal subject, a non-IRI predicate)
      if (!all || !all->contains(t)) fresh.push_back(t);
    }
  }

  // Conclusions of a round, collected unchecked and then sorted, de-duplicated and filtered
  // against the known facts in SPO order: a round repeats many conclusions, and looking each up
  // as it comes is a random access per repetition.
  class Conclusions {
   public:
    Conclusions(const Impl& impl, const FactView& all) : impl_(impl), all_(all) {}
    std::vector<Triple>& buffer() { return items_; }
    // Keeps the buffer bounded; call after each match. A buffer that outgrows its first block
    // gets one of the bound's size at once, on huge pages: no regrowth copies of millions of
    // conclusions, nor a page fault per 4 KiB of them.
    void maybeCompact() {
      if ((++matches_ & 255) == 0) impl_.checkResources();
      if (items_.capacity() - items_.size() < kHeadroom && items_.capacity() < limit_ &&
          items_.size() >= kSmall)
        base::detail::reserveHuge(items_, limit_ + kHeadroom);
      if (items_.size() >= limit_) {
        compact();
        limit_ = std::max(limit_, 2 * items_.size());
      }
    }
    std::vector<Triple> finish() {
      compact();
      return std::move(items_);
    }

   private:
    void compact() {
      kb::radixSortSpo(items_, impl_.store.dictionary().size());
      items_.erase(std::unique(items_.begin(), items_.end()), items_.end());
      std::erase_if(items_, [&](const Triple& t) { return all_.contains(t); });
      impl_.checkLimit(items_.size());
    }
    const Impl& impl_;
    const FactView& all_;
    static constexpr std::size_t kSmall = 1 << 14, kHeadroom = 64;
    std::vector<Triple> items_;
    std::size_t limit_ = 1 << 22;
    std::size_t matches_ = 0;
  };

  // Memory and interruption, asked every few hundred matches and every round.
  void checkResources() const {
    if (options.interrupt && options.interrupt->load(std::memory_order_relaxed))
      throw ReasoningInterrupted("reasoning interrupted");
    if (options.memoryLimitMB > 0 && base::residentBytes() / (1024 * 1024) >= options.memoryLimitMB)
      throw MemoryLimitExceeded(
          "memory limit reached: the process holds more than " +
          std::to_string(options.memoryLimitMB) +
          " MB (a rule may build ever longer terms; --memory sets the limit)");
  }

  void checkLimit(std::size_t derived) const {
    if (derived > options.maxDerived)
      throw DerivationLimitExceeded(
          "derivation limit reached: more than " + std::to_string(options.maxDerived) +
          " derived triples (a rule such as a makeSkolem chain may never terminate; raise the "
          "limit if the closure is really this large)");
  }

  // Semi-naive rounds from `delta` over the rules of `stratum` (or of every stratum when -1):
  // new facts (not in `all`) go into `work`, which `all` must include.
  std::size_t saturate(const FactView& all, TripleIndex& work, std::vector<Triple> delta,
                       int stratum, std::size_t& rounds) {
    kb::Dictionary& dict = store.dictionary();
    Joiner joiner(dict, all, &skolems);
    std::size_t added = 0;
    while (!delta.empty()) {
      ++rounds;
      checkResources();
      TripleIndex deltaIndex;
      deltaIndex.assign(std::move(delta));
      Conclusions conclusions(*this, all);
      for (const auto& rule : compiled) {
        if (stratum >= 0 && rule.stratum != stratum) continue;
        std::vector<kb::TermId> row(rule.vars, kb::kAny);
        for (std::size_t i = 0; i < rule.body.size(); ++i)
          joiner.run(rule, &deltaIndex, i, row, [&](const std::vector<kb::TermId>& r) {
            collectHeads(rule, r, nullptr, conclusions.buffer());
            conclusions.maybeCompact();
          });
      }
      std::vector<Triple> fresh = conclusions.finish();
      added += fresh.size();
      checkLimit(work.size() + fresh.size());
      work.insert(fresh);
      delta = std::move(fresh);
    }
    return added;
  }

  // Naive first round of a stratum: every rule over everything.
  std::vector<Triple> naiveRound(const FactView& all, int stratum) {
    kb::Dictionary& dict = store.dictionary();
    Joiner joiner(dict, all, &skolems);
    Conclusions conclusions(*this, all);
    for (const auto& rule : compiled) {
      if (rule.stratum != stratum) continue;
      std::vector<kb::TermId> row(rule.vars, kb::kAny);
      joiner.run(rule, nullptr, 0, row, [&](const std::vector<kb::TermId>& r) {
        collectHeads(rule, r, nullptr, conclusions.buffer());
        conclusions.maybeCompact();
      });
    }
    return conclusions.finish();
  }

  // The closure of the asserted graph, from scratch.
  TripleIndex closure(std::size_t& rounds) {
    TripleIndex work;
    FactView all;
    all.add(&store.graph(kb::Graph::Asserted));
    all.add(&work);
    for (int s = 0; s < strata; ++s) {
      auto first = naiveRound(all, s);
      ++rounds;
      checkLimit(work.size() + first.size());
      work.insert(first);
      saturate(all, work, std::move(first), s, rounds);
    }
    return work;
  }

  // Commits the difference between the store's derived graph and `target`.
  ReasonerStats commitDerived(std::vector<Triple> add, const std::vector<Triple>& remove) {
    ReasonerStats st;
    auto tx = store.begin();
    tx.addAll(std::move(add), kb::Graph::Derived);  // before the removals: they are disjoint
    for (const auto& t : remove) tx.remove(t, kb::Graph::Derived);
    committing = true;
    try {
      const auto& ev = tx.commit();
      st.derivedAdded = ev.derivedAdded.size();
      st.derivedRemoved = ev.derivedRemoved.size();
    } catch (...) {
      committing = false;
      throw;
    }
    committing = false;
    return st;
  }

  ReasonerStats materialize() {
    std::size_t rounds = 0;
    TripleIndex work = closure(rounds);
    std::vector<Triple> add, remove;
    if (store.graph(kb::Graph::Derived).size() == 0) {
      add = work.triples();  // the usual first run: everything is new
    } else {
      auto target = work.triples();
      auto current = store.triples(kb::Graph::Derived);
      std::set_difference(target.begin(), target.end(), current.begin(), current.end(),
                          std::back_inserter(add));
      std::set_difference(current.begin(), current.end(), target.begin(), target.end(),
                          std::back_inserter(remove));
    }
    auto st = commitDerived(std::move(add), remove);
    st.rounds = rounds;
    return st;
  }

  // Binds the arguments of each makeSkolem whose output the row already holds, from the call
  // that made the node. False when they contradict the row (this rule cannot conclude that).
  bool bindSkolemOrigins(const CompiledRule& rule, std::vector<kb::TermId>& row) const {
    for (const auto& b : rule.builtins) {
      if (b.role != rules::BuiltinRole::Skolem || !b.args[0].isVar) continue;
      kb::TermId node = row[b.args[0].var];
      if (node == kb::kAny) continue;
      auto it = skolems.find(node);
      if (it == skolems.end() || it->second.size() + 1 != b.args.size()) continue;
      for (std::size_t i = 1; i < b.args.size(); ++i) {
        kb::TermId want = it->second[i - 1];
        const auto& slot = b.args[i];
        if (!slot.isVar) {
          if (slot.id != want) return false;
        } else if (row[slot.var] == kb::kAny) {
          row[slot.var] = want;
        } else if (row[slot.var] != want) {
          return false;
        }
      }
    }
    return true;
  }

  // DRed's re-derivation: the candidates that a rule of `stratum` derives in one step from
  // `all`. A candidate whose head binds a variable of the body's atoms (directly, or through
  // the origin of a Skolem node) is checked alone; the others of a rule head are checked
  // together by one evaluation of the rule.
  std::vector<Triple> rederive(const std::vector<Triple>& candidates, const FactView& all,
                               int stratum) {
    Joiner joiner(store.dictionary(), all, &skolems);
    std::set<Triple> pending(candidates.begin(), candidates.end());
    std::vector<Triple> out;
    for (const auto& rule : compiled) {
      if (rule.stratum != stratum) continue;
      for (std::size_t hi = 0; hi < rule.head.size(); ++hi) {
        const auto& h = rule.head[hi];
        std::set<Triple> together;
        for (auto it = pending.begin(); it != pending.end();) {
          std::vector<kb::TermId> row(rule.vars, kb::kAny);
          if (!unifyHead(h, *it, row) || !bindSkolemOrigins(rule, row)) {
            ++it;
            continue;
          }
          bool selective = false;
          for (std::uint32_t v = 0; v < rule.vars; ++v)
            selective = selective || (rule.atomVar[v] && row[v] != kb::kAny);
          if (!selective && !rule.body.empty()) {
            together.insert(*it);
            ++it;
            continue;
          }
          bool found = false;
          joiner.runBound(rule, row, [&](const std::vector<kb::TermId>&) { found = true; });
          if (found) {
            out.push_back(*it);
            it = pending.erase(it);
          } else {
            ++it;
          }
        }
        if (together.empty()) continue;
        std::vector<kb::TermId> row(rule.vars, kb::kAny);
        joiner.run(rule, nullptr, 0, row, [&](const std::vector<kb::TermId>& r) {
          Triple t = instantiate(h, r);
          if (together.erase(t) && pending.erase(t)) out.push_back(t);
        });
      }
    }
    return out;
  }

  static void sortUnique(std::vector<Triple>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }

  // Calls onMatch(rule, row) for each body match of a stratum-`stratum` rule in which a noValue
  // pattern, bound to a fact of `facts`, would be matched by that fact: the rule instances
  // that a new fact blocks (evaluated on the old facts) or a vanished fact unblocks (on the
  // new ones).
  template <typename OnMatch>
  void negationInstances(int stratum, const std::vector<Triple>& facts, const FactView& view,
                         OnMatch&& onMatch) {
    Joiner joiner(store.dictionary(), view, &skolems);
    for (const auto& rule : compiled) {
      if (rule.stratum != stratum || !rule.hasNegation) continue;
      // Only variables that the positive atoms bind may be taken from the fact: a variable
      // that occurs in the noValue alone means "any value" there and must stay free.
      std::vector<bool> positive(rule.vars, false);
      for (const auto& a : rule.body)
        for (const auto* slot : {&a.s, &a.p, &a.o})
          if (slot->isVar) positive[slot->var] = true;
      for (const auto& b : rule.builtins) {
        if (b.role != rules::BuiltinRole::Negation) continue;
        detail::Atom pattern{b.args[0], b.args[1],
                             b.args.size() > 2 ? b.args[2] : detail::Slot{true, rule.vars, 0}};
        for (const auto& f : facts) {
          std::vector<kb::TermId> row(rule.vars + 1, kb::kAny);  // slot rule.vars: "any"
          if (!unifyHead(pattern, f, row)) continue;
          row.pop_back();
          for (std::uint32_t v = 0; v < rule.vars; ++v)
            if (!positive[v]) row[v] = kb::kAny;
          joiner.runBound(rule, row, [&](const std::vector<kb::TermId>& r) { onMatch(rule, r); });
        }
      }
    }
  }

  // DRed's over-deletion: adds to `overdeleted` every derived fact that `frontier` supported,
  // transitively, judged on the facts before the change.
  void overdelete(const FactView& before, std::vector<Triple> frontier, TripleIndex& overdeleted,
                  std::size_t& rounds) {
    const TripleIndex& derived = store.graph(kb::Graph::Derived);
    Joiner joiner(store.dictionary(), before, &skolems);
    while (!frontier.empty()) {
      ++rounds;
      TripleIndex delta;
      delta.assign(frontier);
      std::vector<Triple> next;
      for (const auto& rule : compiled) {
        std::vector<kb::TermId> row(rule.vars, kb::kAny);
        for (std::size_t i = 0; i < rule.body.size(); ++i)
          joiner.run(rule, &delta, i, row, [&](const std::vector<kb::TermId>& r) {
            for (const auto& h : rule.head) {
              Triple t = instantiate(h, r);
              if (derived.contains(t) && !overdeleted.contains(t)) next.push_back(t);
            }
          });
      }
      sortUnique(next);
      overdeleted.insert(next);
      frontier = std::move(next);
    }
  }

  // Incremental maintenance after a commit of asserted triples, stratum by stratum (DRed with
  // stratified negation). For each stratum, in order: (1) over-delete what a fact that is new
  // below now blocks through a noValue; (2) re-derive the over-deleted facts that a rule of
  // this stratum still derives; (3) derive semi-naively from what is new below, from the
  // re-derived facts, and from the rule instances that a vanished fact below unblocks. The
  // strata below are final when a stratum starts, so each noValue reads settled facts.
  ReasonerStats update(const kb::ChangeEvent& ev) {
    std::size_t rounds = 0;
    const TripleIndex& asserted = store.graph(kb::Graph::Asserted);
    const TripleIndex& derived = store.graph(kb::Graph::Derived);
    // The facts before the commit: asserted without its visible additions, plus what it made
    // invisible, plus the derived graph (still as it was).
    TripleIndex addedNow, removedNow;
    addedNow.assign(ev.added);
    removedNow.assign(ev.removed);
    FactView before;
    before.add(&asserted, &addedNow);
    before.add(&removedNow);
    before.add(&derived);

    TripleIndex overdeleted, work;
    overdelete(before, ev.assertedRemoved, overdeleted, rounds);
    std::vector<Triple> assertedAdds;
    for (const auto& t : ev.added)
      if (asserted.contains(t)) assertedAdds.push_back(t);
    std::vector<Triple> decided;  // re-derived already: not a candidate any more
    for (int s = 0; s < strata; ++s) {
      FactView now = currentView(overdeleted, work);
      // Facts of the strata below that are new, and that have vanished.
      std::vector<Triple> newBelow = assertedAdds, goneBelow;
      if (s > 0) {
        for (const auto& t : ev.removed)
          if (!work.contains(t)) goneBelow.push_back(t);
        for (const auto& t : work.triples())
          if (!before.contains(t)) newBelow.push_back(t);
        for (const auto& t : overdeleted.triples())
          if (!work.contains(t) && !asserted.contains(t)) goneBelow.push_back(t);
        sortUnique(newBelow);
        sortUnique(goneBelow);
        // (1) Rule instances a new fact now blocks lose their conclusions.
        std::vector<Triple> blocked;
        negationInstances(s, newBelow, before,
                          [&](const CompiledRule& rule, const std::vector<kb::TermId>& r) {
                            for (const auto& h : rule.head) {
                              Triple t = instantiate(h, r);
                              if (derived.contains(t) && !overdeleted.contains(t))
                                blocked.push_back(t);
                            }
                          });
        sortUnique(blocked);
        overdeleted.insert(blocked);
        overdelete(before, std::move(blocked), overdeleted, rounds);
      }
      // (2) Re-derive: over-deleted facts (and removed asserted ones) that still follow.
      std::vector<Triple> candidates;
      for (const auto& t : overdeleted.triples())
        if (!work.contains(t)) candidates.push_back(t);
      for (const auto& t : ev.assertedRemoved)
        if (!work.contains(t) && !asserted.contains(t)) candidates.push_back(t);
      std::vector<Triple> survivors = rederive(candidates, now, s);
      sortUnique(survivors);
      work.insert(survivors);
      // (3) Derive from what is new: facts below, survivors, unblocked rule instances.
      std::vector<Triple> unblocked;
      if (s > 0)
        negationInstances(s, goneBelow, now,
                          [&](const CompiledRule& rule, const std::vector<kb::TermId>& r) {
                            collectHeads(rule, r, &now, unblocked);
                          });
      sortUnique(unblocked);
      checkLimit(work.size() + unblocked.size());
      work.insert(unblocked);
      std::vector<Triple> delta = std::move(newBelow);
      delta.insert(delta.end(), survivors.begin(), survivors.end());
      delta.insert(delta.end(), unblocked.begin(), unblocked.end());
      sortUnique(delta);
      saturate(now, work, std::move(delta), s, rounds);
    }
    // The new derived graph: (derived - overdeleted) + work.
    auto gone = overdeleted.triples();
    auto back = work.triples();
    std::vector<Triple> remove, add;
    std::set_difference(gone.begin(), gone.end(), back.begin(), back.end(),
                        std::back_inserter(remove));
    for (const auto& t : back)
      if (!derived.contains(t)) add.push_back(t);
    auto st = commitDerived(std::move(add), remove);
    st.rounds = rounds;
    return st;
  }

  // The facts as they stand during an update: asserted, derived minus over-deleted, and the
  // facts (re-)derived so far.
  FactView currentView(const TripleIndex& overdeleted, const TripleIndex& work) const {
    FactView view;
    view.add(&store.graph(kb::Graph::Asserted));
    view.add(&store.graph(kb::Graph::Derived), &overdeleted);
    view.add(&work);
    return view;
  }

  // Follow-up of a commit.
  ReasonerStats onCommit(const kb::ChangeEvent& ev) {
    auto t0 = std::chrono::steady_clock::now();
    // A builtin that reads lists sees facts its rule's atoms do not name: the incremental
    // update cannot tell which of its results a change touches, so the closure is recomputed.
    bool readsGraph = std::any_of(compiled.begin(), compiled.end(),
                                  [](const CompiledRule& r) { return r.readsGraph; });
    ReasonerStats st = readsGraph ? materialize() : update(ev);
    st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return st;
  }

  std::vector<Justification> why(const Triple& t) const;
};

}  // namespace ontoplan::reasoner

namespace ontoplan::reasoner {

// A well-founded derivation of `target`: each derived premise is explained without using a
// fact on the path above it, so the explanation ends in asserted facts (a support cycle such as
// a -> b -> a is never offered as a reason). Depth first; a budget bounds pathological cases.
std::vector<Justification> Reasoner::Impl::why(const Triple& target) const {
  if (!store.isDerived(target)) return {};
  FactView all;
  all.add(&store.graph(kb::Graph::Asserted));
  all.add(&store.graph(kb::Graph::Derived));
  auto& dict = const_cast<kb::Dictionary&>(store.dictionary());
  Joiner joiner(dict, all);
  std::map<Triple, Justification> proven;
  std::set<Triple> path;
  std::size_t budget = 200'000;  // candidate justifications examined
  constexpr std::size_t kCandidatesPerHead = 256;
  std::function<bool(const Triple&)> prove = [&](const Triple& t) -> bool {
    if (store.isAsserted(t) || proven.count(t)) return true;
    if (!store.isDerived(t) || path.count(t) || budget == 0) return false;
    path.insert(t);
    for (const auto& rule : compiled) {
      for (std::size_t hi = 0; hi < rule.head.size(); ++hi) {
        std::vector<kb::TermId> row(rule.vars, kb::kAny);
        if (!unifyHead(rule.head[hi], t, row) || !bindSkolemOrigins(rule, row)) continue;
        std::vector<Justification> candidates;
        joiner.runBound(rule, row, [&](const std::vector<kb::TermId>& r) {
          if (candidates.size() >= kCandidatesPerHead) return;
          Justification j{t, rule.name, {}};
          for (const auto& b : rule.body) j.premises.push_back(instantiate(b, r));
          for (const auto& p : j.premises)
            if (path.count(p)) return;
          candidates.push_back(std::move(j));
        });
        for (auto& j : candidates) {
          if (budget == 0) break;
          --budget;
          if (std::all_of(j.premises.begin(), j.premises.end(), prove)) {
            proven.emplace(t, std::move(j));
            path.erase(t);
            return true;
          }
        }
      }
    }
    path.erase(t);
    return false;
  };
  if (!prove(target)) return {};
  std::vector<Justification> out;
  std::set<Triple> emitted;
  std::vector<Triple> todo{target};
  while (!todo.empty()) {
    Triple t = todo.back();
    todo.pop_back();
    auto it = proven.find(t);
    if (it == proven.end() || !emitted.insert(t).second) continue;
    out.push_back(it->second);
    for (auto p = it->second.premises.rbegin(); p != it->second.premises.rend(); ++p)
      todo.push_back(*p);
  }
  return out;
}

Reasoner::Reasoner(kb::Store& store, rules::RuleSet rules, BuiltinRegistry builtins,
                   ReasonerOptions options)
    : impl_(std::make_unique<Impl>(store, std::move(rules), std::move(builtins), options)) {}

Reasoner::~Reasoner() {
  detach();
}

ReasonerStats Reasoner::materialize() {
  auto t0 = std::chrono::steady_clock::now();
  last_ = impl_->materialize();
  last_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return last_;
}

void Reasoner::attach() {
  if (impl_->hook) return;
  impl_->hook = impl_->store.addCommitHook([this](const kb::ChangeEvent& ev) {
    if (impl_->committing || !ev.changesAsserted()) return;
    last_ = impl_->onCommit(ev);
  });
}

void Reasoner::detach() {
  if (!impl_->hook) return;
  impl_->store.unsubscribe(impl_->hook);
  impl_->hook = 0;
}

std::vector<Justification> Reasoner::why(const kb::Triple& t) const {
  return impl_->why(t);
}

std::size_t Reasoner::ruleCount() const {
  return impl_->compiled.size();
}

}  // namespace ontoplan::reasoner
