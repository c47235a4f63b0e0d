#pragma once
// Reading PDDL2.1 domains and problems.
#include <string>
#include <string_view>

#include "ontoplan/pddl/ast.hpp"

namespace ontoplan::pddl {

/// Parses a domain. Requirements supported: :strips :typing :negative-preconditions
/// :disjunctive-preconditions :equality :existential-preconditions :universal-preconditions
/// :quantified-preconditions :conditional-effects :numeric-fluents :fluents :durative-actions
/// :duration-inequalities :timed-initial-literals :adl; anything else (:derived, :constraints,
/// preferences, continuous effects...) is rejected by name. Names are lower-cased. Every
/// problem is reported at once as a base::InputError with file:line:column, including the
/// checks of check.hpp.
Domain parseDomain(std::string_view text, std::string_view file = "<domain>");
Domain parseDomainFile(const std::string& path);

/// Parses a problem and checks it against `domain` (objects, facts, fluents, goal, metric).
Problem parseProblem(std::string_view text, const Domain& domain,
                     std::string_view file = "<problem>");
Problem parseProblemFile(const std::string& path, const Domain& domain);

}  // namespace ontoplan::pddl
