#pragma once
// From the knowledge base to a planning problem: the only place where kb/ meets PDDL.
#include <string>
#include <string_view>
#include <vector>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/compiler/action_role.hpp"
#include "ontoplan/kb/prefix_map.hpp"
#include "ontoplan/kb/store.hpp"
#include "ontoplan/pddl/ast.hpp"

namespace ontoplan::pddl {

/// How a domain's objects, facts, fluents, goals and metric come out of the store, as a
/// text file of lines (`#` comments, `\` continues a line):
/// ```
///   @prefix auv: <http://ontoplan.org/auv#>.
///   object vehicle (?x rdf:type auv:Vehicle)          one PDDL type, a pattern binding ?x
///   fact (at ?v ?w) (?v auv:at ?w)                     an atom, a pattern binding its variables
///   value (distance ?a ?b) (?e auv:edgeFrom ?a) ...    a fluent; the pattern also binds ?value
///   default (observed ?ip) 0                           for every argument tuple with no value
///   goal (>= (observed ?ip) 1) (?ip rdf:type auv:InspectionGoal)
///   metric minimize (total-time)
///   name rdfs:label                                    object names from this property
///   action do_hover_fast move vehicle=?v from=?from to=?to ends=near   (see ActionRole)
/// ```
/// Patterns are rule bodies (kb/pattern_parser.hpp); templates use the domain's names.
struct KbMapping {
  struct Entry {
    enum class Kind { Object, Fact, Value, Default, Goal };
    Kind kind;
    std::string type;                    // Object
    std::string templateText;            // Fact, Value, Default, Goal
    std::string name;                    // predicate or function of a Fact, Value, Default
    std::vector<std::string> arguments;  // of a Fact, Value, Default template (?v or constant)
    std::string pattern;                 // Object, Fact, Value, Goal
    double defaultValue = 0;             // Default
    unsigned line = 0;
  };
  std::vector<Entry> entries;
  /// What each action is to the executor, in the order the file declares them (the compiler
  /// does not read them).
  std::vector<ActionRole> actions;
  std::string metric;        // e.g. "minimize (total-time)"; empty: none
  std::string nameProperty;  // IRI; empty: names from IRIs
  kb::PrefixMap prefixes;
  std::string file;
};

/// Parses and checks a mapping against its domain: unknown keywords, predicates, functions and
/// types, wrong arity, template variables the pattern does not bind, malformed patterns; all
/// reported at once as base::InputError with file:line:column.
KbMapping parseMapping(std::string_view text, const Domain& domain,
                       std::string_view file = "<mapping>");
KbMapping parseMappingFile(const std::string& path, const Domain& domain);

struct CompiledProblem {
  Problem problem;  // parsed back from `text` and checked against the domain
  std::string text;
  /// What could not be carried over, said out loud: instances without a PDDL type that facts
  /// mention, fluents given two values, static domain symbols nothing maps.
  /// Each at the mapping line (or the domain's declaration) it comes from.
  std::vector<base::Diagnostic> warnings;
};

/// The problem for `domain` from the store's current (asserted and derived) triples. Objects,
/// init facts and goals are sorted, so the same store gives the same bytes.
CompiledProblem compileProblem(const kb::Store& store, const Domain& domain,
                               const KbMapping& mapping, const std::string& problemName);

}  // namespace ontoplan::pddl
