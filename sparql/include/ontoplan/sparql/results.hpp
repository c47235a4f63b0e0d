#pragma once
// Writing query results in the W3C formats: SPARQL 1.1 Query Results JSON, XML, CSV and TSV;
// graphs (CONSTRUCT, DESCRIBE) as N-Triples.
#include <iosfwd>
#include <optional>
#include <string_view>

#include "ontoplan/sparql/evaluate.hpp"

namespace ontoplan::sparql {

enum class ResultFormat { Json, Xml, Csv, Tsv, NTriples };

/// "json", "xml", "csv", "tsv", "nt" (also "ntriples"); empty for anything else.
std::optional<ResultFormat> resultFormatNamed(std::string_view name);

/// Writes `r`: solutions and booleans in JSON, XML, CSV or TSV; a graph in N-Triples whatever
/// `format` says (the graph formats have no solution table).
void writeResult(const QueryResult& r, ResultFormat format, std::ostream& out);

}  // namespace ontoplan::sparql
