#pragma once
// The checked form of a rule file: rules whose terms are resolved RDF terms or variables.
#include <string>
#include <vector>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/kb/prefix_map.hpp"
#include "ontoplan/kb/term.hpp"

namespace ontoplan::rules {

using base::SourcePos;

/// A variable (?x) or a constant term, resolved: CURIEs are already expanded. A functor such as
/// `f(?a, 'x')` (Jena's structured value) appears in the reader's output only: the resolver
/// rewrites it into a variable and a builtin that builds or takes apart the functor literal.
struct RuleTerm {
  bool isVariable = false;
  std::string var;    // without '?'
  kb::Term constant;  // when not a variable
  SourcePos pos;
  bool isFunctor = false;
  std::string functor;                // its name
  std::vector<RuleTerm> functorArgs;  // plain terms (functors do not nest)
  std::string text() const { return isVariable ? "?" + var : constant.toNTriples(); }
};

/// A body or head clause: a triple pattern (s p o) or a builtin call name(args...).
struct Clause {
  enum class Kind { Triple, Builtin };
  Kind kind = Kind::Triple;
  RuleTerm s, p, o;            // Triple
  std::string builtin;         // Builtin
  std::vector<RuleTerm> args;  // Builtin
  SourcePos pos;
};

/// A forward rule: when every body clause holds, the head clauses are asserted as derived.
/// Example (Jena syntax): [sco: (?x rdf:type ?a) (?a rdfs:subClassOf ?b) -> (?x rdf:type ?b)]
struct Rule {
  std::string name;  // "" when the rule has none; diagnostics then use file:line
  std::vector<Clause> body, head;
  SourcePos pos;
  std::string label() const;
};

/// Every rule of a file and of the files it includes, in order, with the prefixes declared.
struct RuleSet {
  std::vector<Rule> rules;
  kb::PrefixMap prefixes;
  std::vector<std::string> files;  // the file and its includes, in load order
  /// The text of each file read for an `@include`, by the path it was read from (as in
  /// `files`): with the main text, all that is needed to read the rules again (IncludeReader).
  std::vector<std::pair<std::string, std::string>> included;
};

}  // namespace ontoplan::rules
