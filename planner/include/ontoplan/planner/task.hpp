#pragma once
// The ground planning task: what the grounder makes of a PDDL domain and problem, and what
// search and heuristic work on. Facts and fluents are numbered; static ones are folded away.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "ontoplan/pddl/ast.hpp"

namespace ontoplan::planner {

using FactId = std::uint32_t;
using FluentId = std::uint32_t;

/// A ground numeric expression over the task's fluents, as a tree in one vector (root last).
/// Static fluents are already numbers. An undefined value is NaN and stays NaN.
struct NumExpr {
  enum class Op : std::uint8_t { Const, Fluent, Duration, Add, Sub, Mul, Div, Neg };
  struct Node {
    Op op = Op::Const;
    std::uint32_t a = 0, b = 0;  // children (node indexes), or the fluent id for Fluent
    double value = 0;            // Const
  };
  std::vector<Node> nodes;

  static NumExpr constant(double v);
  bool isConstant() const { return nodes.size() == 1 && nodes[0].op == Op::Const; }
  double constantValue() const { return nodes.back().value; }
  bool readsDuration() const;
  /// The fluents it reads, without repeats.
  std::vector<FluentId> fluents() const;
};

/// The value of `e` with fluent values `values` and `?duration` = `duration`.
double evaluate(const NumExpr& e, const std::vector<double>& values,
                double duration = std::numeric_limits<double>::quiet_NaN());

/// `lhs op rhs` over fluents.
struct NumCondition {
  pddl::Comparison op = pddl::Comparison::Equal;
  NumExpr lhs, rhs;
};

/// Whether a comparison holds (false when either side is undefined).
bool compare(double lhs, pddl::Comparison op, double rhs);
/// Whether the condition holds with these fluent values.
bool holds(const NumCondition& c, const std::vector<double>& values);

/// A conjunction of literals and numeric conditions (ids into Task::numConditions).
struct ConditionSet {
  std::vector<FactId> positive, negative;
  std::vector<std::uint32_t> numeric;
  bool empty() const { return positive.empty() && negative.empty() && numeric.empty(); }
};

/// An update of one fluent.
struct NumEffect {
  pddl::Effect::Kind kind = pddl::Effect::Kind::Increase;  // Assign, Increase, ..., ScaleDown
  FluentId fluent = 0;
  NumExpr value;
  /// Increases and decreases of one fluent commute with each other (VAL does not call them
  /// interfering); assignments and scalings do not.
  bool isAdditive() const {
    return kind == pddl::Effect::Kind::Increase || kind == pddl::Effect::Kind::Decrease;
  }
};

/// What one snap (start, end, or an instantaneous action) does.
struct EffectSet {
  std::vector<FactId> add, del;
  std::vector<NumEffect> numeric;
  bool adds(FactId f) const { return std::find(add.begin(), add.end(), f) != add.end(); }
  bool deletes(FactId f) const { return std::find(del.begin(), del.end(), f) != del.end(); }
  /// Whether f is false after this snap whatever held before: deleted and not added again.
  bool undoes(FactId f) const { return deletes(f) && !adds(f); }
};

/// One ground action: an instantaneous one uses `atStart` and `startEffects` only.
struct GroundAction {
  std::string name;  // the schema's name
  std::vector<std::string> args;
  bool durative = false;
  ConditionSet atStart, overAll, atEnd;
  EffectSet startEffects, endEffects;
  /// Constraints on ?duration (op and bound), evaluated in the state where it starts.
  std::vector<std::pair<pddl::Comparison, NumExpr>> duration;
  std::string text() const;  // "(name arg1 arg2)"
};

/// A timed initial literal.
struct TimedLiteral {
  double time = 0;
  FactId fact = 0;
  bool add = true;
};

struct Task {
  std::vector<std::string> facts;    // ground text, "at auv0 wp1"
  std::vector<std::string> fluents;  // ground text, "observed ip1"
  std::vector<NumCondition> numConditions;
  std::vector<GroundAction> actions;
  std::vector<FactId> initialFacts;
  std::vector<double> initialValues;        // per fluent; NaN when undefined
  std::vector<TimedLiteral> timedLiterals;  // sorted by time
  ConditionSet goal;
  /// The metric to minimise (a maximised one is negated); none means total-time.
  std::optional<NumExpr> metric;
  bool metricIsTotalTime = true;
  /// Metric expression reads total-time as the fluent with this id (one past the last fluent).
  FluentId totalTimeFluent() const { return static_cast<FluentId>(fluents.size()); }
  /// How grounding went: ground actions before and after pruning, facts folded as static.
  std::size_t staticFacts = 0, staticFluents = 0;
};

/// A readable listing of the task (facts, init, goal, every ground action), for debugging
/// and tests.
std::string describe(const Task& task);
std::string toText(const Task& task, const NumExpr& e);

}  // namespace ontoplan::planner
