#pragma once
// Ground states and the evaluation of conditions, expressions and effects in them (internal to
// pddl/, used by the validator).
#include <map>
#include <set>
#include <string>
#include <vector>

#include "ontoplan/pddl/ast.hpp"

namespace ontoplan::pddl::detail {

/// How far a numeric condition (>=, <=, =) may miss its bound and hold: VAL's absolute 0.0001
/// (its Comparison::evaluateAtPointError), whatever the plan tolerance.
constexpr double kNumericSlack = 0.0001;

/// Facts and fluent values, keyed by their ground text: "at auv0 wp1".
struct WorldState {
  std::set<std::string> facts;
  std::map<std::string, double> fluents;
};

/// Variable name -> object name.
using Bindings = std::map<std::string, std::string>;

/// What the events of one happening do: facts added and deleted, numeric updates.
struct Changes {
  struct Update {
    std::string fluent;
    Effect::Kind kind;
    double value;
  };
  std::vector<std::string> adds, deletes;
  std::vector<Update> updates;
};

/// A ground fact or fluent an event reads or writes, for interference checks.
struct Footprint {
  std::set<std::string> reads, adds, deletes, updates, additive;
};

/// Evaluates the parts of a domain over ground states.
class Evaluator {
 public:
  Evaluator(const Domain& d, const Problem& p);

  std::string ground(const Atom& a, const Bindings& b) const;
  /// Whether `c` holds; on false, `why` says which part failed and what the values were.
  bool holds(const Condition& c, const WorldState& s, Bindings& b, double duration,
             std::string* why) const;
  /// The value of `e`; throws std::runtime_error for a fluent without a value.
  double value(const Expr& e, const WorldState& s, const Bindings& b, double duration,
               double totalTime = 0) const;
  /// The effects of `e` at time `when` (None for instantaneous actions), evaluated in `s`.
  void collect(const Effect& e, const WorldState& s, Bindings& b, double duration, TimeSpec when,
               Changes& out) const;
  /// The parts of a durative action's condition at one time.
  static std::vector<const Condition*> timed(const Condition* c, TimeSpec when);
  /// Facts and fluents a condition reads and an effect writes (for interference). A
  /// conditional effect counts, with its condition, only when the condition holds in `s` (the
  /// state before the happening), as it is only then that it happens.
  void footprint(const Condition& c, Bindings& b, Footprint& f) const;
  void footprint(const Effect& e, const WorldState& s, Bindings& b, double duration, TimeSpec when,
                 Footprint& f) const;
  /// Fluents an expression reads.
  void footprint(const Expr& e, const Bindings& b, Footprint& f) const;

  std::vector<std::string> objectsOf(const std::vector<std::string>& types) const;
  bool hasType(const std::string& object, const std::vector<std::string>& types) const;

 private:
  template <typename Fn>
  bool forEachBinding(const std::vector<TypedName>& vars, std::size_t k, Bindings& b,
                      Fn&& fn) const;

  const Domain& d_;
  std::map<std::string, std::vector<std::string>> objectTypes_;
};

}  // namespace ontoplan::pddl::detail
