#pragma once
// The SPARQL SELECT subset the REPL and the tools accept, and its evaluation over a store.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ontoplan/kb/query.hpp"

namespace ontoplan::kb {

/// A parsed SELECT query:
///   PREFIX ex: <http://example.org/>
///   SELECT DISTINCT ?x ?r WHERE { ?x a ex:Pillar ; ex:radius ?r . FILTER(?r < 2 && ?r > 0.5) }
///   ORDER BY DESC(?r) ?x LIMIT 10 OFFSET 5
/// or SELECT (COUNT(DISTINCT ?x) AS ?n) WHERE { ... }. Supported: PREFIX, SELECT [DISTINCT]
/// with variables, * or one COUNT aggregate, WHERE with triple patterns (the ';' and ','
/// abbreviations, `a`) and FILTER comparisons (= != < > <= >=) joined by &&, ORDER BY with
/// ASC/DESC, LIMIT, OFFSET. Anything else is rejected by name.
struct SelectQuery {
  struct Count {
    std::optional<std::uint32_t> var;  // COUNT(?v); empty for COUNT(*)
    bool distinct = false;
    std::string alias;
  };
  struct OrderKey {
    std::uint32_t var = 0;
    bool descending = false;
  };

  Query where;
  std::vector<std::uint32_t> projection;  // variable indexes, in output order
  bool distinct = false;
  std::optional<Count> count;
  std::vector<OrderKey> orderBy;
  std::optional<std::size_t> limit;
  std::size_t offset = 0;
};

/// Parses `text`; the store's prefixes are known, PREFIX adds to them for this query only.
/// Throws InputError at source:line:column.
SelectQuery parseSparqlSelect(std::string_view text, const PrefixMap& prefixes,
                              const Dictionary& dict, std::string_view source = "<query>");

/// Whether `text` starts (after white space and # comments) with PREFIX, BASE or SELECT.
bool looksLikeSparql(std::string_view text);

/// Solutions of a SELECT query. For a COUNT query `rows` is empty and `count` holds the value.
struct SelectResult {
  std::vector<std::string> columns;  // variable names without '?'
  std::vector<std::vector<TermId>> rows;
  std::optional<std::size_t> count;
};

/// The SPARQL order of two terms for ORDER BY: blank nodes, then IRIs, then literals; numbers
/// by value, other literals by lexical form, then datatype and language; ties as equal.
std::weak_ordering orderTerms(const Dictionary& dict, TermId a, TermId b);

SelectResult runSelect(const Store& store, const SelectQuery& query);

}  // namespace ontoplan::kb
