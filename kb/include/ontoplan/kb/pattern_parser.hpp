#pragma once
// The textual form of a basic graph pattern, as in a Jena rule body.
#include <array>
#include <string_view>
#include <vector>

#include "ontoplan/kb/query.hpp"

namespace ontoplan::kb {

/// Parses triple patterns and comparison builtins, separated by spaces or commas:
///   (?x rdf:type ex:Pillar) (?x ex:radius ?r) lessThan(?r, 2)
/// Terms: `?var`, `<iri>`, `prefix:local`, `_:label`, strings in double or single quotes,
/// typed `"v"^^xsd:double` or tagged `"t"@en`, numbers
/// (3 is xsd:integer, 2.5 xsd:decimal, 1e3 xsd:double), true, false. Builtins: equal,
/// notEqual, lessThan, greaterThan, le, ge. Constants are looked up in `dict` (not interned).
/// Throws InputError listing every problem as source:1:column.
Query parsePattern(std::string_view text, const PrefixMap& prefixes, const Dictionary& dict,
                   std::string_view source = "<query>");

/// Parses ground triples, as `(s p o)` groups or as statements `s p o` each ended by a period,
/// in any mix (the last period may be left out), with the term syntax above. Variables are errors.
/// Throws InputError listing every problem as source:1:column.
std::vector<std::array<Term, 3>> parseTriples(std::string_view text, const PrefixMap& prefixes,
                                              std::string_view source = "<input>");

}  // namespace ontoplan::kb
