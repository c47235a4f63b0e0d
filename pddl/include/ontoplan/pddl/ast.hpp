#pragma once
// The PDDL2.1 abstract syntax: domains, problems, their conditions, effects and numeric
// expressions, as written (names lower-cased, as PDDL is case-insensitive), with positions.
#include <optional>
#include <string>
#include <vector>

namespace ontoplan::pddl {

/// Where a construct starts in its file (1-based line and column; 0 when built in code).
struct SourcePos {
  unsigned line = 0, column = 0;
};

/// A name with its type, as in `?from ?to - waypoint` or `auv1 - vehicle`. An empty `types` is
/// the type `object`; more than one type is `(either t1 t2)`.
struct TypedName {
  std::string name;
  std::vector<std::string> types;
  SourcePos pos;
};

/// A variable (`?x`, name without '?') or a constant or object name.
struct Term {
  bool isVariable = false;
  std::string name;
  SourcePos pos;
};

/// `(name args...)`: a predicate in conditions and effects, a function in expressions.
struct Atom {
  std::string name;
  std::vector<Term> args;
  SourcePos pos;
};

/// A numeric expression: a number, a function application, `?duration`, `total-time`, or an
/// arithmetic operation on sub-expressions (`-` with one operand negates).
struct Expr {
  enum class Kind { Number, Fluent, Duration, TotalTime, Add, Sub, Mul, Div, Negate };
  Kind kind = Kind::Number;
  double number = 0;
  std::string numberText;  // the number as written, so that writing it back is exact
  Atom fluent;
  std::vector<Expr> args;
  SourcePos pos;
};

enum class Comparison { Less, LessEqual, Equal, GreaterEqual, Greater };

/// When a part of a durative action holds or happens.
enum class TimeSpec { None, AtStart, OverAll, AtEnd };

/// A goal description: the logical connectives and quantifiers of PDDL2.1, atoms, equality of
/// terms, numeric comparisons, and (in durative actions) the time specifier of a sub-condition.
struct Condition {
  enum class Kind { And, Or, Not, Imply, Exists, Forall, Atom, Equal, Compare, Timed };
  Kind kind = Kind::And;
  std::vector<Condition> children;    // And, Or, Not (1), Imply (2), Exists/Forall (1), Timed (1)
  std::vector<TypedName> variables;   // Exists, Forall
  Atom atom;                          // Atom
  Term left, right;                   // Equal
  Comparison op = Comparison::Equal;  // Compare
  std::vector<Expr> operands;         // Compare (2)
  TimeSpec time = TimeSpec::None;     // Timed
  SourcePos pos;
};

/// An effect: conjunction, add and delete of atoms, universal and conditional effects,
/// numeric updates, and (in durative actions) the time of a sub-effect.
struct Effect {
  enum class Kind {
    And,
    Add,
    Delete,
    Forall,
    When,
    Assign,
    Increase,
    Decrease,
    ScaleUp,
    ScaleDown,
    Timed
  };
  Kind kind = Kind::And;
  std::vector<Effect> children;      // And, Forall (1), When (1), Timed (1)
  std::vector<TypedName> variables;  // Forall
  Condition condition;               // When
  Atom atom;                         // Add, Delete; the fluent of an update
  Expr value;                        // updates
  TimeSpec time = TimeSpec::None;    // Timed
  SourcePos pos;
};

/// One constraint on ?duration: `(= ?duration e)`, `(<= ?duration e)`, `(>= ?duration e)`.
struct DurationConstraint {
  Comparison op = Comparison::Equal;
  Expr value;
  SourcePos pos;
};

/// An instantaneous action (`:action`) or a durative one (`:durative-action`).
struct Action {
  std::string name;
  bool durative = false;
  std::vector<TypedName> parameters;
  std::vector<DurationConstraint> duration;  // durative only
  std::optional<Condition> condition;        // :precondition or :condition
  std::optional<Effect> effect;
  SourcePos pos;
};

struct PredicateDecl {
  std::string name;
  std::vector<TypedName> parameters;
  SourcePos pos;
};

struct FunctionDecl {
  std::string name;
  std::vector<TypedName> parameters;
  std::string type = "number";
  SourcePos pos;
};

struct Domain {
  std::string name;
  std::vector<std::string> requirements;  // without ':'
  std::vector<TypedName> types;           // a type and its parents
  std::vector<TypedName> constants;
  std::vector<PredicateDecl> predicates;
  std::vector<FunctionDecl> functions;
  std::vector<Action> actions;
  std::string file;
};

/// One element of :init: a fact, a numeric fluent's value `(= (f args) v)`, or a timed initial
/// literal `(at t fact)` / `(at t (not fact))`.
struct InitElement {
  enum class Kind { Fact, FluentValue, Timed };
  Kind kind = Kind::Fact;
  Atom atom;
  double value = 0;  // FluentValue
  std::string valueText;
  double time = 0;  // Timed
  std::string timeText;
  bool negated = false;  // Timed
  SourcePos pos;
};

struct Metric {
  bool minimize = true;
  Expr expression;
  SourcePos pos;
};

struct Problem {
  std::string name;
  std::string domain;
  std::vector<std::string> requirements;
  std::vector<TypedName> objects;
  std::vector<InitElement> init;
  std::optional<Condition> goal;
  std::optional<Metric> metric;
  std::string file;
};

}  // namespace ontoplan::pddl
