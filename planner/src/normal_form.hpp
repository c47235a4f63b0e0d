#pragma once
// Conditions in disjunctive normal form and effects as flat lists, with quantifiers expanded
// over the objects (internal to the grounder).
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "ontoplan/pddl/ast.hpp"

namespace ontoplan::planner::detail {

/// One literal of a condition, with when it must hold.
struct Literal {
  enum class Kind { Atom, Equal, Compare };
  Kind kind = Kind::Atom;
  bool positive = true;
  pddl::TimeSpec time = pddl::TimeSpec::None;
  pddl::Atom atom;                                // Atom
  pddl::Term left, right;                         // Equal
  pddl::Comparison op = pddl::Comparison::Equal;  // Compare
  std::vector<pddl::Expr> operands;               // Compare (2)
  pddl::SourcePos pos;
};

/// A conjunction of literals: one disjunct.
using Clause = std::vector<Literal>;

/// An add, delete or numeric update, with when it happens.
struct FlatEffect {
  pddl::Effect::Kind kind = pddl::Effect::Kind::Add;
  pddl::TimeSpec time = pddl::TimeSpec::None;
  pddl::Atom atom;
  pddl::Expr value;
  pddl::SourcePos pos;
};

/// A language feature the planner does not handle, with where it was written.
struct UnsupportedFeature : std::runtime_error {
  UnsupportedFeature(const pddl::SourcePos& p, const std::string& what)
      : std::runtime_error(what), pos(p) {}
  pddl::SourcePos pos;
};

/// Variable -> object, for the variables of quantifiers.
using Substitution = std::map<std::string, std::string>;

/// Normalises conditions and effects. `objectsOf` lists, for each typed variable, the names
/// of the objects of its type.
class NormalForm {
 public:
  using ObjectsOf =
      std::function<std::vector<std::vector<std::string>>(const std::vector<pddl::TypedName>&)>;
  explicit NormalForm(ObjectsOf objectsOf) : objectsOf_(std::move(objectsOf)) {}

  /// The disjuncts of `c` (negated when `negated`); throws UnsupportedFeature past 256.
  std::vector<Clause> dnf(const pddl::Condition& c, pddl::TimeSpec time, bool negated,
                          const Substitution& s) const;
  /// Appends the effects of `e`; throws UnsupportedFeature on conditional effects.
  void flatten(const pddl::Effect& e, pddl::TimeSpec time, const Substitution& s,
               std::vector<FlatEffect>& out) const;

 private:
  std::vector<Clause> conjunction(std::vector<std::vector<Clause>> parts,
                                  const pddl::SourcePos& pos) const;
  /// Calls fn with the substitution extended by every combination of objects for `vars`.
  void forEachBinding(const std::vector<pddl::TypedName>& vars, const Substitution& s,
                      const std::function<void(const Substitution&)>& fn) const;
  ObjectsOf objectsOf_;
};

pddl::Term substitute(pddl::Term t, const Substitution& s);
pddl::Atom substitute(pddl::Atom a, const Substitution& s);
pddl::Expr substitute(pddl::Expr e, const Substitution& s);

}  // namespace ontoplan::planner::detail
