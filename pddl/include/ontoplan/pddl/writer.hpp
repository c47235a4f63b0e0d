#pragma once
// Writing PDDL: deterministic, readable text that POPF, OPTIC and VAL load.
#include <string>

#include "ontoplan/pddl/ast.hpp"

namespace ontoplan::pddl {

/// The domain as PDDL text: sections in the standard order, two-space indentation, one
/// predicate, function, condition or effect per line, numbers as written when they were read.
/// Parsing the text gives back the same domain (positions aside).
std::string writeDomain(const Domain& domain);
std::string writeProblem(const Problem& problem);

/// One expression, condition or effect on a single line (for messages and plans).
std::string toString(const Expr& e);
std::string toString(const Condition& c);
std::string toString(const Atom& a);
/// "<", "<=", "=", ">=" or ">".
const char* toString(Comparison op);

/// A number the way PDDL files carry it: integers without a point, others with the shortest
/// decimal form that reads back exactly.
std::string formatNumber(double v);

}  // namespace ontoplan::pddl
