#pragma once
// Forward chaining over a store: materialisation, incremental maintenance, explanations.
#include <atomic>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "ontoplan/base/memory.hpp"
#include "ontoplan/kb/store.hpp"
#include "ontoplan/reasoner/builtins.hpp"
#include "ontoplan/rules/ast.hpp"

namespace ontoplan::reasoner {

struct ReasonerOptions {
  /// Stops a closure that would grow past this many derived triples (makeSkolem chains can be
  /// infinite) with DerivationLimitExceeded.
  std::size_t maxDerived = 20'000'000;
  /// Stops reasoning with MemoryLimitExceeded once the process holds this many MB (a rule that
  /// doubles a string with strConcat passes any count of triples); 0: no limit.
  std::size_t memoryLimitMB = base::defaultMemoryLimitMB();
  /// Set from elsewhere (another thread, a signal handler) to stop reasoning with
  /// ReasoningInterrupted.
  const std::atomic<bool>* interrupt = nullptr;
};

/// Thrown when a limit stops reasoning (this class: the derivation limit); the store is left
/// as it was.
class DerivationLimitExceeded : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
class MemoryLimitExceeded : public DerivationLimitExceeded {
 public:
  using DerivationLimitExceeded::DerivationLimitExceeded;
};
class ReasoningInterrupted : public DerivationLimitExceeded {
 public:
  using DerivationLimitExceeded::DerivationLimitExceeded;
};

struct ReasonerStats {
  std::size_t derivedAdded = 0;
  std::size_t derivedRemoved = 0;
  std::size_t rounds = 0;
  double seconds = 0;
};

/// One way a derived triple follows: the rule and the facts that matched its body.
struct Justification {
  kb::Triple conclusion;
  std::string rule;
  std::vector<kb::Triple> premises;
};

/// The forward-chaining reasoner. Rules compile to join plans over the store's indexes and run
/// semi-naively to a fixpoint, stratum by stratum (a stratum reads the negated predicates of
/// lower strata only). The store's derived graph holds exactly what the rules conclude from the
/// asserted graph. Once attached, every commit that changes asserted triples is followed by one
/// commit of the derived changes: additions run semi-naively from the new facts; removals use
/// DRed (over-delete what a removed fact supported, then re-derive what still has support).
/// With negation (noValue) this runs stratum by stratum: a fact that appears below blocks the
/// rule instances it negates (their conclusions are over-deleted), one that vanishes unblocks
/// them (they are derived). If that
/// follow-up fails (DerivationLimitExceeded), the exception leaves the commit() that triggered
/// it: the asserted change is committed, the derived graph is left as it was.
class Reasoner {
 public:
  Reasoner(kb::Store& store, rules::RuleSet rules,
           BuiltinRegistry builtins = BuiltinRegistry::standard(), ReasonerOptions options = {});
  ~Reasoner();
  Reasoner(const Reasoner&) = delete;
  Reasoner& operator=(const Reasoner&) = delete;

  /// Recomputes the derived graph from the asserted one, committing the difference.
  ReasonerStats materialize();
  /// Follows every later commit of asserted triples (see above).
  void attach();
  void detach();
  const ReasonerStats& lastStats() const { return last_; }

  /// A derivation of `t` down to asserted facts: the justification of `t` first, then one for
  /// each derived premise, depth first, each fact explained once; never a circular support.
  /// Empty when `t` is asserted or not derived.
  std::vector<Justification> why(const kb::Triple& t) const;

  std::size_t ruleCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  ReasonerStats last_;
};

}  // namespace ontoplan::reasoner
