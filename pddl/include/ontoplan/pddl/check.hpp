#pragma once
// Static checks of PDDL domains and problems: every name defined, every arity and type right.
#include <vector>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/pddl/ast.hpp"

namespace ontoplan::pddl {

/// Undefined or duplicate types, predicates, functions, constants and variables; wrong arity;
/// an argument whose type does not fit the parameter; a time specifier where it does not
/// belong (a durative action's conditions and effects must all say when); ?duration outside a
/// duration constraint's action; a feature used without its requirement.
std::vector<base::Diagnostic> checkDomain(const Domain& domain);

/// The problem against its domain: domain name, objects and their types, init facts and
/// fluent values, goal, metric.
std::vector<base::Diagnostic> checkProblem(const Problem& problem, const Domain& domain);

/// Whether the problem asks for nothing: no goal, or a conjunction with no part (the empty
/// plan achieves it).
bool hasEmptyGoal(const Problem& problem);

/// Whether type `sub` is `super` or below it (every type is below `object`).
bool isSubtype(const Domain& domain, const std::string& sub, const std::string& super);

}  // namespace ontoplan::pddl
