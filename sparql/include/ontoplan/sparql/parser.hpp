#pragma once
// Reading SPARQL 1.1 query text.
#include <string>
#include <string_view>

#include "ontoplan/kb/prefix_map.hpp"
#include "ontoplan/sparql/ast.hpp"

namespace ontoplan::sparql {

/// Parses a SPARQL 1.1 query (SELECT, CONSTRUCT, ASK, DESCRIBE). `prefixes` are known in
/// advance (the store's); PREFIX and BASE in the text add to them. Relative IRIs resolve
/// against `base` (none: a relative IRI is an error). Throws base::InputError with
/// source:line:column. Refused by name: FROM, GRAPH and SERVICE (one default graph only).
Query parseQuery(std::string_view text, const kb::PrefixMap& prefixes,
                 std::string_view source = "<query>", std::string base = {});

/// Whether `text` starts (after white space and comments) with a SPARQL keyword: PREFIX, BASE,
/// SELECT, CONSTRUCT, ASK, DESCRIBE (a query) or an update keyword.
bool looksLikeSparql(std::string_view text);

}  // namespace ontoplan::sparql
